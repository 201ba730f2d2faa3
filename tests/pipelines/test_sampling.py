"""The training sample order: seeded epochs, resumable mid-way, with per-variation repeats."""

import itertools
from collections import Counter

import numpy as np
import pytest
import torch

from artibench.pipelines.sampling import EpochSampler, parse_oversample, sample_repeats

VARIATIONS = ["open_drawer/drawer/top"] * 3 + ["open_oven/oven3/door"] * 2 + ["close_drawer/drawer/top"] * 4


def _take(sampler: EpochSampler, n: int) -> list[int]:
    return list(itertools.islice(iter(sampler), n))


def test_the_default_order_is_the_seeded_permutation_older_runs_resume_on():
    n, seed = 9, 3
    want = []
    for epoch in range(3):
        g = torch.Generator().manual_seed(seed * 1_000_003 + epoch)
        want += torch.randperm(n, generator=g).tolist()
    assert _take(EpochSampler(n, seed), 3 * n) == want
    assert _take(EpochSampler(n, seed, start=13), 3 * n - 13) == want[13:]


def test_repeats_appear_that_often_in_every_epoch_and_resume_mid_epoch():
    repeats = sample_repeats(VARIATIONS, ["open_*=3"])
    assert repeats.tolist() == [3, 3, 3, 3, 3, 1, 1, 1, 1]
    sampler = EpochSampler(len(VARIATIONS), seed=1, repeats=repeats)
    assert sampler.epoch_length == 19
    stream = _take(sampler, 3 * 19)
    for e in range(3):
        assert Counter(stream[e * 19:(e + 1) * 19]) == {i: int(k) for i, k in enumerate(repeats)}
    assert stream[:19] != stream[19:38]  # each epoch its own permutation
    assert _take(EpochSampler(len(VARIATIONS), seed=1, start=25, repeats=repeats), 19) == stream[25:44]
    assert _take(EpochSampler(len(VARIATIONS), seed=2, repeats=repeats), 19) != stream[:19]


def test_the_first_matching_rule_wins():
    repeats = sample_repeats(VARIATIONS, ["open_drawer/*=4", "open_*=2", "*=1"])
    assert repeats.tolist() == [4, 4, 4, 2, 2, 1, 1, 1, 1]
    assert sample_repeats(VARIATIONS, ["close_drawer/drawer/top=2"]).tolist() == [1] * 5 + [2] * 4


@pytest.mark.parametrize("rule", ["open_*", "open_*=0", "open_*=x", "=2", "open_*=101"])
def test_a_malformed_rule_is_named(rule):
    with pytest.raises(ValueError, match=rf"oversample: '{rule.replace('*', '[*]')}' is not PATTERN=K"):
        parse_oversample([rule])


def test_a_rule_matching_nothing_lists_the_variations():
    with pytest.raises(ValueError, match=r"'open_box\*' matches no variation.*open_oven/oven3/door"):
        sample_repeats(VARIATIONS, ["open_*=2", "open_box*=2"])


def test_repeat_counts_must_cover_every_sample():
    with pytest.raises(ValueError, match="2 repeat counts for 3 samples"):
        EpochSampler(3, 0, repeats=np.array([1, 2]))
