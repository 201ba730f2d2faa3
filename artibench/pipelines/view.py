"""`artibench view`: a Rerun recording of any stored episode (or two side by side), from stored data only.

``--episode <uid>`` takes the uids the catalog returns (``artibench memory sql "SELECT uid FROM
failures WHERE …"``; docs/INSPECTING.md); ``--frame N`` opens the viewer on frame N (default: the
failing frame of a failed episode, else 0); ``--compare <uid> <uid>`` records two episodes of the
same scene (variation and seed) side by side, e.g. two methods on one paired seed.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from artibench.datasets.store import DataRoot, default_home
from artibench.viewer.blueprints import BLUEPRINTS
from artibench.viewer.recording import write_comparison, write_recording


@dataclass
class ViewConfig:
    """Which episode(s) to record and where the ``.rrd`` goes."""

    episode: str | None = None  # episode uid (or a unique prefix of >= 6 characters)
    compare: tuple[str, ...] = ()  # two (or more) uids of the same variation and seed, side by side
    frame: int | None = None  # the frame the viewer opens on (default: the failing frame, else 0)
    layout: str | None = None  # demo | failure (default: by the episode's outcome)
    out: Path | None = None  # default: <home>/recordings/<uid>.rrd (compare-<uid>-<uid>.rrd)
    spawn: bool = False  # also open the recording in the rerun viewer
    home: Path | None = None  # data root; default $ARTIBENCH_HOME or ~/.artibench

    def __post_init__(self) -> None:
        if (self.episode is None) == (not self.compare):
            raise ValueError("give exactly one of --episode <uid> or --compare <uid> <uid>")
        if self.compare and len(self.compare) < 2:
            raise ValueError(f"--compare needs at least two uids, got {list(self.compare)}")
        if self.frame is not None and self.frame < 0:
            raise ValueError(f"--frame must be >= 0, got {self.frame}")
        if self.layout is not None and self.layout not in BLUEPRINTS:
            raise ValueError(f"--layout {self.layout!r} is not one of {sorted(BLUEPRINTS)}")


def open_in_viewer(paths: Sequence[Path]) -> subprocess.Popen:
    """Start the installed ``rerun`` viewer (the rerun-sdk's own, so versions match) on ``paths``."""
    exe = shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun")
    cmd = [exe] if exe else [sys.executable, "-m", "rerun"]
    return subprocess.Popen([*cmd, *map(str, paths)])


def view(cfg: ViewConfig) -> Path:
    """Write the recording and return its path.

    Raises:
        FileNotFoundError: no catalog, or no sidecar at the recorded path.
        KeyError: a uid is not in the catalog.
        ValueError: a frame outside the episode, or episodes of different scenes to compare.
    """
    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    with root.catalog(read_only=True) as catalog:
        records = [catalog.episode(uid) for uid in (cfg.compare or (cfg.episode,))]
    if cfg.compare:
        name = "compare-" + "-".join(r.uid[:8] for r in records)
        out = Path(cfg.out) if cfg.out is not None else root.path / "recordings" / f"{name}.rrd"
        path = write_comparison(root, records, out, start_frame=cfg.frame or 0)
    else:
        out = Path(cfg.out) if cfg.out is not None else root.path / "recordings" / f"{records[0].uid}.rrd"
        path = write_recording(root, records[0], out, layout=cfg.layout, start_frame=cfg.frame)
    if cfg.spawn:
        open_in_viewer([path])
    return path
