"""`artibench run <experiment>`: the whole experiment as one tracked pipeline that recomputes only
what changed.

Stages (plain functions over typed configs, each calling the pipeline that does the work):

    splits ─┬─ generate ─┬─ memory ───────────────┐
            │            └─ train ─┐               │
            └──────────────────────┴─ eval:<method> (needs train: policy, artibrain; memory: artibrain)
                                                   └─ results

Each stage is keyed by the sha256 of its inputs: its own config (the experiment's section, with
defaults left to the stage), the output hashes of the stages it depends on, and the source hash of
the code (``datasets/provenance.py``). A stage whose key has a finished row in the catalog
(``pipeline_stages``) and whose outputs still exist is reused, not rerun; otherwise it runs. So a
second run with nothing changed does nothing, a new policy config retrains and re-evaluates the
methods that use the policy, and a new suite or generation config regenerates what depends on it.

Artifacts are named by their key (dataset ``<name>/train-<key10>``, runs ``<name>-<stage>-<key10>``),
so a killed stage is continued by the next run under the same name: generation and evaluation
resume their finished episodes, training resumes from its last checkpoint. Every stage's inputs,
key, output hash, duration, outputs (paths, W&B run, recordings of failed rollouts) and metrics are
recorded; the results document ends with this lineage.

The runner resolves dependencies, checks keys and records lineage; it schedules nothing itself and
runs the stages one after another in this process.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field, fields, replace
from datetime import UTC, datetime
from pathlib import Path

import tyro

from artibench.agent.registry import AGENTS
from artibench.datasets.atomic import write_bytes_atomic
from artibench.datasets.provenance import code_version, environment, source_hash
from artibench.datasets.root import DataRoot, default_home
from artibench.datasets.schema import cli_fields
from artibench.datasets.splits import build_manifest, write_manifest
from artibench.memory_store.bank import MemoryBank
from artibench.memory_store.embedders import DEFAULT_EMBEDDER
from artibench.models.checkpoint import resolve_checkpoint
from artibench.pipelines import pipeline_log
from artibench.pipelines.eval_config import EvalConfig, eval_config_of
from artibench.pipelines.evaluate import evaluate
from artibench.pipelines.experiment import DEFAULT_POLICY, Experiment, load_experiment
from artibench.pipelines.failures import FailuresConfig, failures
from artibench.pipelines.generate import GenerateConfig, check_writable, generate
from artibench.pipelines.memory import MemorySyncConfig, sync_memory
from artibench.pipelines.results import ResultsConfig, results
from artibench.pipelines.train import train
from artibench.pipelines.train_config import train_config_of

SCALE_FIELDS = ("workers", "executor", "ray_address")  # how generation and evaluation run, not what they produce


@dataclass(frozen=True)
class Stage:
    name: str
    kind: str  # a key of STAGES
    deps: tuple[str, ...]
    config: dict  # the stage's own inputs (JSON-able)


@dataclass
class StageResult:
    ref: str  # what the stage produced: a dataset name, a run id, a path under the data root
    hash: str  # content hash of that output
    outputs: dict = field(default_factory=dict)  # paths relative to the data root, W&B dirs, recordings
    metrics: dict = field(default_factory=dict)


@dataclass
class StageContext:
    exp: Experiment
    root: DataRoot
    stage: Stage
    key: str
    done: dict[str, StageResult]  # every stage finished so far in this pipeline run
    progress: bool

    @property
    def tag(self) -> str:
        return self.key[:10]

    def rel(self, path: Path) -> str:
        return str(Path(path).resolve().relative_to(self.root.path.resolve()))


def _sha_file(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _sha_tree(folder: Path) -> str:
    h = hashlib.sha256()
    for p in sorted(Path(folder).rglob("*")):
        if p.is_file():
            h.update(p.relative_to(folder).as_posix().encode() + b"\0" + p.read_bytes())
    return h.hexdigest()


# ---------------------------------------------------------------------- the stages
def run_splits(ctx: StageContext) -> StageResult:
    """The suite's standard split manifest (what evaluation draws its seeds from)."""
    manifest = build_manifest(ctx.exp.suite, ctx.exp.split_seed)
    path = write_manifest(manifest, ctx.root.path / "splits" / ctx.exp.suite_name / f"seed-{ctx.exp.split_seed}")
    return StageResult(ctx.rel(path), manifest.sha256, {"manifest": ctx.rel(path)}, {"rows": len(manifest.rows)})


