"""LeRobot v3.0 reading and writing, through LeRobot's own classes only.

* ``write_episode_dataset``: one episode → a complete, finalized single-episode dataset
  (``LeRobotDataset.create`` / ``add_frame`` / ``save_episode`` / ``finalize``).
* ``aggregate``: many such datasets → one, with ``lerobot.datasets.aggregate.aggregate_datasets``.
* ``load_dataset``: the stock ``LeRobotDataset(repo_id, root=...)``.

LeRobot is imported inside these functions on purpose: importing it costs ~3 s (torchvision),
which every ``artibench`` command would otherwise pay, ``--help`` and ``suite show`` included.

Why single-episode datasets: LeRobot's parquet files are unreadable until their writer is closed
by ``finalize()``, so a kill mid-recording loses or misaligns data (lerobot #2495, #3522). A
finalized single-episode dataset is durable the moment it is renamed into place.
"""

from __future__ import annotations

import contextlib
import functools
import logging
import os
import shutil
import types
import warnings
from pathlib import Path

import av
import numpy as np
import tqdm

from artibench.datasets import episode_stats
from artibench.datasets.features import TASK, Feature, to_lerobot_features
from artibench.datasets.hub_offline import default_offline

# Nothing is fetched from the Hub at run time unless the user names it; LeRobot only reads local roots.
default_offline()
# SVT-AV1 prints its whole configuration per video at its default level; errors only.
os.environ.setdefault("SVT_LOG", "1")


def quiet_libav() -> None:
    """Errors only from FFmpeg. LeRobot restores libav's default callback after each encode,
    after which libx264 and the mp4 muxer print a dozen lines per video; call this around it."""
    av.logging.set_level(av.logging.ERROR)
    av.logging.set_libav_level(av.logging.ERROR)  # the native threshold, which the default callback obeys


quiet_libav()


@contextlib.contextmanager
def quiet_progress(*modules: types.ModuleType):
    """No progress bars from inside LeRobot for the duration: Hugging Face ``datasets``' (a "Map"
    bar per saved episode) and those of ``modules`` that call ``tqdm.tqdm`` (aggregation's
    "Validate all meta data" and "Copy data and videos", per merge call). Why: a job prints its own
    bar, and theirs, a few per episode from this process and the writer process, break it into
    lines. A module that no longer holds ``tqdm`` as a module is left as it is; states are restored."""
    from datasets.utils import logging as hf_logging

    was_enabled = hf_logging.is_progress_bar_enabled()
    hf_logging.disable_progress_bar()
    saved = {m: m.tqdm for m in modules if isinstance(getattr(m, "tqdm", None), types.ModuleType)}
    for m in saved:
        m.tqdm = types.SimpleNamespace(tqdm=functools.partial(tqdm.tqdm, disable=True))
    try:
        yield
    finally:
        for m, original in saved.items():
            m.tqdm = original
        if was_enabled:
            hf_logging.enable_progress_bar()


ROBOT_TYPE = "panda"
#: H.264, one of LeRobot's valid codecs: on CPU it encodes an episode's videos several times faster
#: than LeRobot's default SVT-AV1 at the same reconstruction error (docs/TUNING.md, "The writer";
#: bench/generation_cost.py); torchcodec decodes it with the system FFmpeg.
VCODEC = "h264"


def write_episode_dataset(
    root: Path,
    repo_id: str,
    fps: int,
    features: dict[str, Feature],
    frames: dict[str, np.ndarray],
    instruction: str,
) -> None:
    """Write one episode as a finalized LeRobot dataset at ``root`` (which must not exist).

    Args:
        root: destination folder.
        repo_id: the dataset's LeRobot repo id (``<org>/<name>``).
        fps: frames per second.
        features: ArtiBench features (see ``features.episode_features``).
        frames: key → array with T rows; string features are (T,) arrays of str, booleans (T,).
        instruction: the episode's language instruction (LeRobot ``task``).
    """
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    episode_stats.install()  # LeRobot's statistics, vectorised: 40× faster on a point cloud, same bits
    n = {k: len(v) for k, v in frames.items()}
    if set(n) != set(features):
        raise ValueError(f"episode frames have keys {sorted(n)}, features expect {sorted(features)}")
    if len(set(n.values())) != 1:
        raise ValueError(f"episode streams have different lengths: {n}")
    ds = LeRobotDataset.create(
        repo_id=repo_id, fps=fps, features=to_lerobot_features(features), root=root,
        robot_type=ROBOT_TYPE, use_videos=True, vcodec=VCODEC,
    )
    try:
        for t in range(next(iter(n.values()))):
            frame = {}
            for key, feat in features.items():
                value = frames[key][t]
                if feat.dtype == "string":
                    value = str(value)
                elif feat.shape == (1,) and np.ndim(value) == 0:
                    value = np.asarray([value], dtype=feat.dtype)
                frame[key] = value
            frame[TASK] = instruction
            ds.add_frame(frame)
        quiet_libav()
        with warnings.catch_warnings(), quiet_progress():
            # LeRobot's stats cast our boolean next.success to uint8 for its histogram, and says so
            warnings.filterwarnings("ignore", message="Converting input from bool", category=RuntimeWarning)
            ds.save_episode()
    finally:
        ds.finalize()
        quiet_libav()


#: sources merged at a time. LeRobot's aggregation appends every source to the destination's
#: current files by reading, concatenating and rewriting them, so merging N one-episode datasets in
#: one call costs O(N²) bytes; merging groups, then the groups, keeps every destination small
#: (``bench/commit_scaling.py``: 200 episodes 2.3 s each in one call, 0.9 s in groups of 8).
GROUP = 8


