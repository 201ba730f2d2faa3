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

Then the floor the issue names, taken in the same run: whenever generation closes a variation's
scene, the timers pause and, in that variation's scene (the same two 128×128 cameras), a
physics-only env step followed by a raw SAPIEN picture of each camera (``update_render``,
``take_picture``, the ``Color`` and ``PositionSegmentation`` textures: every stored modality comes
from those two) is timed, in this process (lavapipe's default threads, as generation runs) and in
a helper process with one lavapipe thread. Interleaving the floor with generation cancels this
machine's drift (it moved 64 → 93 ms between runs taken minutes apart); the floor's own time is
left out of the wall time. Each setting's floor is weighted by the frames recorded per variation,
and the faster setting is the floor. Prints the generation step ÷ floor (goal ≤ 1.5) and the
real-time factor (simulated seconds ÷ wall seconds at 20 Hz control).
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


class InterleavedFloor:
    """Times the floor of every scene generation closes, between its variations (see the module doc).

    ``per_setting[name][variation]`` is (physics ms, pictures ms); ``seconds`` is the time the
    floor took, to leave out of the wall time.
    """

    def __init__(self, suite_name: str, steps: int):
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        self.suite_name, self.steps = suite_name, steps
        self.per_setting: dict[str, dict[str, tuple[float, float]]] = {"default threads": {}, "LP_NUM_THREADS=1": {}}
        self.n_cams = 0
        self.seconds = 0.0
        self.pool = ProcessPoolExecutor(1, mp_context=mp.get_context("spawn"), initializer=_one_lavapipe_thread)

    def wrap(self, episodes, gen) -> None:
        """Take the floor each time ``close_scene`` closes a scene (between variations, in
        ``episodes``, and after the last, in ``gen``), timers paused."""
        close = episodes.close_scene

        @functools.wraps(close)
        def close_and_floor():
            variations = list(episodes._SCENE)
            close()
            t = time.perf_counter()
            saved = (TIMES.copy(), CALLS.copy())  # the floor's env steps are not generation's
            for vid in variations:
                self.measure(vid)
            for counter, before in zip((TIMES, CALLS), saved, strict=True):
                counter.clear()
                counter.update(before)
            self.seconds += time.perf_counter() - t

        episodes.close_scene = gen.close_scene = close_and_floor

    def measure(self, vid: str) -> None:
        p, q, self.n_cams = floor_in_scene(self.suite_name, vid, self.steps)
        self.per_setting["default threads"][vid] = (p, q)
        p, q, _ = self.pool.submit(floor_in_scene, self.suite_name, vid, self.steps).result()
        self.per_setting["LP_NUM_THREADS=1"][vid] = (p, q)

    def weighted(self, frames: dict[str, int]) -> dict[str, tuple[float, float]]:
        """Each setting's (physics, pictures) in ms, weighted by ``frames`` (variation → frames recorded)."""
        total = sum(frames.values())
        out = {}
        for name, per_var in self.per_setting.items():
            out[name] = (sum(per_var[v][0] * n for v, n in frames.items()) / total,
                         sum(per_var[v][1] * n for v, n in frames.items()) / total)
        return out

    def close(self) -> None:
        self.pool.shutdown()


def _one_lavapipe_thread() -> None:
    import os

    os.environ["LP_NUM_THREADS"] = "1"  # read when the process first renders


def floor_in_scene(suite_name: str, vid: str, steps: int) -> tuple[float, float, int]:
    """``floor_ms`` in variation ``vid``'s scene (here, and in the one-thread helper process)."""
    from artibench.datasets.suite import load_suite
    from artibench.envs.suite_envs import task_spec_for

    suite = load_suite(suite_name)
    return floor_ms(task_spec_for(suite, suite.variations[vid]), steps)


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
    import artibench.pipelines.episodes as episodes
    import artibench.pipelines.generate as gen

    floor = InterleavedFloor(args.suite, args.floor_steps)
    floor.wrap(episodes, gen)
    with tempfile.TemporaryDirectory() as home:
        cfg = GenerateConfig(suite=args.suite, split=args.split, episodes_per_variation=args.episodes_per_variation,
                             home=Path(home), workers=1, write_behind=not args.no_write_behind)
        t = time.perf_counter()
        summary = generate(cfg)
        wall = time.perf_counter() - t - floor.seconds
    floor.close()
    floors = floor.weighted(dict(FRAMES))
    for name, (p, q) in floors.items():
        print(f"floor with {name}: physics {p:.2f} ms + raw pictures {q:.2f} ms")
    phys, pics = min(floors.values(), key=lambda f: f[0] + f[1])
    n_cams = floor.n_cams
    print(f"(the floor took {floor.seconds:.1f} s, left out of the wall time)")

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
    floor_step = phys + pics
    print(f"\nfloor, the same {len(FRAMES)} scenes and {n_cams} cameras (weighted by frames): physics-only env step "
          f"{phys:.2f} ms + raw pictures {pics:.2f} ms = {floor_step:.2f} ms per step")
    print(f"generation step, recording loop    {step_ms:8.2f} ms per frame  = {step_ms / floor_step:.2f}× the floor")
    print(f"generation step, whole pipeline    {whole_ms:8.2f} ms per frame  = {whole_ms / floor_step:.2f}× the floor "
          "(goal ≤ 1.5)")
    print(f"real-time factor at the floor      {50.0 / floor_step:8.3f}   "
          "(20 Hz control: 50 ms of simulated time per step)")


if __name__ == "__main__":
    main()
