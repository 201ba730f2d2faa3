"""Split manifests: byte-stable, seed-dependent, leak-free."""

import dataclasses

import pytest

from artibench.datasets.splits import (
    TEST_SEEDS,
    TRAIN_SEEDS,
    LeakageError,
    SplitRow,
    build_manifest,
    check_leakage,
    write_manifest,
)
from artibench.datasets.suite import load_suite

SUITE = load_suite("artibench-s")


def test_same_inputs_same_bytes_other_seed_other_bytes(tmp_path):
    a, b, c = build_manifest(SUITE, 0), build_manifest(SUITE, 0), build_manifest(SUITE, 1)
    assert a.to_csv() == b.to_csv() and a.sha256 == b.sha256
    assert c.sha256 != a.sha256
    p1 = write_manifest(a, tmp_path / "one")
    p2 = write_manifest(b, tmp_path / "two")
    assert p1.read_bytes() == p2.read_bytes()


def test_rows_cover_every_variation_with_the_asked_counts():
    m = build_manifest(SUITE, 0, train_episodes=50, test_episodes=25)
    per = {}
    for r in m.rows:
        per[r.variation] = per.get(r.variation, 0) + 1
    assert set(per) == set(SUITE.variations)
    assert all(n == (50 if SUITE.variations[v].split == "train" else 25) for v, n in per.items())
    assert all(TRAIN_SEEDS[0] <= r.episode_seed < TRAIN_SEEDS[1] for r in m.rows_of("train"))
    assert all(TEST_SEEDS[0] <= r.episode_seed < TEST_SEEDS[1] for r in m.rows_of("test"))


@pytest.mark.parametrize("leak_variation, message", [
    ("open_drawer/drawer/middle", "L1 part drawer.middle"),
    ("open_drawer_small/drawer_small/top", "L2 instance 'drawer_small'"),
    ("open_trashcan/trashcan/lid", "L3 category 'trashcan'"),
])
def test_leakage_of_a_novelty_into_training_is_caught(leak_variation, message):
    m = build_manifest(SUITE, 0, 2, 2)
    v = SUITE.variations[leak_variation]
    leaked = SplitRow("L0", "train", v.task, v.id, 12345)
    with pytest.raises(LeakageError, match=message):
        check_leakage(SUITE, dataclasses.replace(m, rows=m.rows + (leaked,)))


def test_a_test_seed_in_training_is_caught():
    m = build_manifest(SUITE, 0, 2, 2)
    test_seed = m.rows_of("test")[0].episode_seed
    first = m.rows_of("train")[0]
    leaked = dataclasses.replace(first, episode_seed=test_seed)
    with pytest.raises(LeakageError, match="episode seeds are in both splits"):
        check_leakage(SUITE, dataclasses.replace(m, rows=m.rows + (leaked,)))


def test_a_different_manifest_is_not_overwritten_silently(tmp_path):
    write_manifest(build_manifest(SUITE, 0), tmp_path)
    before = (tmp_path / "manifest.csv").read_bytes()
    with pytest.raises(FileExistsError, match="different manifest"):
        write_manifest(build_manifest(SUITE, 1), tmp_path)
    assert (tmp_path / "manifest.csv").read_bytes() == before
    write_manifest(build_manifest(SUITE, 1), tmp_path, overwrite=True)
    assert (tmp_path / "manifest.csv").read_bytes() != before


def test_the_paper_scale_suite_is_byte_stable_and_leak_free():
    full = load_suite("artibench")
    a, b = build_manifest(full, 0), build_manifest(full, 0)  # build_manifest runs check_leakage
    assert a.to_csv() == b.to_csv()
    assert {r.variation for r in a.rows} == set(full.variations)
    assert len(a.rows_of("train")) == 31 * 50
