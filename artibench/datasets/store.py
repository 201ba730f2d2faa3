"""The data root and the kill-safe way episodes enter a dataset.

Layout of a data root (``ARTIBENCH_HOME``, default ``~/.artibench``)::

    catalog.duckdb                       the index (see catalog.py)
    datasets/<name>                      symlink → .versions/<flat name>-<stamp>, swapped atomically
    datasets/.versions/<flat>-<stamp>/   a complete LeRobot v3 dataset, plus
        sidecars/<uid>.mcap              one MCAP sidecar per episode
        artibench/episodes.jsonl         the manifest: one EpisodeRecord per episode attempt
    staging/<name>/<uid>/                a finished episode not yet merged: a single-episode
                                         LeRobot dataset, its sidecar and its record
    runs/<run_id>/                       run configs and outputs

Commit protocol (each step leaves the root consistent if the process dies right after it):
  1. ``stage``: an episode is written under a temporary name and renamed into ``staging/``;
  2. ``commit`` = ``prepare`` (the current version and the staged episodes are merged by LeRobot's
     ``aggregate_datasets`` into a new version folder under a temporary name; no catalog needed)
     then ``install`` (the folder is renamed, steps 3-5);
  3. the ``datasets/<name>`` symlink is replaced atomically (``os.replace``);
  4. the catalog is synced from the new manifest in one transaction;
  5. merged staging folders and the old version are removed.
Anything left with a ``.tmp`` name is debris of a killed step and is removed on the next open.
"""

from __future__ import annotations

import fcntl
import json
import os
import shutil
import signal
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

from artibench.datasets.atomic import fsync_dir, write_bytes_atomic
from artibench.datasets.catalog import Catalog
from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.features import OBS_POINTCLOUD, Feature, pointcloud_shape
from artibench.datasets.health import debris, staged_episodes
from artibench.datasets.lerobot_io import aggregate, write_episode_dataset
from artibench.datasets.root import MANIFEST, REPO_ORG, DataRoot, read_manifest, validate_name
from artibench.datasets.sidecar import SidecarData, write_sidecar

#: seconds a writer waits for the dataset lock before it calls the dataset busy
LOCK_WAIT_S = 10.0
#: the lock files this process holds (POSIX locks do not exclude their own process)
_HELD: set[Path] = set()

#: the commit's steps at which ``ARTIBENCH_KILL_AT=<step>`` SIGKILLs the process: the fault-injection
#: tests kill a real run exactly there (tests/pipelines/test_commit_faults.py); unset, nothing happens
KILL_POINTS = ("staged", "merged", "renamed", "linked", "swapped", "synced")


def kill_point(step: str) -> None:
    if os.environ.get("ARTIBENCH_KILL_AT") == step:  # the whole run: its workers stage episodes too
        os.killpg(os.getpgrp(), signal.SIGKILL)


class DatasetExistsError(RuntimeError):
    """The dataset already exists and neither resume nor overwrite was asked for."""


def _write_text_atomic(path: Path, text: str) -> None:
    write_bytes_atomic(path, text.encode())


@dataclass
class CommitResult:
    """What a commit wrote."""

    path: Path
    version: str
    stored_episodes: int
    attempts: int
    frames: int
    new_episodes: int


@dataclass(frozen=True)
class PendingVersion:
    """A merged version not yet swapped in (``DatasetStore.prepare``)."""

    tmp: Path  # the merged dataset, under its temporary name
    final: Path
    version: str
    current: Path | None  # the version it replaces
    records: list[EpisodeRecord]
    new_episodes: int
    cleared: list[Path]  # the staging folders it accounts for (removed once it is installed)


