"""``make_env`` keeps SAPIEN's renderer alive across scenes: a scene built after another one was
freed renders exactly the pictures the first scene rendered."""

import gc

import torch

from artibench.datasets.tasks import get_task
from artibench.envs import factory
from artibench.envs.factory import make_env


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