def run_generate(ctx: StageContext) -> StageResult:
    dataset = f"{ctx.exp.name}/train-{ctx.tag}"
    s = generate(GenerateConfig(**ctx.exp.generate, suite=ctx.exp.suite_name, split="train",
                                split_seed=ctx.exp.split_seed, dataset=dataset, home=ctx.root.path, resume=True,
                                progress=ctx.progress))
    manifest = ctx.root.dataset_path(dataset).resolve() / "artibench" / "episodes.jsonl"
    return StageResult(dataset, _sha_file(manifest), {"dataset": f"datasets/{dataset}"},
                       {"attempted_now": s.attempted, "succeeded_now": s.succeeded,
                        "stored_episodes": s.stored_episodes, "frames": s.frames})


def run_memory(ctx: StageContext) -> StageResult:
    """The memory bank holds the dataset's successful demos; the snapshot hash covers exactly those entries."""
    dataset = ctx.done["generate"].ref
    sync_memory(MemorySyncConfig(embedder=ctx.stage.config["embedder"], home=ctx.root.path))
    with ctx.root.catalog(read_only=True) as c:
        rows = MemoryBank(c).demo_embeddings(dataset)
    digest = hashlib.sha256(json.dumps([list(r[:3]) + [list(r[3])] for r in rows]).encode()).hexdigest()
    return StageResult(f"affordance_memory:{dataset}", digest, {}, {"entries": len(rows)})


def run_train(ctx: StageContext) -> StageResult:
    name = ctx.stage.config.get("policy", DEFAULT_POLICY)
    run_id = f"{ctx.exp.name}-train-{ctx.tag}" if name == DEFAULT_POLICY else f"{ctx.exp.name}-{name}-{ctx.tag}"
    run_dir = ctx.root.runs_dir / run_id
    try:
        resolve_checkpoint(run_dir)
        resume = True
    except FileNotFoundError:
        resume = False
    if run_dir.exists() and not resume:
        shutil.rmtree(run_dir)  # killed before its first checkpoint: nothing to continue from
    cfg = train_config_of({**ctx.exp.policies[name], "dataset": ctx.done["generate"].ref, "run_id": run_id,
                           "resume": resume, "home": ctx.root.path, "progress": ctx.progress})
    # the run id carries the stage's key, so a resumed run was started from these very settings: it
    # continues with its stored model, which a preset changed since cannot disturb
    s = train(replace(cfg, policy=None) if resume else cfg)
    return StageResult(run_id, _sha_tree(s.checkpoint),
                       {"run_dir": ctx.rel(s.run_dir), "checkpoint": ctx.rel(s.checkpoint),
                        "wandb": ctx.rel(s.wandb_dir) if s.wandb_dir else None},
                       {"final_loss": s.final_loss, "steps": s.steps, "resumed_at": s.start_step})


