"""Results tables: success per level and method, mean ± 95 % confidence interval over evaluation seeds.

Computed from stored episodes only (the catalog's rows of an evaluation run and the split manifest
it drew from), so ``artibench results --run A --run B`` regenerates the same table at any time,
and ``--out docs/RESULTS.md`` writes it with everything needed to reproduce it: the commands, the
suite hash, the split seed and hash, the predicate versions and the code version.

The interval is Student's t over the per-seed success rates (n = number of evaluation seeds):
``mean ± t(0.975, n − 1) · s / √n``; with a single seed it is undefined and shown as "–".
"""

from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import stats as st

from artibench.agent.registry import DEFAULT_MOTION
from artibench.datasets.atomic import write_bytes_atomic
from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.features import LEVELS
from artibench.datasets.provenance import code_version
from artibench.datasets.splits import Manifest
from artibench.datasets.store import DataRoot, default_home
from artibench.datasets.suite import load_suite


@dataclass
class LevelResult:
    """One (level, method) cell: per-seed success rates and the episode counts behind them."""

    level: str
    method: str
    per_seed: list[float]
    episodes: int
    successes: int

    @property
    def mean(self) -> float:
        return float(np.mean(self.per_seed)) if self.per_seed else float("nan")

    @property
    def ci95(self) -> float:
        n = len(self.per_seed)
        if n < 2:
            return float("nan")
        return float(st.t.ppf(0.975, n - 1) * np.std(self.per_seed, ddof=1) / np.sqrt(n))


@dataclass
class ResultsTable:
    rows: list[LevelResult] = field(default_factory=list)
    notes: dict = field(default_factory=dict)

    @property
    def methods(self) -> list[str]:
        return list(dict.fromkeys(r.method for r in self.rows))

    @property
    def levels(self) -> list[str]:
        return [lv for lv in LEVELS if any(r.level == lv for r in self.rows)]

    def cell(self, level: str, method: str) -> LevelResult | None:
        return next((r for r in self.rows if r.level == level and r.method == method), None)

    def markdown(self) -> str:
        """Levels as rows, methods as columns: ``mean ± ci`` in percent, with (successes/episodes)."""
        head = "| level | " + " | ".join(self.methods) + " |"
        lines = [head, "|---|" + "---|" * len(self.methods)]
        for lv in self.levels:
            cells = []
            for m in self.methods:
                c = self.cell(lv, m)
                if c is None or not c.episodes:
                    cells.append("not run")
                    continue
                ci = "–" if np.isnan(c.ci95) else f"{100 * c.ci95:.1f}"
                cells.append(f"{100 * c.mean:.1f} ± {ci} ({c.successes}/{c.episodes})")
            lines.append(f"| {lv} | " + " | ".join(cells) + " |")
        return "\n".join(lines)

    def csv(self) -> str:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["level", "method", "mean", "ci95", "seeds", "episodes", "successes", "per_seed"])
        for r in self.rows:
            w.writerow([r.level, r.method, f"{r.mean:.4f}", f"{r.ci95:.4f}", len(r.per_seed), r.episodes,
                        r.successes, " ".join(f"{x:.4f}" for x in r.per_seed)])
        return buf.getvalue()

    def metrics(self) -> dict:
        """Flat per-level metrics (W&B and the catalog's ``runs.metrics``)."""
        out: dict = {}
        for r in self.rows:
            key = r.level if len(self.methods) == 1 else f"{r.method}/{r.level}"
            out[f"success/{key}"] = None if np.isnan(r.mean) else r.mean
            out[f"ci95/{key}"] = None if np.isnan(r.ci95) else r.ci95
            out[f"episodes/{key}"] = r.episodes
        out["episodes"] = sum(r.episodes for r in self.rows)
        return out

    def plot(self, path: Path, title: str) -> None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(4.2 + 1.4 * max(len(self.levels), 1), 3.6))
        width = 0.8 / max(len(self.methods), 1)
        for i, m in enumerate(self.methods):
            cells = [self.cell(lv, m) for lv in self.levels]
            x = np.arange(len(self.levels)) + (i - (len(self.methods) - 1) / 2) * width
            means = np.array([100 * c.mean if c and c.episodes else 0 for c in cells])
            half = np.array([0 if c is None or np.isnan(c.ci95) else 100 * c.ci95 for c in cells])
            # drawn clipped to 0-100 % (a t interval over 2 seeds spans hundreds of points); the
            # table and the CSV keep the interval itself
            err = np.stack([np.minimum(half, means), np.minimum(half, 100 - means)])
            ax.bar(x, means, width, label=m, yerr=err, capsize=3)
            for xi, c in zip(x, cells, strict=True):
                if c is None or not c.episodes:
                    ax.text(xi, 2, "not run", rotation=90, ha="center", va="bottom", fontsize=8, color="grey")
        ax.set_xticks(np.arange(len(self.levels)), self.levels)
        ax.set_ylim(0, 105)
        ax.set_ylabel("success rate (%)")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1), borderaxespad=0)  # beside, not over, the bars
        fig.tight_layout()
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=120)
        plt.close(fig)
        write_bytes_atomic(path, buf.getvalue())


