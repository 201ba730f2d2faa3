"""`artibench stats`: success and memory-growth tables, and PNG plots of both."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from artibench.datasets.reports import report
from artibench.datasets.root import DataRoot, default_home


@dataclass
class StatsConfig:
    """Where the catalog is and where the figures go."""

    home: Path | None = None
    out: Path | None = None  # default <home>/stats


def _fmt(names, rows) -> str:
    widths = [max(len(str(n)), *(len(_cell(r[i])) for r in rows)) if rows else len(str(n)) for i, n in enumerate(names)]
    line = lambda vals: "  ".join(str(v).ljust(w) for v, w in zip(vals, widths, strict=True))  # noqa: E731
    return "\n".join([line(names)] + [line([_cell(v) for v in r]) for r in rows])


def _cell(v) -> str:
    return f"{v:.3f}" if isinstance(v, float) else str(v)


def stats(cfg: StatsConfig) -> str:
    """Print the tables; write ``success_by_level.png``, ``success_by_task.png``, ``memory_growth.png``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    out = Path(cfg.out) if cfg.out is not None else root.path / "stats"
    with root.catalog(read_only=True) as catalog:
        by_level, by_task, growth, buckets = (report(catalog, n) for n in ("by_level", "by_task", "growth", "buckets"))
    out.mkdir(parents=True, exist_ok=True)
    written = []

    def bar(rows, label_idx, value_idx, title, name):
        fig, ax = plt.subplots(figsize=(max(4, 0.6 * len(rows) + 2), 3.2))
        labels = [" / ".join(str(r[i]) for i in label_idx) for r in rows]
        ax.bar(range(len(rows)), [100 * float(r[value_idx]) for r in rows], color="#4C72B0")
        ax.set_xticks(range(len(rows)), labels, rotation=30, ha="right", fontsize=8)
        ax.set_ylabel("success rate (%)")
        ax.set_ylim(0, 100)
        ax.set_title(title)
        fig.tight_layout()
        fig.savefig(out / name, dpi=120)
        plt.close(fig)
        written.append(out / name)

    bar(by_level[1], (0, 1), 4, "success by level", "success_by_level.png")
    bar(by_task[1], (0, 1, 2), 5, "success by task", "success_by_task.png")
    runs = list(dict.fromkeys(r[1] for r in growth[1]))
    fig, ax = plt.subplots(figsize=(max(5, 0.8 * len(runs) + 3), 3.2))
    for bucket in sorted({r[0] for r in growth[1]}):
        size, xs, ys = 0, [0], [0]
        for step, run in enumerate(runs, start=1):
            size = max([size] + [r[2] for r in growth[1] if r[0] == bucket and r[1] == run])
            xs.append(step)
            ys.append(size)
        ax.step(xs, ys, where="post", marker="o", label=bucket)
    ax.set_xticks(range(len(runs) + 1), ["start"] + [r[-24:] for r in runs], rotation=30, ha="right", fontsize=7)
    ax.yaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel("run")
    ax.set_ylabel("entries")
    ax.set_title("affordance memory size per bucket, per run")
    if growth[1]:
        ax.legend()
    fig.tight_layout()
    fig.savefig(out / "memory_growth.png", dpi=120)
    plt.close(fig)
    written.append(out / "memory_growth.png")
    return "\n\n".join([
        "success by level\n" + _fmt(*by_level), "success by task\n" + _fmt(*by_task),
        "memory per bucket\n" + _fmt(*buckets), "figures\n" + "\n".join(f"  {p}" for p in written),
    ])
