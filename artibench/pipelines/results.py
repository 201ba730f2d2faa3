"""Results tables: success per level and method, with a Wilson 95 % interval over episodes.

Computed from stored episodes only (the catalog's rows of an evaluation run and the split manifest
it drew from), so ``artibench results --run A --run B`` regenerates the same table at any time,
and ``--out docs/RESULTS.md`` writes it with everything needed to reproduce it: the commands, the
suite hash, the split seed and hash, the predicate versions and the code version.

A cell is successes/episodes with the Wilson score interval of that proportion (scipy's
``binomtest(k, n).proportion_ci(method="wilson")``): it stays inside 0–100 % and keeps its coverage
at the few dozen episodes a level has, where a t interval over two or three seed means does
neither. The spread of the per-seed rates is a secondary table. An episode counts as a success
when its predicate holds after its last action (``success``); success after any action is shown
beside it, and an episode whose predicate held at reset counts as a failure (``success_at_reset``).
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import stats as st

from artibench.agent.artibrain import DEFAULT_MOTION
from artibench.datasets.atomic import write_bytes_atomic
from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.features import LEVELS
from artibench.datasets.provenance import code_version, lock_sha256
from artibench.datasets.root import DataRoot, default_home
from artibench.datasets.splits import Manifest, eval_manifest
from artibench.datasets.suite import load_suite
from artibench.pipelines.eval_config import eval_command, flat_run_config
from artibench.pipelines.paired import comparisons, comparisons_markdown, default_pairs


def wilson(successes: int, episodes: int) -> tuple[float, float]:
    """The Wilson score 95 % interval of ``successes / episodes`` (scipy); (nan, nan) for no episodes."""
    if episodes == 0:
        return float("nan"), float("nan")
    ci = st.binomtest(successes, episodes).proportion_ci(0.95, method="wilson")
    return float(ci.low), float(ci.high)


@dataclass
class LevelResult:
    """One (level, method) cell: its episodes' outcomes and per-seed success rates."""

    level: str
    method: str
    per_seed: list[float]
    episodes: int
    successes: int
    successes_any: int | None = None  # successful after any action (None: some episode did not record it)
    at_reset: int = 0  # episodes whose predicate held at reset (counted as failures)

    @property
    def rate(self) -> float:
        return self.successes / self.episodes if self.episodes else float("nan")

    @property
    def ci(self) -> tuple[float, float]:
        """Wilson 95 % interval of ``rate``."""
        return wilson(self.successes, self.episodes)

    @property
    def seed_range(self) -> tuple[float, float]:
        return (min(self.per_seed), max(self.per_seed)) if self.per_seed else (float("nan"), float("nan"))


def _pct(x: float) -> str:
    return f"{100 * x:.1f}"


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

    def _grid(self, fmt) -> list[str]:
        lines = ["| level | " + " | ".join(self.methods) + " |", "|---|" + "---|" * len(self.methods)]
        for lv in self.levels:
            cells = []
            for m in self.methods:
                c = self.cell(lv, m)
                cells.append("not run" if c is None or not c.episodes else fmt(c))
            lines.append(f"| {lv} | " + " | ".join(cells) + " |")
        return lines

    def markdown(self) -> str:
        """Levels as rows, methods as columns: the success rate in % with its Wilson 95 % interval and
        (successes/episodes)."""
        def fmt(c: LevelResult) -> str:
            low, high = c.ci
            return f"{_pct(c.rate)} [{_pct(low)}, {_pct(high)}] ({c.successes}/{c.episodes})"

        return "\n".join(self._grid(fmt))

    def secondary_markdown(self) -> str:
        """Per cell: successes after any action (where every episode recorded it), episodes whose
        predicate held at reset, and the range of the per-seed rates (over how many seeds)."""
        def fmt(c: LevelResult) -> str:
            low, high = c.seed_range
            anytime = "–" if c.successes_any is None else f"{c.successes_any}/{c.episodes}"
            spread = "–" if np.isnan(low) else f"{_pct(low)}–{_pct(high)} ({len(c.per_seed)})"
            return f"{anytime} · {c.at_reset} · {spread}"

        return "\n".join(self._grid(fmt))

    def csv(self) -> str:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["level", "method", "successes", "episodes", "ci_low", "ci_high", "rate", "successes_any",
                    "success_at_reset", "seeds", "per_seed"])
        for r in self.rows:
            low, high = r.ci
            w.writerow([r.level, r.method, r.successes, r.episodes, f"{low:.4f}", f"{high:.4f}", f"{r.rate:.4f}",
                        "" if r.successes_any is None else r.successes_any, r.at_reset, len(r.per_seed),
                        " ".join(f"{x:.4f}" for x in r.per_seed)])
        return buf.getvalue()

    def metrics(self) -> dict:
        """Flat per-level metrics (W&B and the catalog's ``runs.metrics``)."""
        out: dict = {}
        for r in self.rows:
            key = r.level if len(self.methods) == 1 else f"{r.method}/{r.level}"
            low, high = r.ci
            out[f"success/{key}"] = None if np.isnan(r.rate) else r.rate
            out[f"ci_low/{key}"] = None if np.isnan(low) else low
            out[f"ci_high/{key}"] = None if np.isnan(high) else high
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
            ran = [c is not None and c.episodes > 0 for c in cells]
            rates = np.array([100 * c.rate if r else 0 for c, r in zip(cells, ran, strict=True)])
            lows = np.array([100 * c.ci[0] if r else 0 for c, r in zip(cells, ran, strict=True)])
            highs = np.array([100 * c.ci[1] if r else 0 for c, r in zip(cells, ran, strict=True)])
            ax.bar(x, rates, width, label=m, yerr=np.stack([rates - lows, highs - rates]), capsize=3)
            for xi, r in zip(x, ran, strict=True):
                if not r:
                    ax.text(xi, 2, "not run", rotation=90, ha="center", va="bottom", fontsize=8, color="grey")
        ax.set_xticks(np.arange(len(self.levels)), self.levels)
        ax.set_ylim(0, 105)
        ax.set_ylabel("success rate (%), Wilson 95 % CI")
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


