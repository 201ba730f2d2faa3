"""``make_env``: SAPIEN's renderer kept alive across scenes (a scene built after another one was
freed renders exactly the pictures the first scene rendered), and the render backend checked."""

import gc

import pytest
import sapien
import torch

from artibench.datasets.tasks import get_task
from artibench.envs import factory
from artibench.envs.factory import check_render_backend, make_env, renderer_of


def _pictures(spec) -> dict:
    env = make_env(spec)
    obs, _ = env.reset(seed=3)
    out = {(cam, k): v.clone() for cam, d in obs["sensor_data"].items() for k, v in d.items()}
    env.close()
    return out


def test_a_scene_built_after_the_last_one_was_freed_renders_the_same_pictures():
    spec = get_task("open_drawer")
    first = _pictures(spec)
    gc.collect()  # the first scene is gone: only the held render system keeps the renderer
    assert len(factory._WARM) == 1
    second = _pictures(spec)
    assert first.keys() == second.keys() and {k for _, k in first} >= {"rgb", "depth", "segmentation"}
    for key in first:
        assert torch.equal(first[key], second[key]), key
    assert int(first[("front_camera", "rgb")].float().std()) > 0  # a real picture, not a blank


def _sapien_finds_cuda() -> bool:
    try:
        sapien.Device("cuda")
    except RuntimeError:
        return False
    return True


def test_the_render_backend_is_checked_by_name_and_by_device():
    with pytest.raises(ValueError, match="EvalConfig.render_backend 'vulkan' is not one of cpu \\| gpu"):
        check_render_backend("vulkan", "EvalConfig.render_backend")
    assert check_render_backend("cpu") == "cpu"
    if _sapien_finds_cuda():  # the gpu-marked tests render there
        assert check_render_backend("gpu") == "gpu"
    else:  # without one, ManiSkill would fall back to the CPU with a warning: refused instead, by name
        with pytest.raises(ValueError, match="render_backend 'gpu' needs a CUDA GPU.*Use 'cpu'"):
            check_render_backend("gpu")
        with pytest.raises(ValueError, match="render_backend 'gpu'"):
            make_env(get_task("open_drawer"), render_backend="gpu")


def test_pictures_come_back_on_the_simulations_device_and_name_their_renderer():
    env = make_env(get_task("open_drawer"))
    try:
        obs, _ = env.reset(seed=0)
        assert renderer_of(env) == "sapien_cpu"
        devices = {v.device for d in obs["sensor_data"].values() for v in d.values()}
        assert devices == {env.unwrapped.device} == {torch.device("cpu")}
    finally:
        env.close()
