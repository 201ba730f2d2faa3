"""Write-behind staging: a spawned writer process finishes and stages episodes while the next one simulates.

Recording an episode (SAPIEN's step, lavapipe's pictures) keeps about 1.2 of two cores busy
(measured: 1.23). What follows a recorded episode — sampling its point clouds (open3d's voxel
pass and farthest-point sampling, about 10 ms a frame), LeRobot's ``save_episode`` (the H.264
encode and the per-feature statistics) and the MCAP sidecar, about 2 s an episode — used to wait
for it. Threads do not help: those steps hold the GIL. ``StageWriter`` runs them in one spawned
process (SAPIEN and torch are not fork-safe) at idle priority, so they use the idle core time.

Contract, the same as staging in line (``finish_and_stage``): every episode is staged atomically
(``DatasetStore.stage``), so the dataset is the same bytes either way. ``submit`` returns once the
episode is queued; ``drain`` returns once every queued episode is staged and raises the first
error a staging raised (the caller's episode order; nothing is lost silently). At most
``max_pending`` episodes are queued: a writer slower than the simulation holds the simulation back
instead of filling memory (an episode in flight is about 50 MB of frames).

Kill safety: the writer dies with the process that started it (``PR_SET_PDEATHSIG`` on Linux, and
a watch on the parent's pid everywhere), so a killed generation leaves no writer behind that could
stage into a dataset another run has opened. Whatever it had not staged is simply not there; a
``.tmp-*`` folder it leaves is removed by the next writer of the dataset.
"""

from __future__ import annotations

import multiprocessing as mp
import multiprocessing.util as mp_util
import os
from collections import deque
from concurrent.futures import Future, ProcessPoolExecutor

from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.store import DatasetStore
from artibench.envs.recorder import RecordedEpisode, RecorderConfig, complete_clouds
from artibench.pipelines.executor import die_with_parent

#: episodes queued for the writer before ``submit`` waits for the oldest
MAX_PENDING = 2


def finish_and_stage(store: DatasetStore, record: EpisodeRecord, ep: RecordedEpisode, keep: bool,
                     cfg: RecorderConfig) -> EpisodeRecord:
    """Sample ``ep``'s deferred clouds and stage it (its frames only when ``keep``); the staged record."""
    if keep:
        complete_clouds(ep, cfg)
    return store.stage(record, ep.frames if keep else None, ep.sidecar)


def _die_with(parent: int) -> None:
    """Writer initializer: idle priority, one native thread, and exit as soon as ``parent`` is gone."""
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        os.environ[var] = "1"
    # the writer only soaks up what the simulation leaves idle: at normal priority it takes CPU
    # from lavapipe's and torch's threads in the simulation (docs/TUNING.md, "The writer"). Its
    # children (LeRobot's encoders) inherit the policy.
    try:
        os.sched_setscheduler(0, os.SCHED_IDLE, os.sched_param(0))
    except (AttributeError, OSError):
        os.nice(19)
    die_with_parent(parent)  # also for a parent that died before this ran, and on other systems
    # a spawned process defaults to spawning its own children too, and LeRobot's save_episode
    # starts a pool of video encoders per episode: spawned, each imports LeRobot again, several
    # times slower (docs/TUNING.md, "The writer"). Forked, as in the main process.
    mp.set_start_method("fork", force=True)
    import torch

    torch.set_num_threads(1)


class StageWriter:
    """One writer process and the queue of episodes sent to it (see the module docstring).

    Args:
        max_pending: episodes queued before ``submit`` waits for the oldest (>= 1).
    """

    def __init__(self, max_pending: int = MAX_PENDING):
        if max_pending < 1:
            raise ValueError(f"StageWriter.max_pending must be >= 1, got {max_pending}")
        self.max_pending = max_pending
        self._pool: ProcessPoolExecutor | None = None
        self._pending: deque[Future] = deque()

    def _started(self) -> ProcessPoolExecutor:
        if self._pool is not None and getattr(self._pool, "_broken", False):
            self._pool = None  # the writer died (its error was raised to whoever waited on it): a new one
        if self._pool is None:
            self._pool = ProcessPoolExecutor(max_workers=1, mp_context=mp.get_context("spawn"),
                                             initializer=_die_with, initargs=(os.getpid(),))
        return self._pool

    def start(self) -> int:
        """Start the writer process now (``submit`` does it too) and return its pid."""
        return self._started().submit(os.getpid).result()

    def submit(self, store: DatasetStore, record: EpisodeRecord, ep: RecordedEpisode, keep: bool,
               cfg: RecorderConfig) -> None:
        """Queue one episode for ``finish_and_stage`` in the writer; waits while ``max_pending`` are queued.

        Raises: the error of an earlier episode's staging, if one failed (``drain`` then says no more).
        """
        while len(self._pending) >= self.max_pending:
            self._pending.popleft().result()
        self._pending.append(self._started().submit(finish_and_stage, store, record, ep, keep, cfg))

    def drain(self) -> None:
        """Wait until every queued episode is staged; raise the first staging error (after waiting for all)."""
        first: BaseException | None = None
        while self._pending:
            try:
                self._pending.popleft().result()
            except BaseException as exc:  # noqa: BLE001 -- waited for the rest, then re-raised
                first = first or exc
        if first is not None:
            raise first

    def close(self) -> None:
        """Drain, then stop the writer process (a later ``submit`` starts a new one)."""
        try:
            self.drain()
        finally:
            if self._pool is not None:
                self._pool.shutdown(wait=True)
                self._pool = None


_WRITER: StageWriter | None = None


def background_writer() -> StageWriter:
    """This process's writer, started on first use and kept for its life (a spawned process
    takes seconds to import its libraries, so generation runs in one process share it)."""
    global _WRITER
    if _WRITER is None:
        _WRITER = StageWriter()
        # at exit, before multiprocessing joins this process's children (the writer is one): an
        # atexit hook alone never runs in a multiprocessing child, which then waited on its writer
        mp_util.Finalize(_WRITER, _WRITER.close, exitpriority=100)
    return _WRITER


def drain_background_writer() -> None:
    """``drain`` this process's writer, if it has one."""
    if _WRITER is not None:
        _WRITER.drain()
