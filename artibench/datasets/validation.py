"""Checks a stored dataset must pass before it leaves the machine (``artibench publish``).

Each check returns the problems it found, every one naming the file, episode or field at fault;
``validate_dataset`` runs them all and raises ``DatasetInvalid`` listing every problem, so a user
fixes them in one pass. Nothing here writes to disk.

Checks:
  loader       the stock ``LeRobotDataset`` opens the folder and reads its first and last frame;
  sidecars     every episode's sidecar exists and its sha256 matches the catalog's (and the
               dataset manifest's);
  frames       per stored episode the frame count agrees between the data parquet, the episode
               metadata, every camera video (decoded packet count per video file), the sidecar's
               ``/joint_states`` messages and the episode record;
  leakage      a training dataset holds no test variation, no L1 test part, L2 test instance or
               L3 test category of the suite.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import av
import pyarrow.parquet as pq
from mcap.reader import make_reader

from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.lerobot_io import DatasetCorrupt, check_files, first_line
from artibench.datasets.sidecar import sha256_file
from artibench.datasets.suite import Suite

#: the dataset roles: demonstrations to train on, demonstrations of test variations, stored rollouts
ROLES = ("train", "test", "rollout")


@dataclass(frozen=True)
class Problem:
    check: str  # loader | sidecars | frames | index | catalog | leakage
    where: str  # the file, episode or field at fault
    message: str
    uid: str | None = None  # the episode at fault, when one is

    def __str__(self) -> str:
        return f"[{self.check}] {self.where}: {self.message}"


class DatasetInvalid(ValueError):
    """A dataset failed validation; ``problems`` lists every failure."""

    def __init__(self, dataset: str, problems: list[Problem]):
        self.problems = problems
        shown = "\n  ".join(str(p) for p in problems[:20])
        more = f"\n  … and {len(problems) - 20} more" if len(problems) > 20 else ""
        super().__init__(f"dataset {dataset!r} failed validation ({len(problems)} problem(s)); nothing was "
                         f"uploaded:\n  {shown}{more}")


def sidecar_frame_count(path: Path) -> int:
    """The number of frames a sidecar holds: its ``/joint_states`` message count (from the MCAP summary)."""
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    if summary is None or summary.statistics is None:
        raise ValueError(f"{path}: the MCAP file has no summary section")
    ids = [cid for cid, ch in summary.channels.items() if ch.topic == "/joint_states"]
    return sum(summary.statistics.channel_message_counts.get(cid, 0) for cid in ids)


def video_frame_count(path: Path) -> int:
    """The frames in a video file: its non-empty packets (no decoding needed)."""
    with av.open(str(path)) as container:
        stream = container.streams.video[0]
        return sum(1 for packet in container.demux(stream) if packet.size)


def check_loader(dataset_dir: Path, repo_id: str) -> list[Problem]:
    """The stock loader opens the dataset and reads its first and last frame."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    try:
        check_files(dataset_dir, repo_id)
    except DatasetCorrupt as exc:  # the file at fault, named (LeRobot's own error would name the folder)
        return [Problem("loader", str(exc.path), exc.what)]
    try:
        ds = LeRobotDataset(repo_id, root=dataset_dir)
        if len(ds):
            ds[0], ds[len(ds) - 1]
    except Exception as exc:  # any loader failure is the finding, whatever its type
        return [Problem("loader", str(dataset_dir), f"LeRobotDataset cannot load it: {type(exc).__name__}: {exc}")]
    return []


def check_sidecars(records: list[EpisodeRecord], sidecar_of: dict[str, Path],
                   catalog_sha: dict[str, str]) -> list[Problem]:
    """Every record's sidecar exists and hashes to what the catalog (and the record) say."""
    out = []
    for r in records:
        path = sidecar_of.get(r.uid)
        if path is None or not path.is_file():
            out.append(Problem("sidecars", f"episode {r.uid}", f"sidecar missing ({path})", r.uid))
            continue
        sha = sha256_file(path)
        if r.uid not in catalog_sha:  # the catalog is at fault, not the episode: checked against the manifest
            out.append(Problem("catalog", f"episode {r.uid}", "in the dataset manifest but not in the catalog"))
            if sha != r.sidecar_sha256:
                out.append(Problem("sidecars", str(path), "sha256 differs from the dataset manifest's", r.uid))
        elif sha != catalog_sha[r.uid]:
            out.append(Problem("sidecars", str(path), f"sha256 {sha[:12]}… differs from the catalog's "
                               f"{catalog_sha[r.uid][:12]}… (the file changed after it was written)", r.uid))
        elif sha != r.sidecar_sha256:
            out.append(Problem("sidecars", str(path), "sha256 differs from the dataset manifest's", r.uid))
    return out


