"""Where demo-generation time goes, per control step and per episode, on this machine.

    python bench/generation_cost.py [--steps 40]

Measures: a physics-only env step; a step that renders both 128×128 cameras (rgb, depth,
segmentation, position); the point-cloud fusion per frame; writing one episode (LeRobot encode +
MCAP sidecar); and the raw SAPIEN floor (one 128×128 colour+position picture without ManiSkill).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from artibench.datasets.features import episode_features
from artibench.datasets.lerobot_io import write_episode_dataset
from artibench.datasets.sidecar import write_sidecar
from artibench.datasets.tasks import get_task
from artibench.envs.experts.drawer_expert import DrawerExpert
from artibench.envs.factory import make_env
from artibench.envs.recorder import RecorderConfig, fuse_pointcloud, record_episode


def _hold(env) -> np.ndarray:
    return np.concatenate([env.unwrapped.agent.robot.get_qpos()[0, :7].numpy(), [1.0]])


def time_steps(env, n: int) -> float:
    env.reset(seed=0)
    a = _hold(env)
    for _ in range(5):  # warm-up: shader compilation, caches
        env.step(a)
    t = time.perf_counter()
    for _ in range(n):
        env.step(a)
    return (time.perf_counter() - t) / n * 1e3


def raw_sapien_picture_ms(n: int) -> float:
    import sapien

    scene = sapien.Scene()
    scene.add_ground(0)
    b = scene.create_actor_builder()
    b.add_box_visual(half_size=[0.2, 0.25, 0.3])
    b.build_static().set_pose(sapien.Pose([0.9, 0, 0.3]))
    cam = scene.add_camera("c", 128, 128, 1.1, 0.01, 5.0)
    cam.set_local_pose(sapien.Pose([0, 0, 0.8]))
    for _ in range(3):
        scene.update_render()
        cam.take_picture()
    t = time.perf_counter()
    for _ in range(n):
        scene.update_render()
        cam.take_picture()
        cam.get_picture("Color")
        cam.get_picture("PositionSegmentation")
    return (time.perf_counter() - t) / n * 1e3


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=40)
    args = ap.parse_args()
    import lerobot.datasets.lerobot_dataset  # noqa: F401  (a 3 s one-time import, not per episode)

    spec = get_task("open_drawer")
    state_env = make_env(spec, obs_mode="state_dict")
    physics = time_steps(state_env, args.steps * 5)
    state_env.close()
    env = make_env(spec)
    rendered = time_steps(env, args.steps)
    obs, _ = env.reset(seed=0)
    cfg = RecorderConfig()
    t = time.perf_counter()
    for _ in range(args.steps):
        fuse_pointcloud(obs, env.unwrapped, cfg, {16})
    fusion = (time.perf_counter() - t) / args.steps * 1e3
    t = time.perf_counter()
    ep = record_episode(env, DrawerExpert(), 0, spec.variation, spec.level, cfg)
    episode_s = time.perf_counter() - t
    env.close()
    with tempfile.TemporaryDirectory() as d:
        feats = episode_features(list(cfg.cameras), 128, cfg.n_points)
        t = time.perf_counter()
        write_episode_dataset(Path(d) / "ds", "artibench/bench", 20, feats, ep.frames, "open the top drawer")
        lerobot_s = time.perf_counter() - t
        t = time.perf_counter()
        write_sidecar(Path(d) / "e.mcap", ep.sidecar)
        sidecar_s = time.perf_counter() - t
        sidecar_mb = (Path(d) / "e.mcap").stat().st_size / 1e6
    floor = raw_sapien_picture_ms(args.steps)
    n = ep.num_frames
    print(f"physics-only env step           {physics:8.2f} ms")
    ratio = rendered / max(floor, 1e-9) / 2
    print(f"env step, 2 cameras rendered    {rendered:8.2f} ms  ({ratio:.1f}× the raw floor per camera)")
    print(f"point-cloud fusion per frame    {fusion:8.2f} ms  ({cfg.n_points} points)")
    print(f"raw SAPIEN picture (1 camera)   {floor:8.2f} ms  (colour + position, 128×128)")
    print(f"one episode recorded            {episode_s:8.2f} s   ({n} frames, {episode_s / n * 1e3:.0f} ms/frame)")
    print(f"  LeRobot write                 {lerobot_s:8.2f} s   (H.264 encode + LeRobot's per-feature stats)")
    print(f"  MCAP sidecar write            {sidecar_s:8.2f} s   ({sidecar_mb:.1f} MB)")


if __name__ == "__main__":
    main()
