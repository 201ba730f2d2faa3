"""`artibench suite show` and `artibench splits`: the listing says what is simulated; manifests are written once."""

import pytest

from artibench.datasets.suite import load_suite
from artibench.envs.suite_envs import supported
from artibench.pipelines.splits import SplitsConfig, make_splits, show_suite
from tests.conftest import deep_box_suite


def test_every_artibench_s_variation_is_simulated():
    suite = load_suite("artibench-s")
    assert all(supported(suite, v) for v in suite.variations.values())
    text = show_suite("artibench-s")
    assert "simulated: 48 of 48 variations" in text and "not simulated yet" not in text


def test_the_suite_listing_names_what_is_not_simulated_and_why(tmp_path):
    path = deep_box_suite(tmp_path)
    suite = load_suite(path)
    text = show_suite(str(path))
    missing = [v.id for v in suite.variations.values() if not supported(suite, v)]
    assert set(missing) == {"open_box/box/lid", "open_box/box/lid@L0", "box_store_toy/box/toy_block",
                            "box_store_toy/box/apple"}
    assert f"simulated: {len(suite.variations) - len(missing)} of {len(suite.variations)} variations" in text
    assert f"not simulated yet ({len(missing)}):" in text
    for vid in missing:
        assert f"variation {vid!r}: opening a lid 0.55 m deep" in text
    assert "variation 'drawer_store_stationery/drawer/top/pen':" not in text  # simulated


def test_splits_writes_a_manifest_and_refuses_a_different_one(tmp_path):
    out = make_splits(SplitsConfig(seed=0, train_episodes=1, test_episodes=1, home=tmp_path))
    assert "leakage   none (checked)" in out and "rows      48" in out
    path = tmp_path / "splits" / "artibench-s" / "seed-0" / "manifest.csv"
    before = path.read_bytes()
    # the same bytes again: fine
    assert make_splits(SplitsConfig(seed=0, train_episodes=1, test_episodes=1, home=tmp_path)) == out
    with pytest.raises(FileExistsError, match="holds a different manifest"):
        make_splits(SplitsConfig(seed=0, train_episodes=2, test_episodes=1, home=tmp_path))
    assert path.read_bytes() == before
