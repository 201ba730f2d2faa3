"""What a data root holds around a dataset's committed version, checked for `artibench doctor`.

``validation.py`` checks the committed version itself (loader, frames, sidecars, catalog rows);
this module checks what a killed or faulty run leaves beside it:

  staging   episodes staged but never committed (a run killed before its commit: ``--repair``
            commits them), and staging folders of episodes the version already holds (a kill
            after the swap, before they were removed);
  debris    temporary folders of a killed step (``.tmp-*`` in staging, this dataset's unfinished
            or replaced versions);

(The memory's completeness is checked in ``pipelines/doctor.py``: which rollouts enter it is the
agent room's knowledge.)
Nothing here writes to disk.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.validation import Problem


def staged_episodes(staging: Path) -> list[tuple[Path, EpisodeRecord]]:
    """The finished episodes under a dataset's staging folder (``DatasetStore.staged``'s reading)."""
    out = []
    for d in sorted(staging.iterdir()) if staging.is_dir() else []:
        rec = d / "record.json"
        if d.is_dir() and not d.name.startswith(".") and rec.is_file():
            out.append((d, EpisodeRecord.from_dict(json.loads(rec.read_text()))))
    return out


def check_staging(staging: Path, records: list[EpisodeRecord]) -> list[Problem]:
    """Staged episodes not committed, and staged copies of committed ones."""
    committed = {r.uid for r in records}
    out = []
    pending = [(d, r) for d, r in staged_episodes(staging) if r.uid not in committed]
    if pending:
        out.append(Problem("staging", str(staging), f"{len(pending)} finished episode(s) staged but not committed "
                           f"({', '.join(r.uid for _, r in pending[:3])}{', …' if len(pending) > 3 else ''}); "
                           "--repair commits them (as the run's --resume would)"))
    out += [Problem("staging", str(d), "a staged copy of an episode the dataset already holds (a kill after the "
                    "commit's swap); --repair removes it") for d, r in staged_episodes(staging) if r.uid in committed]
    return out


def debris(staging: Path, versions: Path, link: Path, current: Path | None) -> list[Path]:
    """A killed step's temporary folders and links: ``.tmp-*`` in staging, this dataset's versions
    other than the current one (unfinished, or replaced but not yet removed), a new link not yet
    swapped in (``.<name>.tmp-<pid>``)."""
    mine = re.compile(rf"^(\.tmp-)?{re.escape(link.relative_to(versions.parent).as_posix().replace('/', '__'))}"
                      r"-\d{8}T\d{6}-\d{9}(-merge\d+)?$")
    found = sorted(staging.glob(".tmp-*")) if staging.is_dir() else []
    found += [p for p in sorted(versions.glob("*")) if mine.match(p.name) and p.resolve() != current]
    found += sorted(p for p in link.parent.glob(f".{link.name}.tmp-*") if p.is_symlink() or p.exists())
    return found


def check_debris(paths: list[Path]) -> list[Problem]:
    return [Problem("debris", str(p), "a temporary folder of a killed step; --repair removes it") for p in paths]