def aggregate(sources: list[Path], dest: Path, repo_id: str, group: int = GROUP) -> None:
    """Concatenate finalized datasets (in order) into a new dataset at ``dest``.

    More than ``group`` sources are merged ``group`` at a time into temporary datasets beside
    ``dest`` (``<dest>-merge<level>/``, removed at the end), and those the same way, until one call
    merges the rest into ``dest``: the same episodes, frames and indices in the same order."""
    if group < 2:
        raise ValueError(f"aggregate: group must be >= 2, got {group}")
    parts, dest, levels = [Path(s) for s in sources], Path(dest), []
    # one bar over every merge call, on a terminal only (``disable=None``), when there is more than one
    bar = tqdm.tqdm(total=merge_calls(len(parts), group), desc=f"merge {len(parts)} datasets", unit="merge",
                    disable=None if len(parts) > group else True, leave=False)
    try:
        while len(parts) > group:
            work = dest.with_name(f"{dest.name}-merge{len(levels)}")
            shutil.rmtree(work, ignore_errors=True)
            work.mkdir(parents=True)
            levels.append(work)
            merged = []
            for i in range(0, len(parts), group):
                merged.append(work / f"{i // group:06d}")
                _aggregate(parts[i:i + group], merged[-1], repo_id)
                bar.update()
            if len(levels) > 1:  # the level below is merged into this one
                shutil.rmtree(levels[-2], ignore_errors=True)
            parts = merged
        _aggregate(parts, dest, repo_id)
        bar.update()
    finally:
        bar.close()
        for work in levels:
            shutil.rmtree(work, ignore_errors=True)


def merge_calls(sources: int, group: int = GROUP) -> int:
    """How many LeRobot aggregation calls ``aggregate`` makes for ``sources`` datasets."""
    calls = 0
    while sources > group:
        sources = -(-sources // group)
        calls += sources
    return calls + 1


def _aggregate(sources: list[Path], dest: Path, repo_id: str) -> None:
    import lerobot.datasets.aggregate as lerobot_aggregate

    # aggregate_datasets logs every file it copies at INFO; keep the user's console readable
    logging.getLogger().setLevel(max(logging.getLogger().level, logging.WARNING))
    quiet_libav()
    with quiet_progress(lerobot_aggregate):
        lerobot_aggregate.aggregate_datasets(
            repo_ids=[repo_id] * len(sources), aggr_repo_id=repo_id, roots=[Path(s) for s in sources],
            aggr_root=Path(dest),
        )
    quiet_libav()


class DatasetCorrupt(ValueError):
    """A stored dataset's file is missing or unreadable: the message names the file, says what is
    wrong with it and points to ``artibench doctor`` (a data problem, shown without a traceback)."""

    def __init__(self, path: Path, what: str, repo_id: str):
        self.path, self.what = Path(path), what
        super().__init__(f"{path}: {what}; {doctor_hint(repo_id)}")


def first_line(exc: BaseException) -> str:
    """An exception's first line, printable characters only (a damaged file's bytes end up in messages)."""
    text = (str(exc).splitlines() or [""])[0]
    return "".join(ch for ch in text if ch.isprintable())[:160] or type(exc).__name__


def doctor_hint(repo_id: str) -> str:
    return f"check and repair it with `artibench doctor {repo_id.split('/', 1)[-1].replace('__', '/')}`"


def check_files(root: Path, repo_id: str, episodes: list[int] | None = None) -> None:
    """Raise ``DatasetCorrupt`` naming the first missing or unreadable file that ``episodes`` (default
    all) are stored in: the metadata, the data parquet files (their footers), the videos (opened).
    LeRobot would otherwise fail deep inside with a type that does not name the file (a missing
    video surfaces as an ``OfflineModeIsEnabled`` error about the Hub)."""
    import pyarrow.parquet as pq
    from lerobot.datasets.lerobot_dataset import LeRobotDatasetMetadata

    root = Path(root)
    try:
        meta = LeRobotDatasetMetadata(repo_id, root=root)
    except Exception as exc:  # noqa: BLE001 - whatever LeRobot raises, the finding is the folder
        raise DatasetCorrupt(root / "meta", f"the episode metadata is unreadable ({first_line(exc)})",
                             repo_id) from None
    idx = range(meta.total_episodes) if episodes is None else episodes
    data = sorted({root / meta.get_data_file_path(i) for i in idx})
    videos = sorted({root / meta.get_video_file_path(i, k) for i in idx for k in meta.video_keys})
    for path in data + videos:
        if not path.is_file():
            raise DatasetCorrupt(path, "missing", repo_id)
    for path in data:
        try:
            pq.read_metadata(path)
        except Exception as exc:  # noqa: BLE001 - pyarrow raises ArrowInvalid or OSError for a cut file
            raise DatasetCorrupt(path, f"not a readable parquet file ({first_line(exc)})", repo_id) from None
    for path in videos:
        try:
            with av.open(str(path)):
                pass
        except Exception as exc:  # noqa: BLE001 - PyAV's error types vary with the damage
            raise DatasetCorrupt(path, f"not a readable video ({first_line(exc)})", repo_id) from None


def load_dataset(root: Path, repo_id: str, **kwargs):
    """The stock ``LeRobotDataset`` over a local root (no Hub access).

    Raises:
        DatasetCorrupt: a file the requested episodes need is missing or unreadable (named).
    """
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    check_files(root, repo_id, kwargs.get("episodes"))
    try:
        return LeRobotDataset(repo_id, root=Path(root), **kwargs)
    except Exception as exc:  # noqa: BLE001 - its files passed check_files: what is left is their content
        raise DatasetCorrupt(root, f"LeRobotDataset cannot load it ({type(exc).__name__}: {first_line(exc)})",
                             repo_id) from None
