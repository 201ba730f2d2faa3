"""Split manifests: (level, split, task, variation, episode seed) rows, content-hashed.

The manifest is a pure function of (suite file bytes, seed, episode counts): the same inputs give
the same bytes. Episode seeds are drawn per (split, variation) from a generator keyed by the
suite's sha256, the split seed and the variation id; training seeds come from [0, 2^30) and test
seeds from [2^30, 2^31), so no test episode can replay a training episode.

``check_leakage`` enforces the generalization axes on the rows themselves: no L1 part, L2
instance or L3 category of the test split may appear in the training rows, and no seed may be
shared between the splits.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from artibench.datasets.atomic import write_bytes_atomic
from artibench.datasets.suite import Suite

TRAIN_SEEDS = (0, 2**30)
TEST_SEEDS = (2**30, 2**31)
COLUMNS = ("level", "split", "task", "variation", "episode_seed")


class LeakageError(ValueError):
    """A test-time novelty (part, instance, category or seed) appears in the training rows."""


@dataclass(frozen=True)
class SplitRow:
    level: str
    split: str
    task: str
    variation: str
    episode_seed: int


@dataclass(frozen=True)
class Manifest:
    """A split manifest and its identity."""

    suite: str
    suite_sha256: str
    seed: int
    rows: tuple[SplitRow, ...]

    def to_csv(self) -> bytes:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(COLUMNS)
        for r in self.rows:
            w.writerow([r.level, r.split, r.task, r.variation, r.episode_seed])
        return buf.getvalue().encode()

    @property
    def sha256(self) -> str:
        """Content hash of the CSV bytes (what a dataset card and a run record cite)."""
        return hashlib.sha256(self.to_csv()).hexdigest()

    def rows_of(self, split: str, level: str | None = None) -> list[SplitRow]:
        return [r for r in self.rows if r.split == split and (level is None or r.level == level)]


def _seeds(suite: Suite, seed: int, split: str, variation: str, n: int) -> list[int]:
    key = hashlib.sha256(f"{suite.sha256}|{seed}|{split}|{variation}".encode()).digest()
    rng = np.random.default_rng(int.from_bytes(key[:8], "little"))
    lo, hi = TRAIN_SEEDS if split == "train" else TEST_SEEDS
    out: list[int] = []
    seen: set[int] = set()
    while len(out) < n:  # rejection keeps the draw order stable (no set iteration order involved)
        s = int(rng.integers(lo, hi))
        if s not in seen:
            seen.add(s)
            out.append(s)
    return sorted(out)


def build_manifest(suite: Suite, seed: int, train_episodes: int = 50, test_episodes: int = 25) -> Manifest:
    """All rows of the suite's splits for ``seed``.

    Args:
        suite: the validated suite.
        seed: the split seed.
        train_episodes: episodes per training variation (the paper: 50 demonstrations per task).
        test_episodes: episodes per test variation and evaluation seed.
    """
    if seed < 0 or train_episodes < 1 or test_episodes < 1:
        raise ValueError(f"seed must be >= 0 and episode counts >= 1, got {seed}, {train_episodes}, {test_episodes}")
    rows = []
    for v in sorted(suite.variations.values(), key=lambda v: (v.split != "train", v.level, v.id)):
        n = train_episodes if v.split == "train" else test_episodes
        rows += [SplitRow(v.level, v.split, v.task, v.id, s) for s in _seeds(suite, seed, v.split, v.id, n)]
    manifest = Manifest(suite.name, suite.sha256, seed, tuple(rows))
    check_leakage(suite, manifest)
    return manifest



def eval_manifest(suite: Suite, split_seed: int, seeds: int, episodes: int) -> Manifest:
    """The split manifest an evaluation draws from: the standard one (25 test episodes per variation)
    unless ``seeds × episodes`` (``episodes``: the most any level runs per variation and seed) needs more."""
    return build_manifest(suite, split_seed, test_episodes=max(25, seeds * episodes))


def check_leakage(suite: Suite, manifest: Manifest) -> None:
    """Raise LeakageError naming the first leak: a test novelty present in the training rows."""
    train = manifest.rows_of("train")
    test = manifest.rows_of("test")
    var = suite.variations
    train_parts = {(var[r.variation].instance, var[r.variation].part) for r in train}
    train_instances = {var[r.variation].instance for r in train}
    train_categories = {suite.instances[i].category for i in train_instances}
    for r in test:
        v = var[r.variation]
        cat = suite.instances[v.instance].category
        if r.level == "L1" and (v.instance, v.part) in train_parts:
            raise LeakageError(f"L1 part {v.instance}.{v.part} of {v.id!r} appears in the training rows")
        if r.level == "L2" and v.instance in train_instances:
            raise LeakageError(f"L2 instance {v.instance!r} of {v.id!r} appears in the training rows")
        if r.level == "L3" and cat in train_categories:
            raise LeakageError(f"L3 category {cat!r} of {v.id!r} appears in the training rows")
    shared = {r.episode_seed for r in train} & {r.episode_seed for r in test}
    if shared:
        raise LeakageError(f"{len(shared)} episode seeds are in both splits, e.g. {min(shared)}")


def manifest_dirname(split_seed: int, episodes_per_variation: int | None) -> str:
    """``seed-<k>`` for the standard manifest (50 train / 25 test episodes per variation), ``seed-<k>-n<n>``
    for one drawn with another count (its seeds are the first ``n`` of the standard draw, but the file
    differs, and the standard one must stay where evaluations expect it)."""
    return f"seed-{split_seed}" + (f"-n{episodes_per_variation}" if episodes_per_variation else "")


def write_manifest(manifest: Manifest, directory: Path, overwrite: bool = False) -> Path:
    """Write ``manifest.csv`` and ``manifest.json`` (suite, hashes, counts) atomically.

    An existing manifest with the same content is left as it is; a different one is an error
    naming both hashes unless ``overwrite``.
    """
    directory = Path(directory)
    csv_path = directory / "manifest.csv"
    data = manifest.to_csv()
    if csv_path.is_file():
        old = hashlib.sha256(csv_path.read_bytes()).hexdigest()
        if old == manifest.sha256:
            return csv_path
        if not overwrite:
            raise FileExistsError(
                f"{csv_path} holds a different manifest (sha256 {old[:12]}, new {manifest.sha256[:12]}): "
                "the suite file changed since it was written; pass --overwrite to replace it"
            )
    directory.mkdir(parents=True, exist_ok=True)
    counts: dict[str, int] = {}
    for r in manifest.rows:
        counts[f"{r.split}/{r.level}"] = counts.get(f"{r.split}/{r.level}", 0) + 1
    meta = {"suite": manifest.suite, "suite_sha256": manifest.suite_sha256, "seed": manifest.seed,
            "sha256": manifest.sha256, "rows": len(manifest.rows), "counts": counts}
    for path, payload in ((csv_path, data), (directory / "manifest.json", json.dumps(meta, indent=2).encode())):
        write_bytes_atomic(path, payload)
    return csv_path