def run_eval(ctx: StageContext) -> StageResult:
    agent, policy = ctx.stage.config["agent"], ctx.stage.config.get("policy_stage")
    run_id = f"{ctx.exp.name}-{ctx.stage.name.split(':', 1)[1]}-{ctx.tag}"
    ckpt = ctx.root.path / ctx.done[policy].outputs["run_dir"] if policy else None
    scale = {k: v for k, v in (ctx.exp.evaluate or {}).items() if k in SCALE_FIELDS}  # not part of the key
    s = evaluate(eval_config_of({**ctx.stage.config["evaluate"], **scale, "agent": agent, "suite": ctx.exp.suite_name,
                                 "split_seed": ctx.exp.split_seed, **({"checkpoint": ckpt} if ckpt else {}),
                                 "run_id": run_id, "resume": True, "home": ctx.root.path, "progress": ctx.progress}))
    recorded, broken = [], []
    for lv in s.table.levels if ctx.exp.recordings else ():
        try:
            recorded += [x.recording for x in failures(FailuresConfig(
                run=run_id, level=lv, limit=ctx.exp.recordings, home=ctx.root.path, progress=ctx.progress)).failures
                if x.recording]
        except Exception as exc:  # noqa: BLE001 -- a recording is a view of committed episodes: the study
            # goes on, and the run names it and exits non-zero at its end (`artibench failures` retries it)
            broken.append(f"{run_id} {lv}: {type(exc).__name__}: {exc}")
            print(f"eval: recording a failure of {broken[-1]}", file=sys.stderr)
    metrics = {}
    for lv in s.table.levels:
        cell = s.table.cell(lv, s.table.methods[0])
        if cell is not None and cell.episodes:
            metrics[f"success/{lv}"] = cell.rate
            metrics[f"episodes/{lv}"] = cell.episodes
    wandb = s.run_dir / "wandb"
    # the table and the config it came from (agent, checkpoint, seeds): equal tables of different runs differ
    digest = hashlib.sha256((s.run_dir / "results.csv").read_bytes() + (s.run_dir / "eval_config.json").read_bytes())
    return StageResult(run_id, digest.hexdigest(),
                       {"run_dir": ctx.rel(s.run_dir), "dataset": f"datasets/eval/{run_id}",
                        "wandb": ctx.rel(wandb) if wandb.exists() else None,
                        "recordings": [ctx.rel(r) for r in recorded], "recording_errors": broken}, metrics)


def lineage_markdown(done: dict[str, StageResult], keys: dict[str, str], exp: Experiment | None = None) -> str:
    """The stages' keys, outputs and output hashes: the split manifest (splits), the dataset's
    episode manifest (generate), each checkpoint (train), each evaluation's results."""
    lines = ["## Lineage", ""]
    if exp is not None:
        lines += [f"Suite `{exp.suite_name}` sha256 `{exp.suite.sha256[:16]}`, split seed {exp.split_seed}, "
                  f"experiment `{exp.path.name}`.", ""]
    lines += ["| stage | key | output | output sha256 |", "|---|---|---|---|"]
    lines += [f"| {name} | `{keys[name][:12]}` | `{r.ref}` | `{r.hash[:16]}` |" for name, r in done.items()]
    return "\n".join(lines)


def _one_clean_code(root: DataRoot, runs: tuple[str, ...]) -> str | None:
    """Why the evaluation runs ``runs`` do not come from one clean code version, or None when they do."""
    versions: set[str] = set()
    with root.catalog(read_only=True) as c:
        for run_id in runs:
            conf, _, _ = c.run_record(run_id, "eval")
            versions |= set(conf.get("code", ["not recorded"]))
    if len(versions) > 1:
        return f"its runs come from {len(versions)} code versions ({', '.join(sorted(versions))})"
    if any(v.endswith(".dirty") or v == "not recorded" for v in versions):
        return f"its code version {next(iter(versions))} is not a clean commit"
    return None


def run_results(ctx: StageContext) -> StageResult:
    """The results of every method's evaluation, with the pipeline's lineage; also written to the
    experiment's ``results`` document when every run comes from one clean code version."""
    runs = tuple(ctx.done[d].ref for d in ctx.stage.deps)
    out = ctx.root.runs_dir / f"{ctx.exp.name}-results-{ctx.tag}" / "results.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    command = f"artibench run {ctx.exp.path.name}" if ctx.exp.results is None else \
        f"artibench run {os.path.relpath(ctx.exp.path, ctx.exp.results.parent.parent)}"
    results(ResultsConfig(run=runs, out=out, home=ctx.root.path, regenerate=command,
                          labels=tuple(d.split(":", 1)[1] for d in ctx.stage.deps)))
    keys = ctx.stage.config["keys"]
    write_bytes_atomic(out, (out.read_text().rstrip() + "\n\n" + lineage_markdown(ctx.done, keys, ctx.exp)
                             + "\n").encode())
    outputs = {"results": ctx.rel(out), "runs": list(runs)}
    if ctx.exp.results is not None:
        refused = _one_clean_code(ctx.root, runs)
        if refused is None:
            ctx.exp.results.parent.mkdir(parents=True, exist_ok=True)
            for suffix in (".md", ".csv", ".png"):
                write_bytes_atomic(ctx.exp.results.with_suffix(suffix), out.with_suffix(suffix).read_bytes())
            outputs["document"] = str(ctx.exp.results)
        else:
            outputs["document_refused"] = f"{ctx.exp.results} not written: {refused}"
            print(f"results: {outputs['document_refused']}", file=sys.stderr)
    metrics = {f"{d.split(':', 1)[1]}/{k}": v for d in ctx.stage.deps for k, v in ctx.done[d].metrics.items()
               if k.startswith("success/")}
    return StageResult(ctx.rel(out), _sha_file(out), outputs, metrics)


