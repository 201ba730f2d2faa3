"""The episode schema: one record per simulated episode, demo or rollout.

The same record is a line of a dataset's manifest (``<dataset>/artibench/episodes.jsonl``, the
source of truth that travels with the data) and a row of the catalog's ``episodes`` table (an
index rebuilt from manifests). Episode streams themselves live in the LeRobot dataset and the
MCAP sidecar.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, fields

import numpy as np

from artibench.datasets.features import LEVELS

SOURCES = ("demo", "rollout")


def episode_uid(env_id: str, variation: str, seed: int, source: str, run_id: str = "") -> str:
    """A stable id: the same (env, variation, seed, source, run) is always the same episode."""
    key = f"{env_id}|{variation}|{seed}|{source}|{run_id}"
    return hashlib.sha1(key.encode()).hexdigest()[:16]


@dataclass
class EpisodeRecord:
    """Identity and outcome of one episode.

    ``episode_index`` is the index inside the LeRobot dataset, or ``None`` when the episode's
    frames were not kept (a failed demonstration); ``sidecar_path`` is relative to the data root.
    """

    uid: str
    dataset: str
    task: str  # task id, e.g. "open_drawer"
    instruction: str  # natural-language instruction (LeRobot's ``task``)
    variation: str
    level: str
    seed: int
    env_id: str
    env_kwargs: str  # JSON: everything needed to rebuild the scene
    source: str
    run_id: str
    success: bool
    failure_reason: str | None
    failed_step: int | None
    predicate: str  # name@version
    frames: int
    fps: int
    sidecar_path: str
    sidecar_sha256: str
    created_at: str  # ISO 8601, UTC
    episode_index: int | None = None
    # what was manipulated (suite identity; empty in manifests written before schema v2)
    instance: str = ""
    part: str = ""
    # ``success`` is the predicate after the last action; ``success_any``: after any action (None: not
    # recorded, episodes from before catalog schema v7); ``success_at_reset``: it held before the first
    # action, and such an episode is stored as failed (``success_at_reset``), never as a success
    success_any: bool | None = None
    success_at_reset: bool = False
    category: str = ""
    articulation: str = ""

    def __post_init__(self) -> None:
        if self.level not in LEVELS:
            raise ValueError(f"EpisodeRecord.level must be one of {LEVELS}, got {self.level!r}")
        if self.source not in SOURCES:
            raise ValueError(f"EpisodeRecord.source must be one of {SOURCES}, got {self.source!r}")
        if "@" not in self.predicate:
            raise ValueError(f"EpisodeRecord.predicate must be 'name@version', got {self.predicate!r}")
        json.loads(self.env_kwargs)  # must be valid JSON

    def to_dict(self) -> dict:
        """A JSON-serialisable dict (numpy scalars converted)."""
        out = asdict(self)
        for k, v in out.items():
            if isinstance(v, np.generic):
                out[k] = v.item()
        return out

    @classmethod
    def from_dict(cls, row: dict) -> EpisodeRecord:
        """Inverse of ``to_dict``; unknown keys are an error naming them."""
        names = {f.name for f in fields(cls)}
        unknown = set(row) - names
        if unknown:
            raise ValueError(f"unknown episode fields: {sorted(unknown)}")
        return cls(**row)


COLUMNS = [f.name for f in fields(EpisodeRecord)]
