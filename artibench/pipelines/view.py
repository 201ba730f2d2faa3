"""`artibench view`: a Rerun recording of any stored episode, from stored data only."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from artibench.datasets.store import DataRoot, default_home
from artibench.viewer.recording import write_recording


@dataclass
class ViewConfig:
    """Which episode to record and where the ``.rrd`` goes."""

    episode: str  # episode uid (or a unique prefix of >= 6 characters)
    out: Path | None = None  # default: <home>/recordings/<uid>.rrd
    home: Path | None = None  # data root; default $ARTIBENCH_HOME or ~/.artibench


def view(cfg: ViewConfig) -> Path:
    """Write the recording and return its path.

    Raises:
        FileNotFoundError: no catalog or no sidecar at the recorded path.
        KeyError: the uid is not in the catalog.
    """
    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    with root.catalog(read_only=True) as catalog:
        record = catalog.episode(cfg.episode)
    out = Path(cfg.out) if cfg.out is not None else root.path / "recordings" / f"{record.uid}.rrd"
    return write_recording(root, record, out)
