"""Executors: where the shards of a sharded job (generation) run.

A job is split into chunks — small lists of episodes, consecutive episodes of one variation, so a
worker builds each scene once per chunk — and each chunk runs ``fn(chunk)`` in a worker. Workers
write only their own episodes (each staged atomically under its own name, see ``datasets/store``);
the caller merges the staged episodes afterwards in a fixed order, so the result does not depend on
how many workers ran or which finished first.

``local`` (the default): one worker runs the chunks in this process; more run in a pool of
``spawn``-ed processes (SAPIEN, Vulkan and torch are not fork-safe), each limited to one CPU thread
so that N workers share N cores instead of oversubscribing them.
"""

from __future__ import annotations

import multiprocessing as mp
import os
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import TypeVar

T = TypeVar("T")
R = TypeVar("R")


def _one_thread() -> None:
    """Worker initializer: one thread per worker process for every native pool."""
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "LP_NUM_THREADS"):
        os.environ[var] = "1"
    import torch

    torch.set_num_threads(1)


def run_local(fn: Callable[[T], R], chunks: Iterable[T], workers: int) -> Iterator[tuple[T, R]]:
    """Run ``fn`` over ``chunks``; yield (chunk, result) as each finishes.

    At most ``workers`` chunks are in flight, so a killed parent loses at most that many chunks'
    unfinished episodes (finished ones are already staged).
    """
    chunks = list(chunks)
    if workers <= 1:
        for c in chunks:
            yield c, fn(c)
        return
    with ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn"),
                             initializer=_one_thread) as pool:
        pending = {}
        queue = iter(chunks)
        for c in queue:
            pending[pool.submit(fn, c)] = c
            if len(pending) >= workers:
                break
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                c = pending.pop(fut)
                yield c, fut.result()
                nxt = next(queue, None)
                if nxt is not None:
                    pending[pool.submit(fn, nxt)] = nxt


#: executor name → runner; Ray (``--executor ray``) is not provided yet
EXECUTORS: dict[str, Callable] = {"local": run_local}


def default_workers() -> int:
    """The machine's usable cores (what ``--workers 0`` means)."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def chunked(jobs: list, key: Callable, size: int) -> list[list]:
    """Consecutive runs of ``jobs`` with the same ``key``, cut into lists of at most ``size``."""
    out: list[list] = []
    for job in jobs:
        if out and len(out[-1]) < size and key(out[-1][-1]) == key(job):
            out[-1].append(job)
        else:
            out.append([job])
    return out