def method_label(agent: str, motion: str = DEFAULT_MOTION, ablate: tuple[str, ...] | list[str] = ()) -> str:
    """A results column's name: the agent, with what sets its variant apart (artibrain's motion
    unless it is the default one, an ablation: neither must pass for the agent itself)."""
    label = agent
    if agent == "artibrain" and motion != DEFAULT_MOTION:
        label += f" ({motion} motion)"
    if ablate:
        label += " w/o " + "+".join(ablate)
    return label


def results_for_run(records: list[EpisodeRecord], manifest: Manifest, seeds: int, episodes: int,
                    label: str, levels: tuple[str, ...] = ()) -> ResultsTable:
    """Per-level results of one evaluation run's ``records``; a level of ``levels`` without episodes
    (nothing simulated there yet) is a row with no episodes, shown as "not run".

    Episode seed → evaluation seed ``k`` by its position in the manifest's list for its variation
    (block ``k`` of ``episodes``), exactly as ``evaluate.plan_episodes`` assigned it.
    """
    block: dict[tuple[str, int], int] = {}
    for vid in {r.variation for r in manifest.rows_of("test")}:
        seeds_of = [r.episode_seed for r in manifest.rows_of("test") if r.variation == vid]
        block.update({(vid, s): i // episodes for i, s in enumerate(seeds_of)})
    table = ResultsTable()
    for lv in LEVELS:
        mine = [r for r in records if r.level == lv and block.get((r.variation, r.seed), seeds) < seeds]
        if not mine:
            if lv in levels:
                table.rows.append(LevelResult(lv, label, [], 0, 0))
            continue
        per_seed = []
        for k in range(seeds):
            of_k = [r.success for r in mine if block[(r.variation, r.seed)] == k]
            if of_k:
                per_seed.append(sum(of_k) / len(of_k))
        table.rows.append(LevelResult(lv, label, per_seed, len(mine), sum(r.success for r in mine)))
    table.notes["predicates"] = sorted({r.predicate for r in records})
    return table


def write_results(table: ResultsTable, out_dir: Path, title: str) -> None:
    """``results.md``, ``results.csv`` and ``results.png`` in ``out_dir`` (each written atomically)."""
    out_dir = Path(out_dir)
    write_bytes_atomic(out_dir / "results.md", f"# {title}\n\n{table.markdown()}\n".encode())
    write_bytes_atomic(out_dir / "results.csv", table.csv().encode())
    table.plot(out_dir / "results.png", title)


# ---------------------------------------------------------------------------- across runs
#: how a run from before a setting existed ran (its stored config lacks the field, or holds None):
#: artibrain acted by the policy alone, retrieved from every memory entry, ended each opening at its condition;
#: a policy executed its arm targets as predicted (lead gain 1)
LEGACY_SETTINGS = {"motion": "policy", "memory_scope": "all", "place_open": None, "rerank": 1, "lead_gain": 1.0,
                   "pictures": "all"}


def as_ran(conf: dict) -> dict:
    """A stored run config with every ``LEGACY_SETTINGS`` field it lacks (or holds as None) as it ran."""
    return {**conf, **{k: v for k, v in LEGACY_SETTINGS.items() if conf.get(k) is None}}


def _artibrain_flags(conf: dict) -> str:
    """An artibrain run's settings as flags, every one spelled out: a default may change, the run does not."""
    if conf["agent"] != "artibrain":
        return ""
    conf = as_ran(conf)
    motion = conf["motion"]
    to = f" --approach-to {conf.get('approach_to', 'grasp')}" if motion in ("approach", "trajectory") else ""
    return (f" --motion {motion}{to} --retries {conf.get('retries', 1)} --reasoner {conf.get('reasoner', 'rules')}"
            f" --memory-scope {conf['memory_scope']} --place-open {conf.get('place_open')} --rerank {conf['rerank']}")


@dataclass
class ResultsConfig:
    """Merge evaluation runs from the catalog into one level × method table."""

    run: tuple[str, ...]  # evaluation run ids (one column each)
    out: Path | None = None  # a Markdown file to write (e.g. docs/RESULTS.md); its .csv/.png beside it
    home: Path | None = None


def results(cfg: ResultsConfig) -> str:
    """The merged table as Markdown (and written to ``cfg.out`` with its provenance, if given).

    Raises:
        KeyError: a run is not an evaluation in the catalog.
        ValueError: the suite file changed since a run (its hash differs): its seeds would not pair.
    """
    from artibench.pipelines.evaluate import eval_manifest  # evaluate imports this module

    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    table, provenance = ResultsTable(), []
    with root.catalog(read_only=True) as catalog:
        confs = {}
        for run_id in cfg.run:
            rows = catalog.query("SELECT config, status, metrics FROM runs WHERE run_id = ? AND kind = 'eval'",
                                 [run_id])
            if not rows:
                raise KeyError(f"no evaluation run {run_id!r} in catalog {root.catalog_path}")
            conf = json.loads(rows[0][0])
            conf["unsupported"] = sorted(set(conf.get("unsupported", []))
                                         | set(json.loads(rows[0][2] or "{}").get("not_simulated", [])))
            confs[run_id] = (conf, rows[0][1])
        labels = {run_id: method_label(conf["agent"], conf.get("motion") or "policy", conf.get("ablate", ()))
                  for run_id, (conf, _) in confs.items()}
        for run_id, (conf, status) in confs.items():
            suite = load_suite(conf["suite"])
            if suite.sha256 != conf["suite_sha256"]:
                raise ValueError(f"run {run_id!r} used suite {conf['suite']} with sha256 {conf['suite_sha256'][:12]}, "
                                 f"the file now hashes to {suite.sha256[:12]}: its episode seeds no longer pair")
            manifest = eval_manifest(suite, conf["split_seed"], conf["seeds"], conf["episodes"])
            label = labels[run_id]
            if list(labels.values()).count(label) > 1:  # two runs of one method: tell them apart
                label = f"{label} [{run_id}]"
            part = results_for_run(catalog.episodes(conf["dataset"]), manifest, conf["seeds"], conf["episodes"], label,
                                   tuple(conf["levels"]))
            table.rows += part.rows
            provenance.append((run_id, conf, status, part.notes["predicates"], manifest.sha256))
    text = table.markdown()
    if cfg.out is not None:
        out = Path(cfg.out)
        lines = ["# Results", "", "Regenerate: `artibench results --run " + " ".join(cfg.run)
                 + f" --out {out}` (from the catalog; code {code_version()}).", "", text, "",
                 "Cells: success rate in %, mean ± 95 % CI (Student's t) over evaluation seeds, "
                 "(successes/episodes).", "", "| run | agent | command | seeds × episodes | suite sha256 | "
                 "split seed / manifest sha256 | predicates | code | status |", "|---|---|---|---|---|---|---|---|---|"]
        for run_id, conf, status, preds, msha in provenance:
            cmd = (f"artibench eval --agent {conf['agent']} --suite {conf['suite']} --levels {' '.join(conf['levels'])}"
                   f" --seeds {conf['seeds']} --episodes {conf['episodes']} --split-seed {conf['split_seed']}"
                   + (f" --checkpoint {conf['checkpoint']}" if conf.get("checkpoint") else "")
                   + (f" --only {' '.join(conf['only'])}" if conf.get("only") else "")
                   + (f" --ablate {' '.join(conf['ablate'])}" if conf.get("ablate") else "")
                   + _artibrain_flags(conf)
                   + (f" --lead-gain {as_ran(conf)['lead_gain']}" if conf["agent"] != "expert" else "")
                   + (f" --render-backend {conf['render_backend']}" if conf.get("render_backend", "cpu") != "cpu"
                      else "")
                   + f" --max-steps {conf.get('max_steps', 200)}"
                   + (f" --affordance {conf['affordance']}" if conf.get("affordance", "oracle") != "oracle" else "")
                   + (f" --n-points {conf['n_points']}" if conf.get("n_points") else "")
                   + f" --run-id {run_id}")
            lines.append(f"| {run_id} | {conf['agent']} | `{cmd}` | {conf['seeds']} × {conf['episodes']} | "
                         f"{conf['suite_sha256'][:12]} | {conf['split_seed']} / {msha[:12]} | {', '.join(preds)} | "
                         f"{', '.join(conf.get('code', ['not recorded']))} | {status} |")
        unsupported = sorted({v for _, conf, *_ in provenance for v in conf.get("unsupported", [])})
        if unsupported:
            lines += ["", f"Not simulated (yet, or refused by the physics gate), so not in the table "
                          f"({len(unsupported)}): " + ", ".join(unsupported)]
        write_bytes_atomic(out, ("\n".join(lines) + "\n").encode())
        write_bytes_atomic(out.with_suffix(".csv"), table.csv().encode())
        # the legend names the methods: a title listing them all runs off the figure
        table.plot(out.with_suffix(".png"), f"ArtiBench results: {len(table.methods)} methods (legend), "
                                            f"{len(table.levels)} levels")
    return text
