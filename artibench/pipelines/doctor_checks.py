"""The committed version's checks and its rebuild without the broken episodes (``doctor``'s parts)."""

from __future__ import annotations

import os
import shutil
from dataclasses import replace
from pathlib import Path

from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.root import DataRoot
from artibench.datasets.store import DatasetStore
from artibench.datasets.validation import (
    Problem,
    check_catalog,
    check_frames,
    check_index,
    check_loader,
    check_sidecars,
)


def diagnose_version(root: DataRoot, name: str, src: Path, records: list[EpisodeRecord],
                     catalog: bool = True) -> list[Problem]:
    """Every problem of the committed version ``src`` of dataset ``name``; ``catalog``: compare the
    catalog's rows too (False when there is no catalog). Reads only."""
    catalog_records = []
    if catalog:
        with root.catalog(read_only=True) as c:
            catalog_records = c.episodes(name)
    sidecar_of = {r.uid: src / "sidecars" / f"{r.uid}.mcap" for r in records}
    problems = check_loader(src, f"artibench/{name.replace('/', '__')}")
    problems += check_index(src, records)
    problems += check_frames(src, records, sidecar_of)
    # without a catalog the manifest's own sha256 is the reference (check_sidecars compares with it)
    problems += [p for p in check_sidecars(records, sidecar_of, {r.uid: r.sidecar_sha256 for r in catalog_records})
                 if catalog or p.check != "catalog"]
    if catalog:
        problems += [p for p in check_catalog(records, catalog_records) if p not in problems]
    return problems


def renumbered(records: list[EpisodeRecord], keep: list[EpisodeRecord]) -> list[EpisodeRecord]:
    """``keep`` with the stored episodes' indices as LeRobot's ``delete_episodes`` renumbers them:
    0..k-1 in their old order (failed attempts without stored frames stay None)."""
    order = sorted(r.episode_index for r in keep if r.episode_index is not None)
    new = {old: i for i, old in enumerate(order)}
    return [r if r.episode_index is None else replace(r, episode_index=new[r.episode_index]) for r in keep]


def rebuild_without(store: DatasetStore, src: Path, records: list[EpisodeRecord], keep: list[EpisodeRecord],
                    catalog) -> list[EpisodeRecord]:
    """Install a new version holding ``keep`` only, built with LeRobot's ``delete_episodes``; returns
    the kept records as installed (renumbered)."""
    from lerobot.datasets.dataset_tools import delete_episodes
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    tmp, final, version = store.new_version_dirs()
    kept_stored = {r.episode_index for r in keep if r.episode_index is not None}
    drop = [r.episode_index for r in records if r.episode_index is not None and r.episode_index not in kept_stored]
    if not kept_stored and drop:
        raise RuntimeError(f"{store.name}: no episode verifies, so repairing would leave nothing; nothing was changed")
    if drop:
        delete_episodes(LeRobotDataset(store.repo_id, root=src), drop, output_dir=tmp, repo_id=store.repo_id)
    else:
        shutil.copytree(src, tmp, ignore=shutil.ignore_patterns("sidecars", "artibench"))
    (tmp / "sidecars").mkdir(exist_ok=True)
    for r in keep:
        os.link(src / "sidecars" / f"{r.uid}.mcap", tmp / "sidecars" / f"{r.uid}.mcap")
    keep = renumbered(records, keep)
    store.replace_version(tmp, final, version, keep, catalog)
    return keep
