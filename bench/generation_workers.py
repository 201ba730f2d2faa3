"""Generation throughput with N workers ÷ 1 worker, measured in one run on this machine.

    python bench/generation_workers.py [--episodes 8] [--workers 2] [--render-backend gpu]

Generates the same episodes of the quickstart task twice into fresh data roots — once with one
worker (in-process), once with ``--workers`` spawned worker processes — and prints episodes per
second for each, their ratio (the issue's goal: ≥ 1.8 with 2 workers on 2 cores) and whether the
two datasets hold the same episodes in the same order. Worker start-up (spawn + imports) is
included: it is what a user pays.

It also prints what bounds the ratio: the CPU seconds each run used (this process and every
child it waited for: workers, their writer processes, LeRobot's encoders), the cores that keeps
busy on average (CPU seconds ÷ wall seconds), and the host's steal share over the run (``/proc/stat``:
time the hypervisor gave another guest). If one worker already keeps ``c`` of the machine's ``n``
cores busy, no number of workers can raise throughput by more than ``n ÷ c`` (at the same CPU
seconds per episode); that ceiling is printed beside the ratio.

And it splits each run's wall time at the moments its first and last episodes were staged (a
thread watches the staging folder every 0.1 s): before the first, start-up (the physics gate,
spawning and importing the workers, the first scene, the first episode); between them, the steady
state, whose episodes per second are the pipeline's throughput once it runs; after the last, the
commit (LeRobot's merge, the catalog, the memory). The ratio is printed for the whole job (what a
user waits for) and for the steady state.
"""

from __future__ import annotations

import argparse
import os
import resource
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path

from artibench.datasets.root import DataRoot, read_manifest
from artibench.envs.factory import DEFAULT_RENDER_BACKEND, RENDER_BACKENDS, check_render_backend
from artibench.pipelines.generate import GenerateConfig, generate


@dataclass
class Run:
    seconds: float  # wall
    cpu: float  # CPU seconds of this process and its waited-for descendants
    steal: float  # share of the host's CPU time stolen by the hypervisor over the run
    uids: list[str]
    staged: list[float]  # seconds from the start at which each episode was first seen staged, in order

    @property
    def cores(self) -> float:
        return self.cpu / self.seconds

    @property
    def steady(self) -> float:
        """Episodes per second between the first and the last staged episode."""
        span = self.staged[-1] - self.staged[0] if len(self.staged) > 1 else 0.0
        return (len(self.staged) - 1) / span if span > 0 else float("nan")


class StagingWatch(threading.Thread):
    """Notes the time each episode folder (with its ``record.json``) first appears under ``path``."""

    def __init__(self, path: Path, t0: float):
        super().__init__(daemon=True)
        self.path, self.t0, self.seen, self.stop = path, t0, {}, threading.Event()

    def run(self) -> None:
        while not self.stop.wait(0.1):
            for d in self.path.iterdir() if self.path.is_dir() else []:
                if d.name not in self.seen and (d / "record.json").is_file():
                    self.seen[d.name] = time.perf_counter() - self.t0


def _cpu_seconds() -> float:
    return sum(r.ru_utime + r.ru_stime for r in (resource.getrusage(resource.RUSAGE_SELF),
                                                 resource.getrusage(resource.RUSAGE_CHILDREN)))


def _proc_stat() -> list[int]:
    # the aggregate "cpu" line: user nice system idle iowait irq softirq steal …
    with open("/proc/stat") as f:
        return [int(x) for x in f.readline().split()[1:]]


def run(home: Path, episodes: int, workers: int, render_backend: str = DEFAULT_RENDER_BACKEND) -> Run:
    c0, s0, t = _cpu_seconds(), _proc_stat(), time.perf_counter()
    watch = StagingWatch(DataRoot(home).staging_path("quickstart/open_drawer"), t)
    watch.start()
    generate(GenerateConfig(episodes=episodes, workers=workers, home=home, progress=False,
                            render_backend=render_backend))
    seconds = time.perf_counter() - t
    watch.stop.set()
    watch.join()
    cpu, s1 = _cpu_seconds() - c0, _proc_stat()
    delta = [b - a for a, b in zip(s0, s1, strict=True)]
    steal = delta[7] / max(1, sum(delta[:8])) if len(delta) > 7 else 0.0
    uids = [r.uid for r in read_manifest(DataRoot(home).dataset_path("quickstart/open_drawer").resolve())]
    return Run(seconds, cpu, steal, uids, sorted(watch.seen.values()))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--episodes", type=int, default=8)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--render-backend", default=DEFAULT_RENDER_BACKEND, choices=sorted(RENDER_BACKENDS),
                    help="where both runs render (default: %(default)s)")
    args = ap.parse_args()
    check_render_backend(args.render_backend)
    n = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as tmp:
        one = run(Path(tmp) / "one", args.episodes, 1, args.render_backend)
        many = run(Path(tmp) / "many", args.episodes, args.workers, args.render_backend)
    print(f"episodes            {args.episodes} (quickstart open_drawer, 1024-point clouds, 2 cameras on "
          f"{args.render_backend}), {n} cores")
    for label, r in (("1 worker", one), (f"{args.workers} workers", many)):
        print(f"{label:<19} {r.seconds:7.1f} s   {args.episodes / r.seconds:.3f} episodes/s   "
              f"CPU {r.cpu:7.1f} s = {r.cores:.2f} cores busy   steal {100 * r.steal:.1f} %")
    print(f"throughput ratio    {one.seconds / many.seconds:.2f}  ({args.workers} workers ÷ 1 worker; goal ≥ 1.8)")
    print(f"ceiling             {n / one.cores:.2f}  ({n} cores ÷ the {one.cores:.2f} one worker keeps busy)")
    print(f"CPU per episode     {one.cpu / args.episodes:.1f} s (1 worker)   {many.cpu / args.episodes:.1f} s "
          f"({args.workers} workers)")
    for label, r in (("1 worker", one), (f"{args.workers} workers", many)):
        print(f"{label:<19} start-up {r.staged[0]:6.1f} s   steady {r.staged[-1] - r.staged[0]:6.1f} s "
              f"({len(r.staged)} staged, {r.steady:.3f} episodes/s)   commit {r.seconds - r.staged[-1]:5.1f} s")
    print(f"steady-state ratio  {many.steady / one.steady:.2f}  (between the first and last staged episode)")
    print(f"same dataset        {one.uids == many.uids}  (episode uids in commit order)")


if __name__ == "__main__":
    main()
