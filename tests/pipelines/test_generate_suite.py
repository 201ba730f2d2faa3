"""`generate --suite`: episodes come from the split manifest, unsupported variations are explicit."""

import pytest

from artibench.datasets.root import DataRoot
from artibench.datasets.splits import build_manifest
from artibench.datasets.suite import load_suite
from artibench.envs.suite_envs import UnsupportedVariation
from artibench.pipelines.generate import GenerateConfig, generate
from tests.conftest import N_POINTS, deep_box_suite


def test_suite_split_generation_uses_the_manifest(tmp_path):
    cfg = GenerateConfig(suite="artibench-s", split="train", episodes_per_variation=1,
                         only=("close_drawer/drawer/top",), home=tmp_path, n_points=N_POINTS, progress=False)
    summary = generate(cfg)
    assert cfg.dataset == "artibench-s/train"
    assert (summary.attempted, summary.succeeded, summary.stored_episodes) == (1, 1, 1)
    manifest = build_manifest(load_suite("artibench-s"), 0, 1, 1)
    assert summary.manifest_path.read_bytes() == manifest.to_csv()
    seed = next(r.episode_seed for r in manifest.rows if r.variation == "close_drawer/drawer/top")
    with DataRoot(tmp_path).catalog(read_only=True) as c:
        (row,) = c.episodes("artibench-s/train")
    assert (row.variation, row.seed, row.task, row.level) == ("close_drawer/drawer/top", seed, "close_drawer", "L0")
    assert row.predicate == "prismatic_closed@1" and row.success and row.env_id == "ArtiCloseDrawer-v1"


def test_unsupported_variations_stop_the_run_before_writing(tmp_path):
    suite = deep_box_suite(tmp_path)
    home = tmp_path / "home"
    with pytest.raises(UnsupportedVariation, match="--skip-unsupported"):
        generate(GenerateConfig(suite=str(suite), split="test", episodes_per_variation=1, home=home, progress=False))
    assert not home.exists()
    with pytest.raises(ValueError, match="matches no train variation"):
        generate(GenerateConfig(suite="artibench-s", only=("nothing/*",), home=home, progress=False))
    assert not home.exists()