STAGES: dict[str, Callable[[StageContext], StageResult]] = {
    "splits": run_splits, "generate": run_generate, "memory": run_memory, "train": run_train, "eval": run_eval,
    "results": run_results}


def plan(exp: Experiment) -> list[Stage]:
    """The stages an experiment names, in dependency order."""
    stages = [Stage("splits", "splits", (), {"suite_sha256": exp.suite.sha256, "split_seed": exp.split_seed}),
              Stage("generate", "generate", ("splits",),  # the dataset is the same for any number of workers
                    {"generate": {k: v for k, v in exp.generate.items() if k not in SCALE_FIELDS}}),
              Stage("memory", "memory", ("generate",), {"embedder": exp.generate.get("embedder", DEFAULT_EMBEDDER)})]
    for name, values in exp.policies.items():
        # [train]'s config alone keys its stage, as before more policies could be named
        config = {"train": values} if name == DEFAULT_POLICY else {"train": values, "policy": name}
        stages.append(Stage(_train_stage(name), "train", ("generate",), config))
    for m in exp.methods:
        policy = _train_stage(m.policy) if m.policy else None
        deps = ("splits",) + ((policy,) if policy else ()) + (("memory",) if AGENTS[m.agent].grows_memory else ())
        # what the method's agent and the evaluation take (a setting [evaluate] shares with another agent is not
        # its), the same for any number of workers
        takes = set(cli_fields(AGENTS[m.agent].config)) | {f.name for f in fields(EvalConfig)}
        ev = {k: v for k, v in {**(exp.evaluate or {}), **m.settings}.items() if k in takes and k not in SCALE_FIELDS}
        config = {"agent": m.agent, "evaluate": ev, **({"policy_stage": policy} if policy else {})}
        stages.append(Stage(f"eval:{m.label}", "eval", deps, config))
    if exp.methods:
        stages.append(Stage("results", "results", tuple(f"eval:{m.label}" for m in exp.methods), {}))
    return stages


def _train_stage(policy: str) -> str:
    return "train" if policy == DEFAULT_POLICY else f"train:{policy}"


def stage_key(exp: Experiment, stage: Stage, done: dict[str, StageResult]) -> str:
    """sha256 of what determines a stage's output: its config, its inputs' hashes, the code."""
    payload = {"stage": stage.name, "experiment": exp.name, "suite": exp.suite.sha256, "split_seed": exp.split_seed,
               "config": stage.config, "inputs": {d: done[d].hash for d in stage.deps}, "code": source_hash()}
    return hashlib.sha256(json.dumps(payload, sort_keys=True, default=str).encode()).hexdigest()


@dataclass
class RunConfig:
    """Run an experiment file's stages, reusing every stage whose inputs did not change."""

    experiment: tyro.conf.Positional[Path]  # a .toml or .yaml experiment file (see pipelines/experiment.py)
    home: Path | None = None
    progress: bool = True


@dataclass
class RunSummary:
    run_id: str
    stages: list[tuple[str, str, str, str, float]]  # name, status (ran | cached), key, output ref, seconds
    results: Path | None

    problems: list[str] = field(default_factory=list)  # what went wrong outside the stages' data

    @property
    def executed(self) -> list[str]:
        return [s[0] for s in self.stages if s[1] == "ran"]

    def render(self) -> str:
        if not self.executed:
            head = f"pipeline {self.run_id}: nothing to do, all {len(self.stages)} stages are up to date"
        else:
            head = f"pipeline {self.run_id}: ran {len(self.executed)} of {len(self.stages)} stages"
        rows = [f"  {n:<16} {st:<7} {k[:12]}  {ref}" + (f"  ({sec:.0f} s)" if st == "ran" else "")
                for n, st, k, ref, sec in self.stages]
        tail = [f"results   {self.results}"] if self.results else []
        tail += [f"PROBLEM   {p}" for p in self.problems]
        return "\n".join([head, *rows, *tail, f"details   artibench runs show {self.run_id}"])


