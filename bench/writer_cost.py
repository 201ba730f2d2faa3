"""Where the writer process's CPU goes, per real episode, against the simulation's.

    python bench/writer_cost.py [--episodes 4] [--task open_drawer]

With write-behind (the default) one worker simulates while its writer process finishes each
episode: the clouds' voxel pass and farthest-point sampling, LeRobot's ``save_episode`` (PNG
frames, statistics, parquet, and the H.264 encoders it starts as child processes) and the MCAP
sidecar. Here each step runs in this one process, in line and in turn, on real quickstart
episodes, and is timed in CPU seconds (this process and the children it waited for). The first
episode (first picture, first encode) is printed but left out of the means.

What it bears on: two workers on two cores are at most ``2 · sim ÷ (sim + writer)`` times as fast
as one worker whose writer runs beside it (each of the two pays its own writer), so the writer's
share of an episode's CPU bounds the 2 ÷ 1 goal of issue 9 (≥ 1.8 needs writer ≤ sim ÷ 9).
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import statistics
import tempfile
from pathlib import Path


def cpu() -> float:
    """CPU seconds of this process and of the children it has waited for."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def children() -> float:
    t = os.times()
    return t.children_user + t.children_system


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=4, help="episodes, the first left out of the means")
    ap.add_argument("--task", default="open_drawer")
    args = ap.parse_args()
    if args.episodes < 2:
        ap.error("--episodes must be >= 2 (the first is left out of the means)")
    mp.set_start_method("fork", force=True)  # as in the writer: LeRobot's encoders are forked

    from artibench.datasets.features import episode_features
    from artibench.datasets.lerobot_io import write_episode_dataset
    from artibench.datasets.sidecar import write_sidecar
    from artibench.datasets.tasks import get_task
    from artibench.envs.factory import CAMERA_SIZE, CONTROL_FREQ, make_env
    from artibench.envs.recorder import RecorderConfig, complete_clouds, record_episode
    from artibench.envs.registry import EXPERTS

    spec = get_task(args.task)
    cfg = RecorderConfig(n_points=1024, defer_clouds=True)  # what the writer receives
    features = episode_features(list(cfg.cameras), CAMERA_SIZE, cfg.n_points)
    env, expert = make_env(spec), EXPERTS[spec.expert]()
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        try:
            for seed in range(args.episodes):
                c = cpu()
                ep = record_episode(env, expert, seed, spec.variation, spec.level, cfg)
                sim = cpu() - c
                c = cpu()
                complete_clouds(ep, cfg)
                clouds = cpu() - c
                c, k = cpu(), children()
                write_episode_dataset(Path(scratch) / f"ep{seed}", "bench/writer", CONTROL_FREQ, features,
                                      ep.frames, spec.instruction_for(seed))
                lerobot, encoders = cpu() - c, children() - k
                c = cpu()
                write_sidecar(Path(scratch) / f"ep{seed}.mcap", ep.sidecar)
                sidecar = cpu() - c
                rows.append((ep.num_frames, sim, clouds, lerobot, encoders, sidecar))
                print(f"seed {seed}: {ep.num_frames} frames; simulation {sim:.2f} CPU s; writer: clouds "
                      f"{clouds:.2f}, LeRobot episode {lerobot:.2f} (encoders {encoders:.2f}), sidecar "
                      f"{sidecar:.2f}", flush=True)
        finally:
            env.close()
    kept = rows[1:]

    def mean(i: int) -> float:
        return statistics.fmean(r[i] for r in kept)

    sim, clouds, lerobot, encoders, sidecar = (mean(i) for i in range(1, 6))
    writer = clouds + lerobot + sidecar
    print(f"\nmean of episodes 1…{len(rows) - 1} ({mean(0):.0f} frames): simulation {sim:.2f} CPU s; writer "
          f"{writer:.2f} CPU s = clouds {clouds:.2f} + LeRobot episode {lerobot:.2f} (of it the video encoders "
          f"{encoders:.2f}) + sidecar {sidecar:.2f}")
    print(f"writer ÷ simulation = {writer / sim:.3f}; 2 ÷ 1 ceiling 2·sim ÷ (sim + writer) = "
          f"{2 * sim / (sim + writer):.2f} (goal ≥ 1.8 needs writer ÷ simulation ≤ 0.111)")
    print(f"with no video encoding at all the ceiling would be {2 * sim / (sim + writer - encoders):.2f}")


if __name__ == "__main__":
    main()
