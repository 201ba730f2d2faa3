"""A data root: its layout on disk (see ``store``'s docstring), its dataset names and its catalog.

Kept apart from ``store`` (how episodes enter a dataset) so that what only reads a root, such as
``artibench memory sql``, does not import LeRobot, PyAV or the sidecar's codecs.
"""

from __future__ import annotations

import json
import os
import re
from dataclasses import dataclass
from pathlib import Path

from artibench.datasets.catalog import Catalog
from artibench.datasets.episode import EpisodeRecord

NAME_RE = re.compile(r"^[a-z0-9][a-z0-9_\-]*(/[a-z0-9][a-z0-9_\-]*)?$")
MANIFEST = Path("artibench") / "episodes.jsonl"
REPO_ORG = "artibench"


def read_manifest(dataset_dir: Path) -> list[EpisodeRecord]:
    """The episode records of the committed dataset at ``dataset_dir``, in dataset order ([] if none)."""
    path = Path(dataset_dir) / MANIFEST
    if not path.is_file():
        return []
    return [EpisodeRecord.from_dict(json.loads(line)) for line in path.read_text().splitlines() if line]


def default_home() -> Path:
    """``$ARTIBENCH_HOME`` or ``~/.artibench``."""
    return Path(os.environ.get("ARTIBENCH_HOME", Path.home() / ".artibench")).expanduser()


def validate_name(name: str) -> str:
    """A dataset name is ``<suite>/<split>`` or one such segment: lowercase, digits, ``_``, ``-``."""
    if not NAME_RE.match(name or ""):
        raise ValueError(
            f"invalid dataset name {name!r}: use '<suite>/<split>' made of lowercase letters, "
            "digits, '_' and '-'"
        )
    return name


@dataclass(frozen=True)
class DataRoot:
    """Paths of one data root."""

    path: Path

    def __post_init__(self) -> None:  # ``DataRoot("~/data")`` as users write it from Python
        object.__setattr__(self, "path", Path(self.path).expanduser())

    @property
    def catalog_path(self) -> Path:
        return self.path / "catalog.duckdb"

    @property
    def datasets_dir(self) -> Path:
        return self.path / "datasets"

    @property
    def versions_dir(self) -> Path:
        return self.datasets_dir / ".versions"

    @property
    def runs_dir(self) -> Path:
        return self.path / "runs"

    def dataset_names(self) -> list[str]:
        """Every committed dataset: the ``datasets/<name>`` and ``datasets/<group>/<name>`` links
        (two levels only: ``.versions`` and the versions' own files are never walked)."""
        out = []
        for first in sorted(self.datasets_dir.iterdir()) if self.datasets_dir.is_dir() else []:
            if first.name.startswith("."):
                continue
            if first.is_symlink():
                out.append(first.name)
            elif first.is_dir():
                out += [f"{first.name}/{p.name}" for p in sorted(first.iterdir())
                        if p.is_symlink() and not p.name.startswith(".")]
        return out

    def dataset_path(self, name: str) -> Path:
        return self.datasets_dir / validate_name(name)

    def staging_path(self, name: str) -> Path:
        return self.path / "staging" / validate_name(name)

    def catalog(self, read_only: bool = False) -> Catalog:
        """The root's catalog, created on first use.

        Raises:
            FileNotFoundError: the catalog is gone but the root holds committed datasets: a new, empty
                one would hide them (and their memory), so none is created; ``doctor`` rebuilds it.
        """
        if not self.catalog_path.is_file() and (names := self.dataset_names()):
            shown = ", ".join(names[:3]) + (", …" if len(names) > 3 else "")
            raise FileNotFoundError(f"no catalog at {self.catalog_path}, but {self.datasets_dir} holds "
                                    f"{len(names)} dataset(s) ({shown}): rebuild it from them with `artibench doctor "
                                    f"{names[0]} --repair` (nothing was created)")
        if not read_only:
            self.path.mkdir(parents=True, exist_ok=True)
        return Catalog(self.catalog_path, read_only=read_only)
