"""`artibench quickstart`: the embedded default job, end to end, in a few minutes on 2 cores.

Generates a handful of "open the top drawer" demonstrations (resuming if they are already
there), writes a Rerun recording of the first one, and prints what it wrote where.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from artibench.datasets.root import DataRoot, default_home
from artibench.pipelines.generate import GenerateConfig, GenerateSummary, generate
from artibench.pipelines.view import ViewConfig, view


@dataclass
class QuickstartConfig:
    """The quickstart's few knobs."""

    episodes: int = 5  # demonstrations to generate
    home: Path | None = None  # data root; default $ARTIBENCH_HOME or ~/.artibench


@dataclass
class QuickstartSummary:
    generate: GenerateSummary
    recording: Path
    episode_uid: str

    def render(self) -> str:
        return "\n".join([
            "ArtiBench quickstart — done",
            self.generate.render(),
            f"recording {self.recording}   (open it: rerun {self.recording})",
            "query     artibench memory sql \"SELECT uid, seed, success, frames FROM episodes\"",
        ])


def quickstart(cfg: QuickstartConfig) -> QuickstartSummary:
    gen = generate(GenerateConfig(task="open_drawer", dataset="quickstart/open_drawer",
                                  episodes=cfg.episodes, home=cfg.home, resume=True))
    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    with root.catalog(read_only=True) as catalog:
        stored = [r for r in catalog.episodes("quickstart/open_drawer") if r.episode_index is not None]
    if not stored:
        raise RuntimeError("quickstart produced no successful demonstration to record")
    rrd = view(ViewConfig(episode=stored[0].uid, home=cfg.home))
    return QuickstartSummary(gen, rrd, stored[0].uid)
