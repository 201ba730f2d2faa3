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

from artibench.datasets import features as F
from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.root import DataRoot, default_home
from artibench.viewer.blueprints import BLUEPRINTS
from artibench.viewer.recording import StoredEpisode, load_episode, write_comparison, write_recording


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


def load_with_pictures(root: DataRoot, record: EpisodeRecord) -> StoredEpisode:
    """``load_episode``, with every frame's pictures rendered again for an episode stored without them
    (``SidecarData.pictures``): the episode is replayed from its seed and actions
    (``envs.replay.render_episode``), so its images, clouds, depth and segmentation are those its run
    would have stored. Should the replay leave the stored states, a one-line note says from which frame
    on the pictures were rendered from the stored states instead."""
    from artibench.envs.factory import RENDER_BACKENDS, check_render_backend
    from artibench.envs.recorder import RecorderConfig
    from artibench.envs.replay import env_for, render_episode

    ep = load_episode(root, record)
    if not ep.sidecar.pictures or ep.frames is None:
        return ep
    backend = {v: k for k, v in RENDER_BACKENDS.items()}.get(ep.sidecar.metadata.get("renderer", ""), "cpu")
    try:
        check_render_backend(backend)
    except ValueError:
        print(f"note: episode {record.uid} was rendered on {backend}, which this machine lacks; rendering on the cpu",
              file=sys.stderr)
        backend = "cpu"
    env = env_for(record, render_backend=backend)
    try:
        cfg = RecorderConfig(n_points=int(ep.sidecar.pictures.get("n_points", 1024)))
        rendered = render_episode(env, record.seed, ep.sidecar, ep.frames[F.ACTION], ep.frames[F.SUCCESS], cfg)
    finally:
        env.close()
    if rendered.diverged_at is not None:
        print(f"note: episode {record.uid}: its replay left the stored states at frame {rendered.diverged_at} (another "
              "simulator build?); the pictures from there on are rendered from the stored states", file=sys.stderr)
    ep.sidecar.cameras = rendered.episode.sidecar.cameras
    return StoredEpisode(record, ep.sidecar, {**rendered.episode.frames, **ep.frames})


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
        path = write_comparison(root, records, out, start_frame=cfg.frame or 0, loader=load_with_pictures)
    else:
        out = Path(cfg.out) if cfg.out is not None else root.path / "recordings" / f"{records[0].uid}.rrd"
        path = write_recording(root, records[0], out, layout=cfg.layout, start_frame=cfg.frame,
                               loader=load_with_pictures)
    if cfg.spawn:
        open_in_viewer([path])
    return path