def check_frames(dataset_dir: Path, records: list[EpisodeRecord], sidecar_of: dict[str, Path]) -> list[Problem]:
    """Frame counts agree between parquet, episode metadata, videos, sidecars and records."""
    from lerobot.datasets.lerobot_dataset import LeRobotDatasetMetadata

    out: list[Problem] = []
    stored = {r.episode_index: r for r in records if r.episode_index is not None}
    if not stored:
        return out
    try:
        meta = LeRobotDatasetMetadata("artibench/validate", root=dataset_dir)
    except Exception as exc:
        return [Problem("frames", str(dataset_dir / "meta"), f"episode metadata unreadable: {exc}")]
    rows: Counter[int] = Counter()
    for path in sorted((dataset_dir / "data").glob("*/*.parquet")):
        try:
            rows.update(pq.read_table(path, columns=["episode_index"]).column("episode_index").to_pylist())
        except Exception as exc:  # pyarrow raises ArrowInvalid/OSError for a cut or foreign file
            return out + [Problem("frames", str(path), f"unreadable parquet: {exc}")]
    per_video: dict[Path, int] = Counter()
    in_video: dict[Path, list[EpisodeRecord]] = {}
    lengths = {int(e["episode_index"]): int(e["length"]) for e in meta.episodes}
    for idx in sorted(set(lengths) | set(stored) | set(rows)):
        rec, length = stored.get(idx), lengths.get(idx)
        where = f"episode_index {idx}" + (f" ({rec.uid})" if rec else "")
        if rec is None:
            out.append(Problem("frames", where, "in the LeRobot data but not in artibench/episodes.jsonl"))
            continue
        counts = {"parquet rows": rows.get(idx, 0), "meta/episodes length": length, "record": rec.frames}
        sidecar = sidecar_of.get(rec.uid)
        if sidecar is not None and sidecar.is_file():
            try:
                counts["sidecar /joint_states"] = sidecar_frame_count(sidecar)
            except Exception as exc:
                out.append(Problem("frames", str(sidecar), f"sidecar unreadable: {exc}", rec.uid))
        if len(set(counts.values())) > 1:
            out.append(Problem("frames", where, "frame counts disagree: "
                               + ", ".join(f"{k} {v}" for k, v in counts.items()), rec.uid))
        if length is not None:
            for key in meta.video_keys:
                path = dataset_dir / meta.get_video_file_path(idx, key)
                per_video[path] += length
                in_video.setdefault(path, []).append(rec)
    for path, expected in sorted(per_video.items()):
        try:
            n = video_frame_count(path)
        except Exception as exc:  # every episode stored in the file is at fault
            what = "video missing" if not path.is_file() else f"video unreadable ({first_line(exc)})"
            out += [Problem("frames", str(path), f"{what}, holds episode {rec.uid}", rec.uid) for rec in in_video[path]]
            continue
        if n != expected:  # the episodes whose frames are not all in the file are at fault, each one
            covered = 0
            for rec in in_video[path]:
                covered += rec.frames
                if covered > n:
                    out.append(Problem("frames", str(path), f"{n} video frames, the episodes stored in it have "
                                       f"{expected}: episode {rec.uid}'s are not all there", rec.uid))
    return out


