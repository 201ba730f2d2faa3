"""Generating a split end to end: wall time, episodes per minute, real-time factor, where the time goes, and the floor.

    python bench/generation_profile.py [--suite artibench-s] [--split train] [--episodes-per-variation 50]
                                       [--floor-steps 30] [--no-write-behind]

Runs ``artibench generate`` in-process (one worker, the default on two cores) into a fresh data
root, with timers wrapped round the stages it passes through: ManiSkill's sensor path
(``update_render``, ``take_picture``, every texture to tensors), the env step, point-cloud fusion,
LeRobot's episode save (its H.264 encoding runs in LeRobot's encoder processes inside it; its
per-feature statistics are timed on their own), the MCAP sidecar, the physics gate, the commit
(LeRobot's aggregation and the catalog sync) and the memory ingest. With one worker, clouds are
sampled and episodes saved in the writer process (``pipelines/stage_writer``), which these timers
do not see: this process's share of it is the time it waited on the writer (``--no-write-behind``
stages in line, so every stage shows here).

Then, in the same run and on the same machine, the floor the issue names: in each generated
variation's scene (the same two 128×128 cameras), weighted by the frames recorded there, a
physics-only env step followed by a raw SAPIEN picture of each camera (``update_render``,
``take_picture``, the ``Color`` and ``PositionSegmentation`` textures: every stored modality comes
from those two), each in a fresh process, with lavapipe's default threads and with one (as
generation runs); the faster is the floor. Prints the generation step ÷ floor (goal ≤ 1.5) and the real-time factor
(simulated seconds ÷ wall seconds at 20 Hz control).
"""

from __future__ import annotations

import argparse
import collections
import functools
import tempfile
import time
from pathlib import Path

import numpy as np

TIMES: collections.Counter = collections.Counter()
CALLS: collections.Counter = collections.Counter()
FRAMES: collections.Counter = collections.Counter()  # recorded frames per variation


def timed(owner, name: str, key: str) -> None:
    """Wrap ``owner.name`` so that its wall time accumulates under ``key`` (re-entrant calls count once)."""
    fn = getattr(owner, name)
    depth = {"n": 0}

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        depth["n"] += 1
        t = time.perf_counter()
        try:
            return fn(*args, **kwargs)
        finally:
            depth["n"] -= 1
            if depth["n"] == 0:
                TIMES[key] += time.perf_counter() - t
                CALLS[key] += 1

    setattr(owner, name, wrapper)


def instrument() -> None:
    import lerobot.datasets.lerobot_dataset as lds
    from mani_skill.envs.sapien_env import BaseEnv

    import artibench.datasets.episode_stats as episode_stats
    import artibench.datasets.store as store
    import artibench.envs.recorder as recorder
    import artibench.pipelines.episodes as episodes
    import artibench.pipelines.generate as gen
    import artibench.pipelines.stage_writer as stage_writer

    timed(BaseEnv, "step", "env step (all)")
    timed(BaseEnv, "_get_obs_sensor_data", "sensor path (render + textures)")
    timed(recorder, "fuse_pointcloud", "point-cloud fusion")
    timed(recorder, "project_cloud", "point-cloud projection")
    # with one worker, clouds are sampled and episodes staged in the writer process: what this
    # process still spends on them is the wait when the writer is behind
    timed(stage_writer.StageWriter, "submit", "waiting on the writer: submit")
    timed(stage_writer.StageWriter, "drain", "waiting on the writer: drain")
    timed(episodes, "record_episode", "recording loop (all)")
    record = episodes.record_episode

    @functools.wraps(record)
    def counted(env, controller, seed, variation, *args, **kwargs):  # frames per variation, for the floor's weights
        ep = record(env, controller, seed, variation, *args, **kwargs)
        FRAMES[variation] += ep.num_frames
        return ep

    episodes.record_episode = counted
    timed(lds.LeRobotDataset, "save_episode", "LeRobot save_episode (all)")
    timed(episode_stats, "episode_stats", "  per-feature statistics")
    timed(store, "write_sidecar", "MCAP sidecar")
    timed(gen, "gate_variations", "physics gate")
    # generate() commits in two steps: the merge outside the catalog's lock, then the install
    timed(store.DatasetStore, "prepare", "commit: merge (LeRobot aggregation)")
    timed(store.DatasetStore, "install", "commit: install + catalog sync")
    timed(episodes, "make_env", "scene builds (make_env)")
    timed(BaseEnv, "reset", "env resets")
    timed(gen, "ingest", "memory ingest")


def floor_ms(spec, steps: int) -> tuple[float, float, int]:
    """(physics-only env step, raw pictures of every camera) in ms, in ``spec``'s scene, and the camera count."""
    from artibench.envs.factory import make_env

    env = make_env(spec, obs_mode="state_dict")
    env.reset(seed=0)
    u = env.unwrapped
    hold = np.concatenate([u.agent.robot.get_qpos()[0, :7].numpy(), [1.0]])
    cams = [s.camera._render_cameras[0] for s in u.scene.sensors.values()]
    phys = pics = 0.0
    for k in range(steps + 5):  # 5 warm-up steps
        t0 = time.perf_counter()
        env.step(hold)
        t1 = time.perf_counter()
        u.scene.update_render(update_sensors=True, update_human_render_cameras=False)
        for c in cams:
            c.take_picture()
        for c in cams:
            c.get_picture("Color")
            c.get_picture("PositionSegmentation")
        t2 = time.perf_counter()
        if k >= 5:
            phys, pics = phys + (t1 - t0), pics + (t2 - t1)
    env.close()
    return phys / steps * 1e3, pics / steps * 1e3, len(cams)


