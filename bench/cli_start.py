"""How fast the `artibench` command starts: `--help`, `memory sql "select 1"` and each verb's `--help`.

    python bench/cli_start.py [--repeats 5]

Each figure is the median wall time of ``--repeats`` fresh processes of the installed console
script (Python's start and imports included), against an empty data root made for the purpose.
The goals (issue 54): `artibench --help` at most 0.5 s, `memory sql` at most 1 s on the 2-core machines.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from artibench.cli import VERBS
from artibench.datasets.root import DataRoot


def seconds(cmd: list[str], repeats: int) -> tuple[float, int]:
    times, rc = [], 0
    for _ in range(repeats):
        t0 = time.perf_counter()
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
        times.append(time.perf_counter() - t0)
    return statistics.median(times), rc


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    exe = shutil.which("artibench") or str(Path(sys.executable).parent / "artibench")
    home = Path(tempfile.mkdtemp(prefix="cli-start-"))
    with DataRoot(home).catalog():
        pass  # an empty catalog: `memory sql` opens it read-only
    rows = [("artibench --help", [exe, "--help"], 0.5),
            ('artibench memory sql "select 1"', [exe, "memory", "sql", "select 1", "--home", str(home)], 1.0)]
    rows += [(f"artibench {v} --help", [exe, v, "--help"], None) for v in VERBS]
    print(f"median of {args.repeats} fresh processes each\n")
    print("| command | seconds | exit | goal |\n|---|---|---|---|")
    for name, cmd, goal in rows:
        s, rc = seconds(cmd, args.repeats)
        mark = "" if goal is None else f"≤ {goal} s: {'met' if s <= goal else 'NOT met'}"
        print(f"| `{name}` | {s:.2f} | {rc} | {mark} |")
    shutil.rmtree(home)


if __name__ == "__main__":
    main()
