"""Our generator against a bare environment loop and against the peer path, in one run.

    python bench/generator_vs_peers.py [--episodes 4] [--n-points 1024] [--workers N] [--render-backend gpu]

The same quickstart episodes (seeds 0..N-1, the scripted expert, both 128×128 cameras with every
texture the recorder stores) three ways, each timed end to end:
  bare   the env loop alone: reset, expert actions, env.step — nothing recorded or written;
  ours   ``artibench generate`` (physics gate, recording, point clouds, LeRobot dataset, MCAP
         sidecars, catalog, memory) with ``--workers`` (default: its automatic count, printed);
  peer   ManiSkill's ``RecordEpisode`` wrapper (HDF5 trajectories of the same observations) and
         then ``mani_skill.trajectory.convert_to_lerobot`` (LeRobot v3.0, RGB videos).
Prints the seconds of each and the issue's ratios: ours ÷ bare (goal ≤ 1.15) and ours ÷ peer (goal
≤ 0.5). What each path stores differs, and is printed too: ours keeps depth, segmentation,
point clouds, plans and events that the peer's LeRobot dataset does not. ``--render-backend gpu``
renders all three on the CUDA GPU (``envs.factory.RENDER_BACKENDS``).
"""

from __future__ import annotations

import argparse
import logging
import tempfile
import time
from pathlib import Path

from artibench.datasets.tasks import get_task
from artibench.envs.factory import DEFAULT_RENDER_BACKEND, RENDER_BACKENDS, check_render_backend, make_env
from artibench.envs.registry import EXPERTS
from artibench.pipelines.generate import GenerateConfig, generate


def _drive(env, expert, seed: int) -> int:
    obs, _ = env.reset(seed=seed)
    expert.reset(env.unwrapped)
    t = 0
    while (action := expert.act(t, obs)) is not None:
        obs, *_ = env.step(action)
        t += 1
    return t


def bare(spec, seeds: range, render_backend: str) -> tuple[float, int]:
    t0 = time.perf_counter()
    env = make_env(spec, render_backend=render_backend)
    frames = sum(_drive(env, EXPERTS[spec.expert](), s) for s in seeds)
    env.close()
    return time.perf_counter() - t0, frames


def ours(spec, episodes: int, n_points: int, home: Path, workers: int | None, render_backend: str
         ) -> tuple[float, int, str]:
    t0 = time.perf_counter()
    s = generate(GenerateConfig(episodes=episodes, home=home, n_points=n_points, workers=workers, progress=False,
                                render_backend=render_backend))
    seconds = time.perf_counter() - t0
    size = sum(p.stat().st_size for p in home.rglob("*") if p.is_file())
    return seconds, s.frames, f"{size / 2**20:.1f} MB (LeRobot + sidecars + catalog), {s.workers} worker(s)"


def peer(spec, seeds: range, out: Path, render_backend: str) -> tuple[float, float, int, str]:
    from mani_skill.trajectory import convert_to_lerobot
    from mani_skill.utils.wrappers.record import RecordEpisode

    t0 = time.perf_counter()
    env = RecordEpisode(make_env(spec, render_backend=render_backend), str(out / "h5"), save_trajectory=True,
                        trajectory_name="traj", save_video=False, record_reward=False)
    frames = sum(_drive(env, EXPERTS[spec.expert](), s) for s in seeds)
    env.close()  # flushes the last episode
    recorded = time.perf_counter() - t0
    logging.getLogger(convert_to_lerobot.__name__).setLevel(logging.WARNING)
    t1 = time.perf_counter()
    convert_to_lerobot.main(convert_to_lerobot.Args(traj_path=str(out / "h5" / "traj.h5"),
                                                    output_dir=str(out / "lerobot"), fps=20, image_size="128x128",
                                                    task_name=spec.instruction_for(0)))
    converted = time.perf_counter() - t1
    h5 = (out / "h5" / "traj.h5").stat().st_size / 2**20
    lr = sum(p.stat().st_size for p in (out / "lerobot").rglob("*") if p.is_file()) / 2**20
    return recorded, converted, frames, f"{h5:.1f} MB HDF5 + {lr:.1f} MB LeRobot"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=4)
    ap.add_argument("--n-points", type=int, default=1024)
    ap.add_argument("--workers", type=int, default=None, help="generate's workers (default: its automatic count)")
    ap.add_argument("--render-backend", default=DEFAULT_RENDER_BACKEND, choices=sorted(RENDER_BACKENDS),
                    help="where all three paths render (default: %(default)s)")
    args = ap.parse_args()
    check_render_backend(args.render_backend)
    spec = get_task("open_drawer")
    seeds = range(args.episodes)
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        t_bare, f_bare = bare(spec, seeds, args.render_backend)
        t_ours, f_ours, what_ours = ours(spec, args.episodes, args.n_points, d / "ours", args.workers,
                                         args.render_backend)
        rec, conv, f_peer, what_peer = peer(spec, seeds, d / "peer", args.render_backend)
    t_peer = rec + conv
    print(f"episodes {args.episodes} (quickstart open_drawer, seeds 0..{args.episodes - 1}, two 128×128 cameras, "
          f"rendered on {args.render_backend})")
    print(f"bare env loop     {t_bare:7.1f} s  {f_bare} frames  (nothing stored)")
    print(f"ours (generate)   {t_ours:7.1f} s  {f_ours} frames stored  {what_ours}")
    print(f"peer              {t_peer:7.1f} s  {f_peer} frames  (RecordEpisode {rec:.1f} s + convert_to_lerobot "
          f"{conv:.1f} s)  {what_peer}")
    print(f"ours ÷ bare       {t_ours / t_bare:7.2f}  (goal ≤ 1.15)")
    print(f"ours ÷ peer       {t_ours / t_peer:7.2f}  (goal ≤ 0.5)")


if __name__ == "__main__":
    main()