def results_for_run(records: list[EpisodeRecord], manifest: Manifest, seeds: int, episodes: Mapping[str, int],
                    label: str, levels: tuple[str, ...] = ()) -> ResultsTable:
    """Per-level results of one evaluation run's ``records``; a level of ``levels`` without episodes
    (nothing simulated there yet) is a row with no episodes, shown as "not run".

    Episode seed → evaluation seed ``k`` by its position in the manifest's list for its variation
    (block ``k`` of ``episodes[level]``, the episodes per variation and seed at the variation's level),
    exactly as ``evaluate.plan_episodes`` assigned it.
    """
    block: dict[tuple[str, int], int] = {}
    for vid, lv in {(r.variation, r.level) for r in manifest.rows_of("test") if r.level in episodes}:
        seeds_of = [r.episode_seed for r in manifest.rows_of("test") if r.variation == vid]
        block.update({(vid, s): i // episodes[lv] for i, s in enumerate(seeds_of)})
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
        anytime = None if any(r.success_any is None for r in mine) else sum(
            bool(r.success_any) and not r.success_at_reset for r in mine)
        table.rows.append(LevelResult(lv, label, per_seed, len(mine), sum(r.success for r in mine), anytime,
                                      sum(r.success_at_reset for r in mine)))
    table.notes["predicates"] = sorted({r.predicate for r in records})
    return table


def write_results(table: ResultsTable, out_dir: Path, title: str) -> None:
    """``results.md``, ``results.csv`` and ``results.png`` in ``out_dir`` (each written atomically)."""
    out_dir = Path(out_dir)
    write_bytes_atomic(out_dir / "results.md", f"# {title}\n\n{table.markdown()}\n".encode())
    write_bytes_atomic(out_dir / "results.csv", table.csv().encode())
    table.plot(out_dir / "results.png", title)


# ---------------------------------------------------------------------------- across runs
def _portable(path: str, root: DataRoot) -> str:
    """``path`` as ``$ARTIBENCH_HOME/…`` when it lies in the data root: no machine's folders in a command."""
    try:
        return "$ARTIBENCH_HOME/" + Path(path).resolve().relative_to(root.path.resolve()).as_posix()
    except ValueError:
        return path


def _budgets(confs: dict[str, dict]) -> str:
    """The frame budgets the runs' episodes ran under, for every method alike."""
    given = sorted({c["max_steps"] for c in confs.values() if c.get("max_steps") is not None})
    env = any(c.get("max_steps", 200) is None for c in confs.values())
    parts = [f"{n} frames per episode" for n in given]
    if env:
        parts.append("each env's max_episode_steps (200 frames for a part's motion, 800 for a chain)")
    return " or ".join(parts) or "not recorded"


@dataclass
class ResultsConfig:
    """Merge evaluation runs from the catalog into one level × method table."""

    run: tuple[str, ...]  # evaluation run ids (one column each)
    out: Path | None = None  # a Markdown file to write (e.g. docs/RESULTS.md); its .csv/.png beside it
    home: Path | None = None
    # the command the document says regenerates it (default: this `artibench results` call)
    regenerate: str | None = None
    labels: tuple[str, ...] = ()  # the runs' column names, in order (default: agent, motion and ablations)

    def __post_init__(self) -> None:
        if self.labels and len(self.labels) != len(self.run):
            raise ValueError(f"ResultsConfig.labels: {len(self.labels)} labels for {len(self.run)} runs")


def results(cfg: ResultsConfig) -> str:
    """The merged table as Markdown (and written to ``cfg.out`` with its provenance, if given).

    Raises:
        KeyError: a run is not an evaluation in the catalog.
        ValueError: the suite file changed since a run (its hash differs): its seeds would not pair.
    """
    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    table, provenance, by_label, conf_of = ResultsTable(), [], {}, {}
    with root.catalog(read_only=True) as catalog:
        confs = {}
        for run_id in cfg.run:
            record = catalog.run_record(run_id, "eval")
            if record is None:
                raise KeyError(f"no evaluation run {run_id!r} in catalog {root.catalog_path}")
            conf, status, metrics = record
            conf = flat_run_config(conf)
            conf["unsupported"] = sorted(set(conf.get("unsupported", [])) | set(metrics.get("not_simulated", [])))
            confs[run_id] = (conf, status)
        labels = dict(zip(cfg.run, cfg.labels, strict=True)) if cfg.labels else {
            run_id: method_label(conf["agent"], conf.get("motion") or "policy", conf.get("ablate", ()))
            for run_id, (conf, _) in confs.items()}
        for run_id, (conf, status) in confs.items():
            suite = load_suite(conf["suite"])
            if suite.sha256 != conf["suite_sha256"]:
                raise ValueError(f"run {run_id!r} used suite {conf['suite']} with sha256 {conf['suite_sha256'][:12]}, "
                                 f"the file now hashes to {suite.sha256[:12]}: its episode seeds no longer pair")
            # runs before level_episodes stored no episodes_per_level: theirs were conf["episodes"] at every level
            per_level = conf.get("episodes_per_level") or {lv: conf["episodes"] for lv in LEVELS}
            manifest = eval_manifest(suite, conf["split_seed"], conf["seeds"], max(per_level.values()))
            label = labels[run_id]
            if list(labels.values()).count(label) > 1:  # two runs of one method: tell them apart
                label = f"{label} [{run_id}]"
            records = catalog.episodes(conf["dataset"])
            part = results_for_run(records, manifest, conf["seeds"], per_level, label, tuple(conf["levels"]))
            table.rows += part.rows
            by_label[label], conf_of[label] = records, conf
            provenance.append((run_id, conf, status, part.notes["predicates"], manifest.sha256))
    text = table.markdown()
    paired = comparisons(default_pairs(conf_of), by_label)
    if paired:
        text += "\n\nPaired on the same episodes (exact McNemar test on the discordant pairs):\n\n" + \
            comparisons_markdown(paired)
    if cfg.out is not None:
        out = Path(cfg.out)
        again = cfg.regenerate or "artibench results --run " + " ".join(cfg.run) + f" --out {out}"
        lock = f", dependencies requirements.lock {lock_sha256()[:12]}" if lock_sha256() else ""
        lines = ["# Results", "", f"Regenerate: `{again}` (from the catalog; code {code_version()}{lock}).", "",
                 table.markdown(), "",
                 "Cells: success rate in % (the predicate after the episode's last action) with its Wilson 95 % "
                 "interval over episodes, (successes/episodes). Budget: " + _budgets(conf_of) + ".", "",
                 "Per cell: successes after any action · episodes whose predicate held at reset (counted as "
                 "failures) · the range of the per-seed success rates (seeds):", "", table.secondary_markdown()]
        if paired:
            lines += ["", "Paired comparisons on the same episodes (by variation and seed): how the pairs split, "
                      "the difference of the success rates and the exact McNemar test on the discordant pairs "
                      "(two-sided):", "", comparisons_markdown(paired)]
        lines += ["", "| run | agent | command | seeds × episodes per variation | suite sha256 | "
                  "split seed / manifest sha256 | predicates | code | status |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for run_id, conf, status, preds, msha in provenance:
            cmd = eval_command({**conf, "run_id": run_id}, lambda path: _portable(path, root))
            per = conf.get("episodes_per_level") or {}
            blocks = (f"{conf['episodes']}" if len(set(per.values())) < 2 else
                      "(" + ", ".join(f"{lv} {n}" for lv, n in sorted(per.items()) if lv in conf["levels"]) + ")")
            lines.append(f"| {run_id} | {conf['agent']} | `{cmd}` | {conf['seeds']} × {blocks} | "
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
