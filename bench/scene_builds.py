"""Building one variation's scene after the previous one was freed, with and without SAPIEN's
renderer kept alive between scenes (``envs.factory.keep_renderer_warm``).

    python bench/scene_builds.py [--variations 4]

Generation and evaluation close and free one variation's scene before they build the next. For
each of the first ``--variations`` training variations of ArtiBench-S it times ``make_env`` (which
resets the scene and renders its first observation) after the previous scene was freed: once
with the idle render system dropped each time (SAPIEN then tears its renderer down, and the next
first picture builds it again), once as ``make_env`` runs by default. Prints seconds per build.
"""

from __future__ import annotations

import argparse
import gc
import statistics
import time

from artibench.datasets.suite import load_suite
from artibench.envs import factory
from artibench.envs.suite_envs import task_spec_for


def builds(specs, keep: bool) -> list[float]:
    out = []
    for spec in specs:
        if not keep:
            factory._WARM.clear()  # nothing holds the renderer once the scene below is freed
        t = time.perf_counter()
        env = factory.make_env(spec)
        out.append(time.perf_counter() - t)
        env.close()
        del env
        gc.collect()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--variations", type=int, default=4)
    args = ap.parse_args()
    suite = load_suite("artibench-s")
    vids = [v for v, var in suite.variations.items() if var.split == "train"][: args.variations]
    specs = [task_spec_for(suite, suite.variations[v]) for v in vids]
    builds(specs[:1], keep=True)  # the process's first renderer, paid once by either mode
    for keep in (False, True):
        t = builds(specs, keep)
        label = "renderer kept (default)" if keep else "renderer rebuilt each time"
        print(f"{label:28s} {statistics.mean(t):6.2f} s per scene build  "
              f"({', '.join(f'{x:.2f}' for x in t)})")


if __name__ == "__main__":
    main()