def _cached(root: DataRoot, key: str) -> StageResult | None:
    with root.catalog(read_only=True) as c:
        row = pipeline_log.finished_stage(c, key)
    if row is None:
        return None
    paths = [v for k, v in row.outputs.items() if k in ("manifest", "dataset", "checkpoint", "results", "run_dir")]
    if not all((root.path / p).exists() for p in paths):
        return None  # its outputs were deleted since: recompute
    return StageResult(row.output_ref, row.output_hash, row.outputs, row.metrics)


def run_pipeline(cfg: RunConfig) -> RunSummary:
    """Load and check the experiment (before any work), then run or reuse each stage in order."""
    exp = load_experiment(cfg.experiment)
    home = Path(cfg.home) if cfg.home is not None else default_home()
    check_writable(home)
    root = DataRoot(home)
    run_id = f"{exp.name}-{datetime.now(UTC).strftime('%Y%m%dT%H%M%S')}-{time.time_ns() % 10**6:06d}"
    with root.catalog() as c:
        pipeline_log.start_run(c, run_id, exp.name, str(Path(cfg.experiment).resolve()), _sha_file(cfg.experiment),
                               source_hash(), code_version())
    done: dict[str, StageResult] = {}
    keys: dict[str, str] = {}
    report = []
    for pos, stage in enumerate(plan(exp)):
        key = keys[stage.name] = stage_key(exp, stage, done)
        inputs = json.dumps({"config": stage.config, "deps": {d: done[d].hash for d in stage.deps}}, default=str)
        hit = _cached(root, key)
        if stage.name == "results":
            stage = Stage(stage.name, stage.kind, stage.deps, {**stage.config, "keys": dict(keys)})
        if hit is not None:
            _record(root, run_id, stage.name, pos, key, inputs, "cached", hit, 0.0)
            done[stage.name] = hit
            report.append((stage.name, "cached", key, hit.ref, 0.0))
            continue
        _record(root, run_id, stage.name, pos, key, inputs, "running", None, None)
        t0 = time.perf_counter()
        try:
            res = STAGES[stage.kind](StageContext(exp, root, stage, key, done, cfg.progress))
        except BaseException:
            _record(root, run_id, stage.name, pos, key, inputs, "failed", None, time.perf_counter() - t0)
            _finish(root, run_id, "failed")
            raise
        sec = time.perf_counter() - t0
        if res.outputs.get("run_dir"):  # the run (checkpoint, evaluation) carries what produced it
            write_bytes_atomic(root.path / res.outputs["run_dir"] / "lineage.json", json.dumps({
                "pipeline_run": run_id, "stage": stage.name, "key": key, "output_sha256": res.hash,
                "inputs": {d: done[d].hash for d in stage.deps}, "source_hash": source_hash(),
                **environment()}, indent=2).encode())
        _record(root, run_id, stage.name, pos, key, inputs, "finished", res, sec)
        done[stage.name] = res
        report.append((stage.name, "ran", key, res.ref, sec))
    _finish(root, run_id, "finished")
    out = done.get("results")
    problems = [f"recording failed: {e}" for name, st, *_ in report if st == "ran"
                for e in done[name].outputs.get("recording_errors", [])]
    return RunSummary(run_id, report, root.path / out.ref if out else None, problems)


def _record(root: DataRoot, run_id: str, stage: str, pos: int, key: str, inputs: str, status: str,
            res: StageResult | None, seconds: float | None) -> None:
    with root.catalog() as c:
        pipeline_log.record_stage(c, run_id, stage, pos, key, inputs, status, res.ref if res else None,
                                  res.hash if res else None, res.outputs if res else None,
                                  res.metrics if res else None, seconds)


def _finish(root: DataRoot, run_id: str, status: str) -> None:
    with root.catalog() as c:
        pipeline_log.finish_run(c, run_id, status)