def check_index(dataset_dir: Path, records: list[EpisodeRecord]) -> list[Problem]:
    """Episode indices are 0..n-1 in manifest order, and the data's global ``index`` is 0..N-1."""
    out = []
    stored = [r.episode_index for r in records if r.episode_index is not None]
    if stored != list(range(len(stored))):
        out.append(Problem("index", str(dataset_dir / "artibench" / "episodes.jsonl"),
                           f"episode indices are not 0..{len(stored) - 1} in order: {stored[:10]}"))
    idx: list[int] = []
    for path in sorted((dataset_dir / "data").glob("*/*.parquet")):
        try:
            idx += pq.read_table(path, columns=["index"]).column("index").to_pylist()
        except Exception as exc:
            out.append(Problem("index", str(path), f"unreadable parquet: {exc}"))
    if idx and sorted(idx) != list(range(len(idx))):
        out.append(Problem("index", str(dataset_dir / "data"), f"the frame index is not contiguous 0..{len(idx) - 1}"))
    return out


def check_catalog(records: list[EpisodeRecord], catalog_records: list[EpisodeRecord]) -> list[Problem]:
    """The catalog's rows for the dataset are exactly its manifest's records (the manifest is the truth)."""
    mine = {r.uid: r for r in records}
    theirs = {r.uid: r for r in catalog_records}
    out = [Problem("catalog", f"episode {u}", "in the catalog but not in the dataset manifest") for u in
           sorted(set(theirs) - set(mine))]
    out += [Problem("catalog", f"episode {u}", "in the dataset manifest but not in the catalog") for u in
            sorted(set(mine) - set(theirs))]
    for u in sorted(set(mine) & set(theirs)):
        a, b = mine[u], theirs[u]
        if (a.episode_index, a.sidecar_sha256, a.frames, a.success) != (b.episode_index, b.sidecar_sha256, b.frames,
                                                                       b.success):
            out.append(Problem("catalog", f"episode {u}", "the catalog row differs from the manifest record"))
    return out


def check_leakage(records: list[EpisodeRecord], suite: Suite) -> list[Problem]:
    """A training dataset holds nothing a test level of ``suite`` is novel for."""
    test = suite.variations_of("test")
    parts = {(v.instance, v.part): v.id for v in test if v.level == "L1"}
    instances = {v.instance: v.id for v in test if v.level == "L2"}
    categories = {suite.instances[v.instance].category: v.id for v in test if v.level == "L3"}
    test_ids = {v.id for v in test}
    out = []
    for r in records:
        where = f"episode {r.uid} (variation {r.variation!r})"
        if r.variation in test_ids:
            out.append(Problem("leakage", where, f"is a test variation ({r.level}) of suite {suite.name!r}"))
        elif (r.instance, r.part) in parts:
            out.append(Problem("leakage", where, f"part {r.instance}.{r.part} is the L1 test part of "
                                                 f"{parts[(r.instance, r.part)]!r}"))
        elif r.instance in instances:
            out.append(Problem("leakage", where, f"instance {r.instance!r} is the L2 test instance of "
                                                 f"{instances[r.instance]!r}"))
        elif r.category in categories:
            out.append(Problem("leakage", where, f"category {r.category!r} is the L3 test category of "
                                                 f"{categories[r.category]!r}"))
    return out


def validate_dataset(name: str, dataset_dir: Path, records: list[EpisodeRecord], sidecar_of: dict[str, Path],
                     catalog_sha: dict[str, str], role: str, suite: Suite | None, repo_id: str) -> None:
    """Run every check on a committed dataset; raise ``DatasetInvalid`` listing all problems.

    Args:
        name: the dataset's name (for messages).
        dataset_dir: the LeRobot dataset folder.
        records: its episode records (``artibench/episodes.jsonl``), failed attempts included.
        sidecar_of: uid → the sidecar file to check.
        catalog_sha: uid → the sidecar sha256 the catalog holds.
        role: one of ``ROLES``; leakage is checked for ``train`` only.
        suite: the suite the leakage check uses (required for role ``train``).
        repo_id: the repo id the loader is opened with.
    """
    if role not in ROLES:
        raise ValueError(f"role must be one of {ROLES}, got {role!r}")
    problems = check_loader(dataset_dir, repo_id)
    problems += check_sidecars(records, sidecar_of, catalog_sha)
    problems += check_frames(dataset_dir, records, sidecar_of)
    if role == "train":
        if suite is None:
            raise ValueError("a training dataset needs a suite to check leakage against")
        problems += check_leakage(records, suite)
    if problems:
        raise DatasetInvalid(name, problems)
