"""`artibench publish`: validate a dataset (or an evaluation's results, or a trained policy), stage
exactly what would be uploaded, write its card, and upload it to a Hugging Face Hub.

    artibench publish quickstart/open_drawer --repo-id org/artibench-drawers [--private] [--dry-run]
    artibench publish artibench-s/train --repo-id org/name --results ev-policy    # results in the card
    artibench publish --results ev-policy --repo-id org/name-results               # per-episode results
    artibench publish --checkpoint <train run> --repo-id org/policy [--results ev-policy]  # a model repo

Order of work (nothing is written before validation passes, nothing uploaded before staging is done):
  1. the config is checked (repo id well-formed, one thing to publish);
  2. the dataset is validated where it lies (``datasets/validation.py``: stock loader, sidecars and
     their hashes, frame counts, split leakage) — any problem stops here, naming it;
  3. the upload is staged under ``<home>/publish/<org>__<name>/`` (built under a temporary name and
     renamed into place): the LeRobot files (hard links), sidecars grouped in
     ``sidecars/chunk-XXX/`` (the Hub limits files per folder), ``artibench/episodes.jsonl`` pointing
     at them, the split manifest, ``artibench/provenance.json`` and the card ``README.md``;
  4. without ``--dry-run``: upload (``pipelines/hub.py``), tag ``v3.0``, record the publication in
     the catalog (``publications``) and a ``publish`` run.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from dataclasses import asdict, dataclass, replace
from datetime import UTC, datetime
from pathlib import Path
from typing import Literal

import pyarrow as pa
import pyarrow.parquet as pq
import tyro
from huggingface_hub.utils import HFValidationError, validate_repo_id
from tqdm.auto import tqdm

from artibench.datasets.card import check_card, dataset_card, results_card
from artibench.datasets.provenance import code_version
from artibench.datasets.root import MANIFEST, DataRoot, default_home, read_manifest, validate_name
from artibench.datasets.sidecar import sha256_file
from artibench.datasets.suite import load_suite
from artibench.datasets.validation import validate_dataset
from artibench.models.checkpoint import read_checkpoint_config
from artibench.pipelines import publications
from artibench.pipelines.dataset_card import card_info, pipeline_lineage, provenance_of, runs_of
from artibench.pipelines.eval_config import flat_run_config
from artibench.pipelines.hub import endpoint, folder_limits, require_token, upload_dataset
from artibench.pipelines.publish_policy import check_model_card, stage_checkpoint
from artibench.pipelines.tracked_run import tracked_run

LARGE_FOLDER_FILES = 2_000  # ``--large-folder auto`` switches to upload_large_folder above this many files


@dataclass
class PublishConfig:
    """What to publish and where."""

    dataset: tyro.conf.Positional[str | None] = None  # a local dataset name, e.g. quickstart/open_drawer
    repo_id: str = ""  # <org>/<name> on the Hub
    # a trained policy, published as a model repo: a train run id, or a run or checkpoint directory
    checkpoint: str | None = None
    # evaluation run ids: alone, publish that run's results; with a dataset or a checkpoint, add their
    # tables to its card
    results: tuple[str, ...] = ()
    private: bool = False  # create the Hub repo as private (visible to its owner and organisation only)
    dry_run: bool = False  # validate and stage only
    license: str = "apache-2.0"
    suite: str = "artibench-s"  # what leakage is checked against when the dataset names no suite
    sidecars_per_chunk: int = 1000
    large_folder: Literal["auto", "always", "never"] = "auto"
    retries: int = 5  # per Hub call, on HTTP 429 / 5xx and on no answer (connection refused, timeout)
    retry_wait: float = 2.0  # seconds before the first retry (doubling; Retry-After wins)
    home: Path | None = None
    progress: bool = True

    def __post_init__(self) -> None:
        if not self.repo_id or self.repo_id.count("/") != 1:
            raise ValueError(f"--repo-id must be '<org>/<name>', got {self.repo_id!r}")
        try:
            validate_repo_id(self.repo_id)
        except HFValidationError as exc:
            raise ValueError(f"--repo-id {self.repo_id!r} is not a valid Hub repo id: {exc}") from None
        if self.dataset is not None and self.checkpoint is not None:
            raise ValueError("give a dataset or a --checkpoint to publish, not both (each is its own Hub repo)")
        if self.dataset is None and self.checkpoint is None and len(self.results) != 1:
            raise ValueError("give a dataset or a --checkpoint to publish, or exactly one --results <eval run> to "
                             "publish its results")
        if self.dataset is not None:
            validate_name(self.dataset)
        if not 1 <= self.sidecars_per_chunk <= 10_000:
            raise ValueError(f"--sidecars-per-chunk must be in [1, 10000], got {self.sidecars_per_chunk}")
        if self.retries < 0 or self.retry_wait < 0:
            raise ValueError("--retries and --retry-wait must be >= 0")


@dataclass
class PublishSummary:
    kind: str
    source: str
    repo_id: str
    staged: Path
    files: int
    bytes: int
    dry_run: bool
    url: str = ""
    commit: str = ""
    tag: str | None = None
    method: str = ""
    retries: int = 0

    def render(self) -> str:
        lines = [f"{'staged (dry run)' if self.dry_run else 'published'} {self.kind} {self.source} → {self.repo_id}",
                 f"staged    {self.staged}  ({self.files} files, {self.bytes / 1e6:.1f} MB)",
                 f"card      {self.staged / 'README.md'}"]
        if not self.dry_run:
            lines += [f"hub       {self.url}  (endpoint {endpoint()})",
                      f"commit    {self.commit}" + (f"  tag {self.tag}" if self.tag else "")
                      + f"  via {self.method}" + (f", {self.retries} retries" if self.retries else "")]
        else:
            lines.append("nothing uploaded: run again without --dry-run to upload exactly these files")
        return "\n".join(lines)


# ---------------------------------------------------------------------- staging
def _link_or_copy(src: Path, dst: Path) -> None:
    dst.parent.mkdir(parents=True, exist_ok=True)
    try:
        os.link(src, dst)
    except OSError:  # another filesystem: copy
        shutil.copy2(src, dst)


def _finish_staging(tmp: Path, final: Path) -> None:
    """Swap a finished staging folder into place (a killed run leaves only ``.tmp-*`` debris)."""
    if final.exists():
        old = final.with_name(f".old-{final.name}-{os.getpid()}")
        os.replace(final, old)
        os.replace(tmp, final)
        shutil.rmtree(old, ignore_errors=True)
    else:
        os.replace(tmp, final)


def _staging_dirs(root: DataRoot, repo_id: str) -> tuple[Path, Path]:
    final = root.path / "publish" / repo_id.replace("/", "__")
    final.parent.mkdir(parents=True, exist_ok=True)
    for debris in final.parent.glob(f".tmp-{final.name}-*"):
        shutil.rmtree(debris, ignore_errors=True)
    tmp = final.parent / f".tmp-{final.name}-{os.getpid()}"
    return tmp, final


def _tree_size(folder: Path) -> tuple[int, int]:
    files = [p for p in folder.rglob("*") if p.is_file()]
    return len(files), sum(p.stat().st_size for p in files)


def _results_sections(root: DataRoot, runs: tuple[str, ...]) -> tuple[tuple[str, ...], dict[str, str]]:
    sections, links = [], {}
    with root.catalog(read_only=True) as c:
        for run in runs:
            md = root.runs_dir / run / "results.md"
            if not md.is_file():
                raise FileNotFoundError(f"--results {run}: {md} not found (is it an evaluation run that finished?)")
            sections.append(f"#### Run `{run}`\n\n{md.read_text().strip()}")
            for pub in publications.of(c, f"results/{run}"):
                links[f"results of {run}"] = f"{pub['endpoint']}/datasets/{pub['repo_id']}"
    return tuple(sections), links


def stage_dataset(cfg: PublishConfig, root: DataRoot) -> tuple[Path, str, str]:
    """Validate ``cfg.dataset`` and stage it; returns (staged folder, dataset version, role)."""
    name = cfg.dataset
    link = root.dataset_path(name)
    if not link.exists():
        with root.catalog(read_only=True) as c:
            names = c.dataset_names()
        raise FileNotFoundError(f"no dataset {name!r} under {root.datasets_dir}; datasets: {names}")
    src = link.resolve()
    records = read_manifest(src)
    with root.catalog(read_only=True) as c:
        catalog_sha = {r.uid: r.sidecar_sha256 for r in c.episodes(name)}
    prov = provenance_of(root, name, records)
    lineage = pipeline_lineage(root, name)
    suite = load_suite(prov.suite_name or cfg.suite)
    sidecar_of = {r.uid: src / "sidecars" / f"{r.uid}.mcap" for r in records}
    validate_dataset(name, src, records, sidecar_of, catalog_sha, prov.role, suite, cfg.repo_id)
    results, links = _results_sections(root, cfg.results)

    tmp, final = _staging_dirs(root, cfg.repo_id)
    files = [p for p in src.rglob("*") if p.is_file() and p.relative_to(src).parts[0] not in
             ("images", "sidecars") and p.relative_to(src) != MANIFEST]
    staged_records = []
    for i, r in enumerate(records):
        rel = Path("sidecars") / f"chunk-{i // cfg.sidecars_per_chunk:03d}" / f"{r.uid}.mcap"
        staged_records.append(replace(r, sidecar_path=str(rel)))
    todo = [(p, tmp / p.relative_to(src)) for p in files]
    todo += [(sidecar_of[r.uid], tmp / r.sidecar_path) for r in staged_records]
    for s, d in tqdm(todo, desc=f"stage {name}", unit="file", disable=not cfg.progress):
        _link_or_copy(s, d)
    (tmp / MANIFEST).parent.mkdir(parents=True, exist_ok=True)
    (tmp / MANIFEST).write_text("".join(json.dumps(r.to_dict()) + "\n" for r in staged_records))
    manifest_sha = None
    if prov.manifest_csv is not None:
        (tmp / "artibench" / "splits").mkdir(parents=True)
        (tmp / "artibench" / "splits" / "manifest.csv").write_bytes(prov.manifest_csv)
        manifest_sha = hashlib.sha256(prov.manifest_csv).hexdigest()
    info = json.loads((src / "meta" / "info.json").read_text())
    version = src.name
    (tmp / "artibench" / "provenance.json").write_text(json.dumps({
        "dataset": name, "dataset_version": version, "role": prov.role, "suite": suite.name,
        "suite_sha256": suite.sha256, "split_seed": prov.split_seed, "manifest_sha256": manifest_sha,
        "code_version": code_version(), "generated_by": list(prov.runs), "results": list(cfg.results),
        "pipeline": lineage,
    }, indent=2, default=str))
    card = dataset_card(card_info(name, records, info, prov, lineage, suite, cfg.repo_id, cfg.license,
                                  manifest_sha, cfg.sidecars_per_chunk, results, links))
    (tmp / "README.md").write_text(str(card))
    _check_staged(tmp)
    _finish_staging(tmp, final)
    return final, version, prov.role


def _check_staged(folder: Path, card_check=check_card) -> None:
    problems = folder_limits(folder) + card_check((folder / "README.md").read_text())
    if problems:
        shutil.rmtree(folder, ignore_errors=True)
        raise ValueError("the staged upload breaks the Hub's rules: " + "; ".join(problems))


def _training_dataset_of(root: DataRoot, eval_cfg: dict) -> str | None:
    """The dataset the evaluated checkpoint was trained on (from its train run), if known."""
    ckpt = eval_cfg.get("checkpoint")
    if not ckpt:
        return None
    for run_id, cfg, _ in runs_of(root, "train"):
        if Path(ckpt).resolve().is_relative_to((root.runs_dir / run_id).resolve()):
            return (cfg.get("train") or {}).get("dataset")
    return None


def stage_results(cfg: PublishConfig, root: DataRoot) -> tuple[Path, str]:
    """Stage one evaluation run's per-episode results; returns (staged folder, source version)."""
    (run,) = cfg.results
    evals = {rid: (c, s) for rid, c, s in runs_of(root, "eval")}
    if run not in evals:
        raise KeyError(f"--results {run!r} is not an evaluation run in the catalog; evaluations: {sorted(evals)}")
    eval_cfg, status = evals[run]
    eval_cfg = flat_run_config(eval_cfg)
    if status != "finished":
        raise ValueError(f"evaluation {run!r} is {status!r}, not finished: finish it (eval --resume) before publishing")
    run_dir = root.runs_dir / run
    missing = [f for f in ("results.md", "results.csv") if not (run_dir / f).is_file()]
    if missing:
        raise FileNotFoundError(f"evaluation {run!r}: {', '.join(str(run_dir / f) for f in missing)} not found")
    with root.catalog(read_only=True) as c:
        records = c.episodes(eval_cfg.get("dataset") or f"eval/{run}")
        links = {}
        for label, source in (("rollouts (LeRobot + sidecars)", eval_cfg.get("dataset")),
                              ("training dataset", _training_dataset_of(root, eval_cfg))):
            for pub in publications.of(c, source) if source else []:
                links[f"{label} `{source}`"] = f"{pub['endpoint']}/datasets/{pub['repo_id']}"
    if not records:
        raise ValueError(f"evaluation {run!r} has no episodes in the catalog")
    tmp, final = _staging_dirs(root, cfg.repo_id)
    (tmp / "results").mkdir(parents=True)
    cols = ["uid", "level", "task", "variation", "instruction", "seed", "success", "failure_reason", "failed_step",
            "frames", "predicate", "sidecar_sha256", "run_id"]  # the rollouts dataset maps uid → its sidecar
    table = pa.table({c: [getattr(r, c) for r in records] for c in cols}
                     | {"agent": [eval_cfg.get("agent")] * len(records)})
    pq.write_table(table, tmp / "results" / "episodes.parquet")
    for f in ("results.md", "results.csv", "results.png", "eval_config.json"):
        if (run_dir / f).is_file():
            shutil.copy2(run_dir / f, tmp / "results" / f)
    card = results_card(cfg.repo_id, run, eval_cfg, (run_dir / "results.md").read_text().strip(), links,
                        cfg.license, code_version())
    (tmp / "README.md").write_text(str(card))
    _check_staged(tmp)
    _finish_staging(tmp, final)
    return final, run


