"""`artibench suite show` and `artibench splits`: the listing says what is simulated; manifests are written once."""

import pytest

from artibench.datasets.suite import load_suite
from artibench.envs.suite_envs import supported
from artibench.pipelines.splits import SplitsConfig, make_splits, show_suite


def test_the_suite_listing_names_what_is_not_simulated_and_why():
    suite = load_suite("artibench-s")
    text = show_suite("artibench-s")
    missing = [v.id for v in suite.variations.values() if not supported(suite, v)]
    assert f"simulated: {len(suite.variations) - len(missing)} of {len(suite.variations)} variations" in text
    assert f"not simulated yet ({len(missing)}):" in text
    for vid in missing:
        assert f"variation {vid!r}:" in text
    assert "variation 'microwave_heat_food/microwave/apple': placing an item through a left-hinged door" in text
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
