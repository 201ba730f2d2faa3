"""`artibench doctor <dataset> [--repair] [--rebuild-catalog]`: check a stored dataset episode by
episode and, if asked, repair it without losing a verified episode.

Checks, each problem named with the file it is in:

  loader, index, frames, sidecars, catalog   the committed version (``datasets/validation.py``):
        the stock loader opens it; indices are contiguous; per episode the parquet rows, the episode
        metadata, every video's frames and the sidecar's ``/joint_states`` agree; every sidecar
        matches its sha256; the catalog's rows are the manifest's records;
  staging, debris   what a killed run left beside it (``datasets/health.py``): staged episodes never
        committed, staged copies of committed ones, temporary folders;
  memory            verified successes without their affordance-memory entry (``memory_expected``).

``--repair`` keeps **every** verified episode and drops exactly the broken ones: it rebuilds the
LeRobot data without them with LeRobot's own ``delete_episodes`` (the kept episodes renumbered in
their order), installs it as a new version (temporary folder, rename, atomic link swap — a kill
leaves the old version in place), re-syncs the catalog and drops the removed episodes' memory
entries; it commits staged episodes, removes stale staging and temporary folders, adds missing
memory entries, and says what it did. A missing catalog is rebuilt from the files first
(``catalog_rebuild.py``; ``--rebuild-catalog`` forces it, keeping the old one beside it). What
cannot be repaired this way — a dataset the loader cannot open, a data file that cannot be read —
is named, and nothing is changed.
"""

from __future__ import annotations

import json
import shutil
from dataclasses import dataclass, replace
from pathlib import Path

import tyro

from artibench.agent.registry import grows_memory
from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.health import check_debris, check_staging, debris, staged_episodes
from artibench.datasets.root import DataRoot, default_home, read_manifest
from artibench.datasets.store import DatasetStore
from artibench.datasets.validation import Problem
from artibench.memory_store.bank import BUCKETS, MemoryBank, ingest
from artibench.memory_store.embedders import DEFAULT_EMBEDDER, make_embedder
from artibench.pipelines.catalog_rebuild import rebuild_catalog
from artibench.pipelines.doctor_checks import diagnose_version, rebuild_without
from artibench.pipelines.eval_config import flat_run_config

#: problems that leave no episode to tell apart: repairing them automatically would guess
UNREPAIRABLE = ("loader", "index")


@dataclass
class DoctorConfig:
    """Which dataset to check, and whether to repair it."""

    dataset: tyro.conf.Positional[str]  # a dataset name, e.g. quickstart/open_drawer
    # keep every verified episode and drop the broken ones, commit staged episodes, remove temporary
    # folders, add missing memory entries (a missing catalog is rebuilt first)
    repair: bool = False
    rebuild_catalog: bool = False  # rebuild the catalog from the files first (the old one is kept beside it)
    home: Path | None = None


@dataclass
class DoctorReport:
    dataset: str
    episodes: int
    frames: int
    problems: list[Problem]
    removed: list[str]  # uids removed by --repair
    repaired: bool
    actions: tuple[str, ...] = ()  # what --repair did besides removing episodes

    @property
    def exit_code(self) -> int:
        """What ``artibench doctor`` exits with: 1 while a problem it found is left unrepaired, else 0."""
        return 1 if self.problems and not self.repaired else 0

    def render(self) -> str:
        if not self.problems:
            return "\n".join([*self.actions, f"{self.dataset}: healthy — {self.episodes} stored episodes, "
                               f"{self.frames} frames; loader, index, frame counts, sidecar checksums, catalog, "
                               "staging and memory agree"])
        lines = [f"{self.dataset}: {len(self.problems)} problem(s)", *(f"  {p}" for p in self.problems)]
        if self.repaired:
            lines.append(f"repaired: removed {len(self.removed)} episode(s)"
                         + (f" ({', '.join(self.removed)})" if self.removed else "")
                         + f"; {self.episodes} stored episodes, {self.frames} frames remain; catalog re-synced")
            lines += [f"  {a}" for a in self.actions]
        else:
            lines.append("nothing changed (run with --repair to keep the verified episodes)")
        return "\n".join(lines)


def memory_expected(record: EpisodeRecord, runs_dir: Path) -> bool:
    """Whether ``record`` should have an affordance-memory entry: a stored, successful articulated
    demonstration, or such a rollout of an evaluation whose agent grows the memory (its stored
    ``eval_config.json`` says which; a scripted-motion reference acted with the experts' affordances
    and does not)."""
    if not (record.success and record.articulation in BUCKETS and record.episode_index is not None):
        return False
    if record.source == "demo":
        return True
    path = runs_dir / record.run_id / "eval_config.json"
    if not record.run_id or not path.is_file():
        return False
    conf = flat_run_config(json.loads(path.read_text()))
    return grows_memory(conf.get("agent"), conf.get("motion"))


