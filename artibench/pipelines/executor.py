"""Executors: where the shards of a sharded job (generation) run.

A job is split into chunks — small lists of episodes, consecutive episodes of one variation, so a
worker builds each scene once per chunk — and each chunk runs ``fn(chunk)`` in a worker. Workers
write only their own episodes (each staged atomically under its own name, see ``datasets/store``);
the caller merges the staged episodes afterwards in a fixed order, so the result does not depend on
how many workers ran or which finished first.

``local`` (the default): one worker runs the chunks in this process; more run in a pool of
``spawn``-ed processes (SAPIEN, Vulkan and torch are not fork-safe), each limited to one CPU thread
so that N workers share N cores instead of oversubscribing them, and each dying with the process
that started it (``die_with_parent``): a killed job leaves no worker that goes on staging into a
dataset that a ``--resume`` may have opened. ``ray``: the chunks are Ray tasks,
on a private local Ray (the default) or on a cluster (``--ray-address``); Ray is an optional extra.
"""

from __future__ import annotations

import ctypes
import multiprocessing as mp
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import TypeVar

T = TypeVar("T")
R = TypeVar("R")


#: the native thread pools a worker limits to one thread (LP_: lavapipe, SAPIEN's CPU renderer)
THREAD_VARS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "LP_NUM_THREADS")


#: seconds between a worker's checks that the process that started it is alive
PARENT_POLL_S = 0.2


def die_with_parent(parent: int) -> None:
    """Exit this process as soon as ``parent`` (the pid that started it) is gone.

    Linux: ``PR_SET_PDEATHSIG`` has the kernel send SIGKILL when the parent dies. Everywhere, and
    for a parent that died before the ``prctl``: a daemon thread polls ``os.getppid()`` every
    ``PARENT_POLL_S`` seconds (an orphan is re-parented) and exits at once.

    Why: a pool's workers block on its call queue, whose pipe they hold both ends of, so a parent
    killed with SIGKILL left them running (measured: both workers of a killed ``generate
    --workers 2`` went on simulating and staging their chunks into the data root, then idled).
    """
    if sys.platform.startswith("linux"):
        PR_SET_PDEATHSIG = 1
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_POLL_S)
        os._exit(1)

    threading.Thread(target=watch, name="parent-watch", daemon=True).start()


def _one_thread(parent: int) -> None:
    """Worker initializer: one thread per worker process for every native pool, children forked,
    and an exit when ``parent`` dies (``die_with_parent``).

    A spawned process spawns its own children by default, and LeRobot's ``save_episode`` starts a
    pool of video encoders per episode, each of which would import LeRobot again (staging one
    episode took 7.6–11 s spawned, 2.0 s forked, as in the main process).
    """
    die_with_parent(parent)
    for var in THREAD_VARS:
        os.environ[var] = "1"
    mp.set_start_method("fork", force=True)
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
                             initializer=_one_thread, initargs=(os.getpid(),)) as pool:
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


def run_ray(fn: Callable[[T], R], chunks: Iterable[T], workers: int, address: str | None = None
            ) -> Iterator[tuple[T, R]]:
    """Run ``fn`` over ``chunks`` as Ray tasks (one CPU and one native thread each), at most ``workers``
    in flight; yield (chunk, result) as each finishes.

    ``address``: a running cluster (``ray start --head`` prints it; ``auto`` finds a local one); None
    starts a private local Ray with ``workers`` CPUs and stops it afterwards. Needs the optional extra
    ``pip install 'artibench[ray]'``.
    """
    try:
        import ray
    except ImportError:
        raise RuntimeError("--executor ray needs the ray package: pip install 'artibench[ray]'") from None
    started = not ray.is_initialized()
    if started:
        env = {"env_vars": {v: "1" for v in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "LP_NUM_THREADS")}}
        kwargs = {"address": address} if address else {"num_cpus": max(workers, 1), "include_dashboard": False}
        ray.init(runtime_env=env, log_to_driver=False, configure_logging=False, **kwargs)
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(fn)
        queue, pending = iter(list(chunks)), {}
        for c in queue:
            pending[remote.remote(c)] = c
            if len(pending) >= max(workers, 1):
                break
        while pending:
            (ref,), _ = ray.wait(list(pending), num_returns=1)
            c = pending.pop(ref)
            yield c, ray.get(ref)
            nxt = next(queue, None)
            if nxt is not None:
                pending[remote.remote(nxt)] = nxt
    finally:
        if started:
            ray.shutdown()


