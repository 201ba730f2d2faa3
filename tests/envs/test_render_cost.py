"""The lean scene: the wrist camera mount drawn from a decimated mesh leaves every stored texture
(colour, depth, segmentation, position) of the pictures at rest unchanged while removing most of
the scene's triangles (over a whole expert episode: ``bench/render_lean.py``)."""

import numpy as np
import sapien

from artibench.datasets.tasks import get_task
from artibench.envs.factory import make_env


def _triangles(env) -> int:
    n = 0
    for ent in env.unwrapped.scene.sub_scenes[0].entities:
        body = ent.find_component_by_type(sapien.render.RenderBodyComponent)
        for shape in body.render_shapes if body is not None else []:
            n += sum(len(part.get_triangles()) for part in getattr(shape, "parts", []))
    return n


def _frames(lean: bool):
    env = make_env(get_task("open_drawer"), lean_visuals=lean)
    try:
        obs, _ = env.reset(seed=3)
        hold = np.concatenate([env.unwrapped.agent.robot.get_qpos()[0, :7].numpy(), [1.0]])
        frames = [obs["sensor_data"]]
        for _ in range(3):
            obs, *_ = env.step(hold)
            frames.append(obs["sensor_data"])
        return frames, _triangles(env)
    finally:
        env.close()


def test_the_lean_scene_renders_the_same_pictures_with_fewer_triangles():
    full, full_tris = _frames(lean=False)
    lean, lean_tris = _frames(lean=True)
    assert lean_tris < 0.5 * full_tris  # the mount alone is ~70 % of the triangles
    for a, b in zip(full, lean, strict=True):
        assert a.keys() == b.keys() == {"front_camera", "hand_camera"}
        for cam in a:
            for texture in ("rgb", "depth", "segmentation", "position"):
                np.testing.assert_array_equal(a[cam][texture].numpy(), b[cam][texture].numpy(),
                                              err_msg=f"{cam} {texture}")


def test_decimations_are_cached_on_disk_and_reused(tmp_path, monkeypatch):
    from artibench.envs import lean_visuals

    monkeypatch.setenv("ARTIBENCH_CACHE", str(tmp_path))
    monkeypatch.setattr(lean_visuals, "_MEMO", {})
    grid = np.stack(np.meshgrid(np.arange(20.0), np.arange(20.0)), -1).reshape(-1, 2)
    verts = np.c_[grid, np.sin(grid[:, 0]) * 0.1]  # a rippled 20 × 20 sheet, 722 triangles
    idx = np.arange(400).reshape(20, 20)[:-1, :-1].ravel()
    tris = np.r_[np.c_[idx, idx + 1, idx + 20], np.c_[idx + 1, idx + 21, idx + 20]]
    v, t, n = lean_visuals.decimated(verts, tris, 100)
    assert len(t) <= 100 and v.dtype == np.float32 and n.shape == v.shape
    (cached,) = tmp_path.glob("lean-mesh-*.npz")
    assert not list(tmp_path.glob(".*tmp"))  # written whole, then renamed
    monkeypatch.setattr(lean_visuals, "_MEMO", {})
    again = lean_visuals.decimated(verts, tris, 100)  # from the file
    assert all(np.array_equal(a, b) for a, b in zip((v, t, n), again, strict=True))
    cached.write_bytes(b"not an npz")  # a damaged cache entry is recomputed, not trusted
    monkeypatch.setattr(lean_visuals, "_MEMO", {})
    assert np.array_equal(lean_visuals.decimated(verts, tris, 100)[1], t)
