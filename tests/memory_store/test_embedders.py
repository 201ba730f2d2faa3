import numpy as np
import pytest

from artibench.memory_store.embedders import CropGeometryEmbedder, make_embedder


def _box_cloud(extents, n=256, seed=0):
    rng = np.random.default_rng(seed)
    return (rng.random((n, 3)) - 0.5) * np.asarray(extents)


def test_deterministic_unit_vectors():
    e = CropGeometryEmbedder()
    crop = np.random.default_rng(1).integers(0, 255, (64, 64, 3), dtype=np.uint8)
    v1, v2 = e.embed(crop, _box_cloud([0.02, 0.4, 0.1])), e.embed(crop, _box_cloud([0.02, 0.4, 0.1]))
    assert v1.shape == (e.dim,) and v1.dtype == np.float32
    assert np.array_equal(v1, v2) and np.linalg.norm(v1) == pytest.approx(1.0, abs=1e-5)


def test_geometry_separates_parts_that_look_alike():
    e = CropGeometryEmbedder()
    crop = np.full((64, 64, 3), 180, dtype=np.uint8)
    drawer = e.embed(crop, _box_cloud([0.02, 0.45, 0.12]))
    drawer_b = e.embed(crop, _box_cloud([0.02, 0.50, 0.13], seed=3))
    lid = e.embed(crop, _box_cloud([0.35, 0.45, 0.02]))
    assert drawer @ drawer_b > drawer @ lid


def test_clip_needs_a_local_path_and_says_so(tmp_path):
    with pytest.raises(FileNotFoundError, match="no local checkpoint"):
        make_embedder("clip", tmp_path / "missing.bin")
    with pytest.raises(ValueError, match="unknown embedder"):
        make_embedder("nope")