#: executor name → runner(fn, chunks, workers, address=None)
EXECUTORS: dict[str, Callable] = {"local": lambda fn, chunks, workers, address=None: run_local(fn, chunks, workers),
                                  "ray": run_ray}


def default_workers() -> int:
    """The machine's usable cores (what ``--workers 0`` means)."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


#: a spawned worker pays ~16 CPU seconds to start (spawn, imports, the renderer's shaders), about an
#: episode's worth; with 4 episodes each, 2 workers ÷ 1 was 1.11 at 8 episodes and 1.68 at 24 on two
#: cores (bench/generation_workers.py, docs/BENCHMARKS.md "Parallel generation")
EPISODES_PER_WORKER = 4
#: a generation worker's resident memory peaked at 1.9 GiB (SAPIEN, torch, LeRobot, an episode's
#: frames); what one is budgeted, so that the automatic count does not run the machine out of memory
WORKER_MEMORY_GIB = 2.5


def available_memory_gib() -> float | None:
    """``MemAvailable`` of ``/proc/meminfo`` in GiB; None where there is no such file."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) / 2**20
    except OSError:
        pass
    return None


def auto_workers(episodes: int, cores: int | None = None, memory_gib: float | None = None) -> int:
    """The worker count a job of ``episodes`` runs on when none is given: one per core
    (``default_workers``), but at most one per ``EPISODES_PER_WORKER`` episodes (a worker's start-up
    is not paid back on fewer) and one per ``WORKER_MEMORY_GIB`` of available memory; at least 1.
    ``cores`` / ``memory_gib`` default to this machine's (a cluster's: ``ray_capacity``)."""
    cores = default_workers() if cores is None else cores
    memory_gib = available_memory_gib() if memory_gib is None else memory_gib
    by_memory = cores if memory_gib is None else int(memory_gib // WORKER_MEMORY_GIB)
    return max(1, min(cores, episodes // EPISODES_PER_WORKER, by_memory))


def ray_capacity(address: str) -> tuple[int, float | None]:
    """(CPUs, memory GiB) of the Ray cluster at ``address``, as Ray counts them for tasks
    (``ray.cluster_resources``: every node's, not only this machine's). Connects for the question
    and disconnects again, unless this process was already connected."""
    try:
        import ray
    except ImportError:
        raise RuntimeError("--executor ray needs the ray package: pip install 'artibench[ray]'") from None
    started = not ray.is_initialized()
    if started:
        ray.init(address=address, log_to_driver=False, configure_logging=False)
    try:
        res = ray.cluster_resources()
    finally:
        if started:
            ray.shutdown()
    memory = res.get("memory")
    return max(1, int(res.get("CPU", 1))), (memory / 2**30 if memory else None)


def resolve_workers(requested: int | None, episodes: int, executor: str = "local", address: str | None = None) -> int:
    """A job's ``--workers``: None → ``auto_workers(episodes)``, 0 → one per core, else as given.

    On a Ray cluster (``executor == "ray"`` with an ``address``) "core" and "memory" are the
    cluster's (``ray_capacity``); a private local Ray (no address) runs on this machine's.
    """
    if requested:
        return requested
    cores, memory = ray_capacity(address) if executor == "ray" and address else (None, None)
    return auto_workers(episodes, cores, memory) if requested is None else cores or default_workers()


def chunked(jobs: list, key: Callable, size: int) -> list[list]:
    """Consecutive runs of ``jobs`` with the same ``key``, cut into lists of at most ``size``."""
    out: list[list] = []
    for job in jobs:
        if out and len(out[-1]) < size and key(out[-1][-1]) == key(job):
            out[-1].append(job)
        else:
            out.append([job])
    return out
