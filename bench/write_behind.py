"""Write-behind staging against staging in line, alternated in short rounds so that drift cancels.

    python bench/write_behind.py [--episodes 4] [--rounds 3] [--suite artibench-s --only 'open_drawer/*']

This machine's speed drifts by 30 % and more over minutes (the floor of
``bench/generation_profile.py`` read 64–93 ms within an hour), so two long runs, one per setting,
measure the drift as much as the change. Here each round generates the same episodes twice, in
fresh processes and fresh data roots, once with the writer process (``--write-behind``, the
default) and once staging in line (``--no-write-behind``), in alternating order; it prints each
run's wall time (``generate`` alone, imports excluded) and the median of the per-round ratios
in line ÷ write-behind (> 1: the writer is faster). Both datasets are compared, frame for frame.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import statistics
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path


def one_run(home: str, behind: bool, episodes: int, suite: str | None, only: tuple[str, ...]) -> tuple[float, int]:
    """(seconds of ``generate``, frames) for one setting, in this (fresh) process."""
    # as in a command's process: a spawned one would spawn LeRobot's video encoders too (slow)
    mp.set_start_method("fork", force=True)
    import lerobot.datasets.lerobot_dataset  # noqa: F401  (imports are not what is measured)

    from artibench.pipelines.generate import GenerateConfig, generate

    if suite:
        cfg = GenerateConfig(suite=suite, only=only, episodes_per_variation=episodes, home=Path(home),
                             workers=1, write_behind=behind, progress=False)
    else:
        cfg = GenerateConfig(episodes=episodes, home=Path(home), workers=1, write_behind=behind, progress=False)
    t = time.perf_counter()
    summary = generate(cfg)
    return time.perf_counter() - t, summary.frames


def clouds(home: Path) -> bytes:
    """Every stored column of the dataset's parquet files, as bytes (for the comparison)."""
    import pyarrow.parquet as pq

    out = b""
    for f in sorted((home / "datasets").rglob("data/**/*.parquet")):
        table = pq.read_table(f)
        out += b"".join(str(table.column(c).to_pylist()).encode() for c in sorted(table.column_names)
                        if c not in ("timestamp",))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=4, help="episodes (per variation with --suite)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--suite", default=None, help="a suite's train split instead of the quickstart task")
    ap.add_argument("--only", nargs="*", default=[], help="variation patterns of --suite")
    args = ap.parse_args()
    ratios, same = [], True
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.rounds):
            order = (True, False) if r % 2 == 0 else (False, True)
            wall = {}
            for behind in order:
                home = Path(tmp) / f"r{r}-{'behind' if behind else 'inline'}"
                with ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
                    wall[behind], frames = pool.submit(one_run, str(home), behind, args.episodes, args.suite,
                                                       tuple(args.only)).result()
            same &= clouds(Path(tmp) / f"r{r}-behind") == clouds(Path(tmp) / f"r{r}-inline")
            ratios.append(wall[False] / wall[True])
            print(f"round {r}: write-behind {wall[True]:6.1f} s, in line {wall[False]:6.1f} s, {frames} frames, "
                  f"in line ÷ write-behind {ratios[-1]:.3f}", flush=True)
    print(f"median in line ÷ write-behind over {args.rounds} rounds: {statistics.median(ratios):.3f} "
          f"(per round: {', '.join(f'{x:.3f}' for x in ratios)}); datasets identical: {same}")


if __name__ == "__main__":
    main()
