"""`artibench doctor <dataset> [--repair]`: check a stored dataset and, if asked, repair it.

Checks (``datasets/validation.py``): the stock loader opens it; episode indices and the frame index
are contiguous; frame counts agree across parquet, episode metadata, videos and sidecars; every
sidecar matches its checksum; the catalog's rows are exactly the dataset manifest's records.

``--repair`` keeps the verified prefix: every stored episode before the first one at fault (and
every failed attempt whose sidecar verifies), rebuilds the LeRobot data without the others with
LeRobot's own ``delete_episodes``, installs it as a new version (temporary folder, rename, atomic
link swap — a kill leaves the old version in place), re-syncs the catalog, drops the removed
episodes' memory entries, and says what it removed. A catalog that merely disagrees with an intact
dataset is re-synced from the manifest (the source of truth). What cannot be repaired this way —
a dataset the loader cannot open, a broken frame index — is named, and nothing is changed.
"""

from __future__ import annotations

import os
import shutil
from dataclasses import dataclass, replace
from pathlib import Path

import tyro

from artibench.datasets.store import DataRoot, DatasetStore, default_home, read_manifest
from artibench.datasets.validation import (
    Problem,
    check_catalog,
    check_frames,
    check_index,
    check_loader,
    check_sidecars,
)


@dataclass
class DoctorConfig:
    """Which dataset to check, and whether to repair it."""

    dataset: tyro.conf.Positional[str]  # a dataset name, e.g. quickstart/open_drawer
    repair: bool = False  # truncate to the last verified episode (and re-sync the catalog)
    home: Path | None = None


@dataclass
class DoctorReport:
    dataset: str
    episodes: int
    frames: int
    problems: list[Problem]
    removed: list[str]  # uids removed by --repair
    repaired: bool

    @property
    def exit_code(self) -> int:
        """What ``artibench doctor`` exits with: 1 while a problem it found is left unrepaired, else 0."""
        return 1 if self.problems and not self.repaired else 0

    def render(self) -> str:
        if not self.problems:
            return (f"{self.dataset}: healthy — {self.episodes} stored episodes, {self.frames} frames; loader, index, "
                    "frame counts, sidecar checksums and catalog agree")
        lines = [f"{self.dataset}: {len(self.problems)} problem(s)", *(f"  {p}" for p in self.problems)]
        if self.repaired:
            lines.append(f"repaired: removed {len(self.removed)} episode(s)"
                         + (f" ({', '.join(self.removed)})" if self.removed else "")
                         + f"; {self.episodes} stored episodes, {self.frames} frames remain; catalog re-synced")
        else:
            lines.append("nothing changed (run with --repair to keep the verified episodes)")
        return "\n".join(lines)


def diagnose(root: DataRoot, name: str) -> tuple[Path, list, list[Problem]]:
    """(dataset folder, manifest records, problems) — reads only."""
    link = root.dataset_path(name)
    if not link.exists():
        raise FileNotFoundError(f"no dataset {name!r} under {root.datasets_dir}")
    src = link.resolve()
    records = read_manifest(src)
    with root.catalog(read_only=True) as c:
        catalog_records = c.episodes(name)
    sidecar_of = {r.uid: src / "sidecars" / f"{r.uid}.mcap" for r in records}
    problems = check_loader(src, f"artibench/{name.replace('/', '__')}")
    problems += check_index(src, records)
    problems += check_frames(src, records, sidecar_of)
    problems += check_sidecars(records, sidecar_of, {r.uid: r.sidecar_sha256 for r in catalog_records})
    problems += [p for p in check_catalog(records, catalog_records) if p not in problems]
    return src, records, problems


def _keep(records: list, problems: list[Problem]) -> list:
    bad = {p.uid for p in problems if p.uid}
    stored_bad = [r.episode_index for r in records if r.uid in bad and r.episode_index is not None]
    cut = min(stored_bad) if stored_bad else None
    return [r for r in records
            if r.uid not in bad and (cut is None or r.episode_index is None or r.episode_index < cut)]


def doctor(cfg: DoctorConfig) -> DoctorReport:
    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    if not root.catalog_path.is_file():
        raise FileNotFoundError(f"no catalog at {root.catalog_path}: nothing has been generated under {root.path}")
    with root.catalog():  # upgrades an older catalog's schema; reads only otherwise
        pass
    src, records, problems = diagnose(root, cfg.dataset)
    stored = [r for r in records if r.episode_index is not None]
    report = DoctorReport(cfg.dataset, len(stored), sum(r.frames for r in stored), problems, [], False)
    if not problems or not cfg.repair:
        return report
    fatal = [p for p in problems if p.check in ("loader", "index")]
    if fatal:
        raise RuntimeError(f"{cfg.dataset}: cannot repair automatically ({fatal[0]}); nothing was changed")
    keep = _keep(records, [p for p in problems if p.check != "catalog"])
    removed = [r.uid for r in records if r not in keep]
    store = DatasetStore(root, cfg.dataset, {}, fps=records[0].fps if records else 20)
    with store, root.catalog() as catalog:
        if removed:
            _rebuild(store, src, records, keep, catalog)
            catalog.con.execute("BEGIN TRANSACTION")
            catalog.con.execute(f"DELETE FROM affordance_memory WHERE source_episode IN "
                                f"({', '.join('?' for _ in removed)})", removed)
            catalog.touch_memory()
            catalog.con.execute("COMMIT")
        else:  # only the catalog disagreed: the manifest is the truth
            catalog.sync_dataset(cfg.dataset, str(store.link.relative_to(root.path)), src.name, records)
    kept_stored = [r for r in keep if r.episode_index is not None]
    return replace(report, episodes=len(kept_stored), frames=sum(r.frames for r in kept_stored), removed=removed,
                   repaired=True)


def _rebuild(store: DatasetStore, src: Path, records: list, keep: list, catalog) -> None:
    """A new version holding ``keep`` only, built with LeRobot's ``delete_episodes``."""
    from lerobot.datasets.dataset_tools import delete_episodes
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    tmp, final, version = store.new_version_dirs()
    kept_stored = {r.episode_index for r in keep if r.episode_index is not None}
    drop = [r.episode_index for r in records if r.episode_index is not None and r.episode_index not in kept_stored]
    if not kept_stored:
        raise RuntimeError(f"{store.name}: no episode verifies, so repairing would leave nothing; nothing was changed")
    if drop:
        delete_episodes(LeRobotDataset(store.repo_id, root=src), drop, output_dir=tmp, repo_id=store.repo_id)
    else:
        shutil.copytree(src, tmp, ignore=shutil.ignore_patterns("sidecars", "artibench"))
    (tmp / "sidecars").mkdir(exist_ok=True)
    for r in keep:
        os.link(src / "sidecars" / f"{r.uid}.mcap", tmp / "sidecars" / f"{r.uid}.mcap")
    store.replace_version(tmp, final, version, keep, catalog)