def _memory_problems(root: DataRoot, records: list[EpisodeRecord]) -> list[Problem]:
    with root.catalog(read_only=True) as c:
        held = MemoryBank(c).source_episodes()
    missing = [r.uid for r in records if memory_expected(r, root.runs_dir) and r.uid not in held]
    if not missing:
        return []
    return [Problem("memory", f"{root.catalog_path} (table affordance_memory)",
                    f"{len(missing)} verified success(es) have no memory entry ({', '.join(missing[:3])}"
                    f"{', …' if len(missing) > 3 else ''}); --repair adds them")]


def diagnose(root: DataRoot, name: str) -> tuple[Path | None, list[EpisodeRecord], list[Problem]]:
    """(committed version folder or None, its manifest records, problems) — reads only."""
    store = DatasetStore(root, name, {}, fps=20)
    link = root.dataset_path(name)
    staged = staged_episodes(store.staging)
    if not link.is_symlink() and not staged:
        raise FileNotFoundError(f"no dataset {name!r} under {root.datasets_dir} (and nothing staged under "
                                f"{store.staging})")
    problems: list[Problem] = []
    if not root.catalog_path.is_file():
        problems.append(Problem("catalog", str(root.catalog_path), "the catalog is missing; --repair rebuilds it "
                                "from the datasets' manifests and the runs' configs"))
    src = link.resolve() if link.is_symlink() else None
    records = read_manifest(src) if src is not None else []
    if src is not None:
        problems += diagnose_version(root, name, src, records, catalog=root.catalog_path.is_file())
    problems += check_staging(store.staging, records)
    problems += check_debris(debris(store.staging, root.versions_dir, link, src))
    if root.catalog_path.is_file():
        problems += _memory_problems(root, records)
    return src, records, problems


def doctor(cfg: DoctorConfig) -> DoctorReport:
    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    actions: list[str] = []
    if cfg.rebuild_catalog:
        actions.append(rebuild_catalog(root, memory_expected).render())
    elif root.catalog_path.is_file():
        with root.catalog():  # upgrades an older catalog's schema; reads only otherwise
            pass
    src, records, problems = diagnose(root, cfg.dataset)
    stored = [r for r in records if r.episode_index is not None]
    report = DoctorReport(cfg.dataset, len(stored), sum(r.frames for r in stored), problems, [], cfg.rebuild_catalog,
                          tuple(actions))
    if not problems or not cfg.repair:
        return report
    fatal = [p for p in problems if p.check in UNREPAIRABLE]
    if fatal:
        raise RuntimeError(f"{cfg.dataset}: cannot repair automatically ({fatal[0]}); nothing was changed")
    if not root.catalog_path.is_file():
        actions.append(rebuild_catalog(root, memory_expected).render())
    bad = {p.uid for p in problems if p.uid}
    keep = [r for r in records if r.uid not in bad]
    removed = [r.uid for r in records if r.uid in bad]
    committed = {r.uid for r in records}
    store = DatasetStore(root, cfg.dataset, {}, fps=records[0].fps if records else 20)
    with store, root.catalog() as catalog:  # entering the store removes the temporary folders
        actions += [f"removed {p.where}" for p in problems if p.check == "debris"]
        for d, r in staged_episodes(store.staging):
            if r.uid in committed:
                shutil.rmtree(d)
                actions.append(f"removed {d} (already committed)")
        if removed:
            keep = rebuild_without(store, src, records, keep, catalog)
            MemoryBank(catalog).remove_episodes(removed)
        elif src is not None:  # the catalog may disagree: the manifest is the truth
            catalog.sync_dataset(cfg.dataset, str(store.link.relative_to(root.path)), src.name, records)
        if store.staged():
            result = store.commit(catalog)
            keep = store.manifest()
            actions.append(f"committed {result.new_episodes} staged episode(s)")
        added = ingest(catalog, root, [r for r in keep if memory_expected(r, root.runs_dir)],
                       make_embedder(DEFAULT_EMBEDDER))
        if added:
            actions.append(f"added {len(added)} memory entries")
    kept_stored = [r for r in keep if r.episode_index is not None]
    return replace(report, episodes=len(kept_stored), frames=sum(r.frames for r in kept_stored), removed=removed,
                   repaired=True, actions=tuple(actions))
