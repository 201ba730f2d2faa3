"""The training sample order: seeded epochs, optionally with some variations' samples repeated.

An epoch is a seeded permutation of the sample indices, each index appearing as many times as its
episode's variation is weighted (``--oversample 'open_*=2'``: every sample of a variation whose id
matches ``open_*`` twice per epoch, the others once). The order is a function of (weights, seed,
start), so a run killed and resumed from a checkpoint sees the batches it would have seen.

Why not ``torch.utils.data.WeightedRandomSampler``: it draws with replacement from a fresh
generator, so an epoch neither holds every sample nor can be resumed mid-way without replaying
the draws; integer repeats inside a seeded permutation keep both properties.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Sequence

import numpy as np
import torch
from torch.utils.data import Sampler

MAX_REPEAT = 100


def parse_oversample(rules: Sequence[str]) -> list[tuple[str, int]]:
    """``["PATTERN=K", ...]`` → ``[(pattern, K)]``; a malformed rule raises ValueError naming it.

    ``PATTERN`` is an ``fnmatch`` pattern over variation ids (``open_drawer/drawer/top``; ``*``
    crosses ``/``); ``K`` an integer in [1, MAX_REPEAT]. The first matching rule wins.
    """
    out = []
    for rule in rules:
        pattern, sep, count = str(rule).rpartition("=")
        try:
            k = int(count)
        except ValueError:
            k = -1
        if not sep or not pattern or not 1 <= k <= MAX_REPEAT:
            raise ValueError(f"TrainConfig.oversample: {rule!r} is not PATTERN=K with K an integer in "
                             f"[1, {MAX_REPEAT}] (e.g. 'open_*=2')")
        out.append((pattern, k))
    return out


def sample_repeats(variations: Sequence[str], rules: Sequence[str]) -> np.ndarray:
    """How many times each sample appears per epoch, (n,) int64, from its variation id.

    Raises:
        ValueError: a rule matches none of the variations (the message lists those trained on).
    """
    parsed = parse_oversample(rules)
    names = np.asarray(variations, dtype=object)
    repeats = np.ones(len(names), dtype=np.int64)
    decided = np.zeros(len(names), dtype=bool)
    known = sorted(set(names.tolist()))
    for pattern, k in parsed:
        hit = np.asarray([fnmatch.fnmatchcase(v, pattern) for v in known], dtype=bool)
        if not hit.any():
            raise ValueError(f"TrainConfig.oversample: {pattern!r} matches no variation of the dataset; it holds "
                             f"{known}")
        matched = {v for v, h in zip(known, hit, strict=True) if h}
        rows = np.isin(names, list(matched)) & ~decided
        repeats[rows], decided = k, decided | rows
    return repeats


class EpochSampler(Sampler[int]):
    """Sample indices forever: epoch e is a permutation of the indices (index i ``repeats[i]`` times,
    once each by default) seeded by (seed, e); starts at position ``start`` of the stream.

    Deterministic in (n, repeats, seed, start), which is what lets a resumed run see the batches it
    would have seen.
    """

    def __init__(self, n: int, seed: int, start: int = 0, repeats: np.ndarray | None = None):
        if repeats is not None and len(repeats) != n:
            raise ValueError(f"EpochSampler: {len(repeats)} repeat counts for {n} samples")
        self.n, self.seed, self.start = n, seed, start
        self.index = np.arange(n) if repeats is None else np.repeat(np.arange(n), np.asarray(repeats))

    @property
    def epoch_length(self) -> int:
        return len(self.index)

    def __iter__(self):
        epoch, offset = divmod(self.start, self.epoch_length)
        while True:
            g = torch.Generator().manual_seed(self.seed * 1_000_003 + epoch)
            perm = torch.randperm(self.epoch_length, generator=g).numpy()
            yield from self.index[perm[offset:]].tolist()
            epoch, offset = epoch + 1, 0

    def __len__(self) -> int:  # effectively infinite; DataLoader only needs a number
        return 2**31 - 1