def weighted_floor(suite_name: str, frames: dict[str, int], steps: int, lp_threads: str | None
                   ) -> tuple[float, float, int]:
    """The floor over ``frames``' variations (variation → frames recorded), weighted by frames."""
    import os

    if lp_threads is None:
        os.environ.pop("LP_NUM_THREADS", None)
    else:
        os.environ["LP_NUM_THREADS"] = lp_threads
    from artibench.datasets.suite import load_suite
    from artibench.envs.suite_envs import task_spec_for

    suite = load_suite(suite_name)
    phys = pics = 0.0
    total = sum(frames.values())
    for vid, n in frames.items():
        p, q, n_cams = floor_ms(task_spec_for(suite, suite.variations[vid]), steps)
        phys, pics = phys + p * n / total, pics + q * n / total
    return phys, pics, n_cams


def floor_in_child(suite_name: str, frames: dict[str, int], steps: int, lp_threads: str | None
                   ) -> tuple[float, float, int]:
    """``weighted_floor`` in a fresh spawned process (its own render device)."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
        return pool.submit(weighted_floor, suite_name, frames, steps, lp_threads).result()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="artibench-s")
    ap.add_argument("--split", default="train")
    ap.add_argument("--episodes-per-variation", type=int, default=50)
    ap.add_argument("--floor-steps", type=int, default=30, help="floor steps per variation's scene")
    ap.add_argument("--no-write-behind", action="store_true", help="stage in line, as before the writer process")
    args = ap.parse_args()
    import lerobot.datasets.lerobot_dataset  # noqa: F401  (a one-time import, not part of generation)

    from artibench.pipelines.generate import GenerateConfig, generate

    instrument()
    with tempfile.TemporaryDirectory() as home:
        cfg = GenerateConfig(suite=args.suite, split=args.split, episodes_per_variation=args.episodes_per_variation,
                             home=Path(home), workers=1, write_behind=not args.no_write_behind)
        t = time.perf_counter()
        summary = generate(cfg)
        wall = time.perf_counter() - t
    # the floor in every generated variation's own scene, weighted by the frames recorded there
    # (scenes differ: a lidded box renders faster than a three-drawer cabinet), in fresh processes:
    # lavapipe fixes its thread count when the process first renders, and the floor is taken with
    # whichever setting is faster on this machine (default threads, or one as generation uses)
    floors = {lp: floor_in_child(args.suite, dict(FRAMES), args.floor_steps, lp) for lp in (None, "1")}
    for lp, (p, q, _) in floors.items():
        print(f"floor with LP_NUM_THREADS={lp or 'default'}: physics {p:.2f} ms + raw pictures {q:.2f} ms")
    phys, pics, n_cams = min(floors.values(), key=lambda f: f[0] + f[1])

    frames = summary.frames
    sim_s = frames / 20.0
    print(f"\n{args.suite}/{args.split}, {args.episodes_per_variation} episodes per variation: "
          f"{summary.attempted} attempted, {summary.stored_episodes} stored, {frames} frames")
    print(f"wall time                          {wall:9.1f} s")
    print(f"episodes per minute                {summary.attempted / wall * 60:9.2f}")
    print(f"real-time factor                   {sim_s / wall:9.3f}   ({sim_s:.0f} simulated s at 20 Hz)")
    print("\nwhere the time goes (share of the wall time):")
    for key in ("recording loop (all)", "env step (all)", "sensor path (render + textures)", "point-cloud fusion",
                "point-cloud projection", "waiting on the writer: submit", "waiting on the writer: drain",
                "LeRobot save_episode (all)", "  per-feature statistics", "MCAP sidecar",
                "physics gate", "commit: merge (LeRobot aggregation)", "commit: install + catalog sync",
                "scene builds (make_env)", "env resets", "memory ingest"):
        print(f"  {key:34s} {TIMES[key]:8.1f} s  {100 * TIMES[key] / wall:5.1f} %  ({CALLS[key]} calls)")
    # the recording loop's frames: every stored frame was one env step with both cameras rendered
    step_ms = TIMES["recording loop (all)"] / max(frames, 1) * 1e3
    whole_ms = wall / max(frames, 1) * 1e3
    floor = phys + pics
    print(f"\nfloor, the same {len(FRAMES)} scenes and {n_cams} cameras (weighted by frames): physics-only env step "
          f"{phys:.2f} ms + raw pictures {pics:.2f} ms = {floor:.2f} ms per step")
    print(f"generation step, recording loop    {step_ms:8.2f} ms per frame  = {step_ms / floor:.2f}× the floor")
    print(f"generation step, whole pipeline    {whole_ms:8.2f} ms per frame  = {whole_ms / floor:.2f}× the floor "
          "(goal ≤ 1.5)")
    print(f"real-time factor at the floor      {50.0 / floor:8.3f}   (20 Hz control: 50 ms of simulated time per step)")


if __name__ == "__main__":
    main()