def stage_policy(cfg: PublishConfig, root: DataRoot) -> tuple[Path, str]:
    """Stage a trained policy as a model repo (``publish_policy.py``); returns (staged folder, checkpoint name)."""
    results = []
    for run in cfg.results:
        md = root.runs_dir / run / "results.md"
        if not md.is_file():
            raise FileNotFoundError(f"--results {run!r}: {md} not found (an evaluation run of this data root)")
        results.append((run, md.read_text()))
    ckpt_meta = read_checkpoint_config(root.runs_dir / cfg.checkpoint if (root.runs_dir / cfg.checkpoint).is_dir()
                                       else Path(cfg.checkpoint)).get("meta", {})
    with root.catalog(read_only=True) as c:  # the training dataset's repo, where it was published
        pubs = publications.of(c, ckpt_meta["dataset"]) if ckpt_meta.get("dataset") else []
    tmp, final = _staging_dirs(root, cfg.repo_id)
    version = stage_checkpoint(root, cfg.checkpoint, cfg.repo_id, cfg.license, tmp, tuple(results),
                               pubs[0]["repo_id"] if pubs else None)
    _check_staged(tmp, check_model_card)
    _finish_staging(tmp, final)
    return final, version


def publish(cfg: PublishConfig) -> PublishSummary:
    """Validate, stage and (unless ``dry_run``) upload; see the module docstring."""
    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    if not root.catalog_path.is_file():
        raise FileNotFoundError(f"no catalog at {root.catalog_path}: nothing has been generated under {root.path}")
    if not cfg.dry_run:
        require_token()  # before any work, so a missing token costs nothing
    with root.catalog():  # upgrades an older catalog's schema (the publications table) before reading it
        pass
    if cfg.dataset is not None:
        kind, source = "dataset", cfg.dataset
        staged, version, _ = stage_dataset(cfg, root)
    elif cfg.checkpoint is not None:
        kind, source = "model", cfg.checkpoint
        staged, version = stage_policy(cfg, root)
    else:
        kind, source = "results", f"results/{cfg.results[0]}"
        staged, version = stage_results(cfg, root)
    n_files, n_bytes = _tree_size(staged)
    summary = PublishSummary(kind, source, cfg.repo_id, staged, n_files, n_bytes, cfg.dry_run)
    if cfg.dry_run:
        return summary
    from lerobot.datasets.lerobot_dataset import CODEBASE_VERSION

    large = cfg.large_folder == "always" or (cfg.large_folder == "auto" and n_files > LARGE_FOLDER_FILES)
    run_id = f"publish-{cfg.repo_id.replace('/', '__')}-{datetime.now(UTC).strftime('%Y%m%dT%H%M%S')}-{os.getpid()}"
    with tracked_run(root, run_id, "publish", asdict(cfg), str(staged.relative_to(root.path))) as run:
        up = upload_dataset(staged, cfg.repo_id, cfg.private, large, CODEBASE_VERSION if kind == "dataset" else None,
                            f"ArtiBench: publish {source} ({version})", cfg.retries, cfg.retry_wait,
                            log=lambda m: tqdm.write(m), repo_type="model" if kind == "model" else "dataset")
        with root.catalog() as c:
            publications.record(c, {"repo_id": cfg.repo_id, "endpoint": endpoint(), "kind": kind, "source": source,
                                  "source_version": version, "commit_oid": up.commit_oid, "tag": up.tag,
                                  "files": n_files, "bytes": n_bytes,
                                  "card_sha256": sha256_file(staged / "README.md"), "code_version": code_version()})
        run.metrics = {"files": n_files, "bytes": n_bytes, "commit": up.commit_oid, "retries": up.retries}
    return replace(summary, url=up.url, commit=up.commit_oid, tag=up.tag, method=up.method, retries=up.retries)