class DatasetStore:
    """Stages and commits the episodes of one dataset. Holds an exclusive lock while open.

    Args:
        root: the data root.
        name: the dataset name (``<suite>/<split>``).
        features: the dataset's features (the same for every episode).
        fps: frames per second.
    """

    def __init__(self, root: DataRoot, name: str, features: dict[str, Feature], fps: int):
        self.root, self.name, self.features, self.fps = root, validate_name(name), features, fps
        self.repo_id = f"{REPO_ORG}/{name.replace('/', '__')}"
        self.link = root.dataset_path(name)
        self.staging = root.staging_path(name)
        self._lock_file = None
        # (version folder, its records) → the version's dataset card, written into it at each commit;
        # set by the pipelines that commit (``pipelines.dataset_card.describe``); None: no card
        self.describe: Callable[[Path, list[EpisodeRecord]], str | None] | None = None
        self._lock_path: Path | None = None

    # ------------------------------------------------------------------ lifecycle
    def __getstate__(self) -> dict:
        """A pickled store (sent to a writer process) is the same dataset without this process's lock:
        the copy stages episodes, and the lock stays with the process that took it."""
        return {**self.__dict__, "_lock_file": None, "_lock_path": None}

    def __enter__(self) -> DatasetStore:
        """Take the dataset's writer lock: a POSIX record lock (``lockf``) on ``staging/.lock``.

        Not ``flock``: a ``flock`` belongs to the open file, which forked children share, and
        LeRobot's ``save_episode`` forks video-encoder processes (``ProcessPoolExecutor``). A
        writer killed mid-save left its lock held by those orphans for longer than the wait
        (test_generate_crash). A POSIX lock belongs to the process alone and dies with it. It
        does not exclude the same process, so a process's own holders are kept in ``_HELD``,
        checked before the file is opened (closing any descriptor of the file would drop the lock).
        """
        lock = (self.staging / ".lock").resolve()
        if lock in _HELD:
            raise RuntimeError(f"dataset {self.name!r} is being written by another process (this one)")
        self.staging.mkdir(parents=True, exist_ok=True)
        self._lock_file = open(lock, "w")
        # a writer that was just killed can leave the lock held for a moment: wait a little before
        # calling the dataset busy
        deadline = time.monotonic() + LOCK_WAIT_S
        while True:
            try:
                fcntl.lockf(self._lock_file, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except OSError:  # EACCES or EAGAIN: held by another process
                if time.monotonic() >= deadline:
                    self._lock_file.close()
                    self._lock_file = None
                    raise RuntimeError(f"dataset {self.name!r} is being written by another process") from None
                time.sleep(0.1)
        _HELD.add(lock)
        self._lock_path = lock
        self._remove_debris()
        return self

    def __exit__(self, *exc) -> None:
        if self._lock_file is not None:
            _HELD.discard(self._lock_path)
            self._lock_file.close()
            self._lock_file = None

    def _remove_debris(self) -> None:
        current = self.link.resolve() if self.link.is_symlink() else None
        for p in debris(self.staging, self.root.versions_dir, self.link, current):
            if p.is_symlink():  # a new link that was never swapped in
                p.unlink()
            else:
                shutil.rmtree(p, ignore_errors=True)

    # ------------------------------------------------------------------ reading
    def exists(self) -> bool:
        """True when the dataset has a committed version or staged episodes."""
        return self.link.is_symlink() or bool(self.staged())

    def manifest(self) -> list[EpisodeRecord]:
        """The committed episode records, in dataset order."""
        return read_manifest(self.link)

    def staged(self) -> list[tuple[Path, EpisodeRecord]]:
        """Finished but uncommitted episodes, ordered by (seed, variation, uid): the commit order, which
        therefore does not depend on which worker staged an episode first."""
        return sorted(staged_episodes(self.staging), key=lambda x: (x[1].seed, x[1].variation, x[1].uid))

    def known_uids(self) -> set[str]:
        return {r.uid for r in self.manifest()} | {r.uid for _, r in self.staged()}

    def require_features(self) -> None:
        """Raise ValueError unless the committed version and every staged episode hold this store's
        features with the same dtypes and shapes, as LeRobot's merge needs them; reads only.

        Why: resumed with other settings (``--n-points``), a run simulated its episodes and failed
        only at the merge, with LeRobot's dump of both feature dicts, leaving staged episodes that
        no later commit of the dataset could take.
        """
        dirs = [self.link.resolve()] if self.link.is_symlink() else []
        dirs += [d / "lerobot" for d, r in self.staged() if r.episode_index is not None]
        for d in dirs:
            info = d / "meta" / "info.json"
            have = json.loads(info.read_text()).get("features", {}) if info.is_file() else None
            for key, want in self.features.items() if have is not None else ():
                got = have.get(key)
                if got is not None and (got.get("dtype"), tuple(got.get("shape", ()))) == (want.dtype, want.shape):
                    continue
                found = "no such feature" if got is None else f"{got.get('dtype')} of shape {tuple(got['shape'])}"
                hint = (f" (--n-points {pointcloud_shape(got)[0]})" if got is not None and key == OBS_POINTCLOUD
                        else "")
                other = (f", or remove {d.parent} to discard that staged episode" if d.parent.parent == self.staging
                         else "")
                raise ValueError(f"dataset {self.name!r}: {info} holds {key!r} as {found}, this run writes "
                                 f"{want.dtype} of shape {want.shape}; pass the settings the dataset was made "
                                 f"with{hint}, or --overwrite{other}")

    # ------------------------------------------------------------------ writing
    def stage(self, record: EpisodeRecord, frames: dict | None, sidecar: SidecarData) -> EpisodeRecord:
        """Write one finished episode to staging, atomically.

        Args:
            record: the episode's record (``sidecar_*`` and ``episode_index`` are filled in here).
            frames: the LeRobot streams (see ``lerobot_io.write_episode_dataset``), or ``None`` to
                keep only the record and sidecar (a failed demonstration).
            sidecar: the MCAP content.
        """
        tmp = self.staging / f".tmp-{record.uid}-{os.getpid()}"
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir(parents=True)
        if frames is not None:
            write_episode_dataset(tmp / "lerobot", self.repo_id, self.fps, self.features, frames,
                                  record.instruction)
        sha = write_sidecar(tmp / "sidecar.mcap", sidecar)
        rel = (self.link / "sidecars" / f"{record.uid}.mcap").relative_to(self.root.path)
        record = replace(record, sidecar_path=str(rel), sidecar_sha256=sha,
                         episode_index=0 if frames is not None else None)
        _write_text_atomic(tmp / "record.json", json.dumps(record.to_dict()))
        fsync_dir(tmp)
        final = self.staging / record.uid
        shutil.rmtree(final, ignore_errors=True)
        os.replace(tmp, final)
        fsync_dir(self.staging)
        kill_point("staged")
        return record

    def commit(self, catalog: Catalog, overwrite: bool = False) -> CommitResult:
        """Merge staged episodes into a new version and swap it in (see the module docstring).

        Args:
            catalog: an open read-write catalog, synced at the end.
            overwrite: start from nothing instead of the current version.
        """
        return self.install(self.prepare(overwrite), catalog)

    def prepare(self, overwrite: bool = False) -> PendingVersion:
        """Step 2 of the commit: the merged new version, still under its temporary name. It needs no
        catalog, so a caller holds the catalog's lock only for ``install`` (the merge of many
        episodes takes minutes: measured, 72 rollouts about 3 min, which other processes of the
        root would otherwise spend waiting for the catalog). Call it holding this dataset's lock."""
        base = [] if overwrite else self.manifest()
        everything = self.staged()
        staged = [(d, r) for d, r in everything if r.uid not in {b.uid for b in base}]
        current = self.link.resolve() if self.link.is_symlink() else None
        tmp, final, version = self.new_version_dirs()

        sources = []
        if current is not None and any(r.episode_index is not None for r in base):
            sources.append(current)
        sources += [d / "lerobot" for d, r in staged if r.episode_index is not None]
        if sources:
            aggregate(sources, tmp, self.repo_id)
        else:
            tmp.mkdir(parents=True)
        (tmp / "sidecars").mkdir(exist_ok=True)
        (tmp / MANIFEST).parent.mkdir(parents=True, exist_ok=True)

        records, index = [], 0
        for rec in base:
            os.link(current / "sidecars" / f"{rec.uid}.mcap", tmp / "sidecars" / f"{rec.uid}.mcap")
            records.append(rec)
            index += rec.episode_index is not None
        for d, rec in staged:
            shutil.copy2(d / "sidecar.mcap", tmp / "sidecars" / f"{rec.uid}.mcap")
            stored = rec.episode_index is not None
            records.append(replace(rec, episode_index=index if stored else None))
            index += stored
        if self.describe is not None:  # the version's card, in its folder before the swap (README.md)
            card = self.describe(tmp, records)
            if card is not None:
                _write_text_atomic(tmp / "README.md", card)
        kill_point("merged")
        return PendingVersion(tmp, final, version, current, records, len(staged), [d for d, _ in everything])

    def install(self, pending: PendingVersion, catalog: Catalog) -> CommitResult:
        """Steps 3-5 of the commit: swap ``pending`` in, sync ``catalog``, remove what it merged."""
        self._install(pending.tmp, pending.final, pending.version, pending.records, catalog)
        for d in pending.cleared:  # the merged episodes, and any already in the base
            shutil.rmtree(d, ignore_errors=True)
        if pending.current is not None and pending.current != pending.final:
            shutil.rmtree(pending.current, ignore_errors=True)
        stored = [r for r in pending.records if r.episode_index is not None]
        return CommitResult(self.link, pending.version, len(stored), len(pending.records),
                            sum(r.frames for r in stored), pending.new_episodes)

    def new_version_dirs(self) -> tuple[Path, Path, str]:
        """(temporary dir, final dir, version name) for a new version of this dataset."""
        flat = self.name.replace("/", "__")
        version = f"{flat}-{time.strftime('%Y%m%dT%H%M%S')}-{time.time_ns() % 10**9:09d}"
        self.root.versions_dir.mkdir(parents=True, exist_ok=True)
        return self.root.versions_dir / f".tmp-{version}", self.root.versions_dir / version, version

    def _install(self, tmp: Path, final: Path, version: str, records: list[EpisodeRecord], catalog: Catalog) -> None:
        """Write the manifest into ``tmp``, rename it to ``final``, swap the link, sync the catalog."""
        _write_text_atomic(tmp / MANIFEST, "".join(json.dumps(r.to_dict()) + "\n" for r in records))
        fsync_dir(tmp)
        os.replace(tmp, final)
        kill_point("renamed")
        self.link.parent.mkdir(parents=True, exist_ok=True)
        tmp_link = self.link.with_name(f".{self.link.name}.tmp-{os.getpid()}")
        if tmp_link.is_symlink():
            tmp_link.unlink()
        os.symlink(os.path.relpath(final, self.link.parent), tmp_link)
        kill_point("linked")
        os.replace(tmp_link, self.link)
        fsync_dir(self.link.parent)
        kill_point("swapped")
        catalog.sync_dataset(self.name, str(self.link.relative_to(self.root.path)), version, records)
        kill_point("synced")

    def replace_version(self, tmp: Path, final: Path, version: str, records: list[EpisodeRecord],
                        catalog: Catalog) -> None:
        """Install a version built in ``tmp`` (LeRobot files + ``sidecars/``) holding ``records``, then
        remove the old version (``doctor --repair``). Same protocol as ``commit``."""
        (tmp / MANIFEST).parent.mkdir(parents=True, exist_ok=True)
        current = self.link.resolve() if self.link.is_symlink() else None
        self._install(tmp, final, version, records, catalog)
        if current is not None and current != final:
            shutil.rmtree(current, ignore_errors=True)

    def discard_staged(self) -> None:
        """Remove staged episodes (used by ``--overwrite`` before regenerating)."""
        for d, _ in self.staged():
            shutil.rmtree(d, ignore_errors=True)
