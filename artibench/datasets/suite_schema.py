"""The suite file's shape as pydantic models: which keys each entry may have, and their types.

``suite.load_suite`` validates a parsed file against ``SuiteFile`` first (strictly, unknown keys
refused: ``levle: L1`` is an error with "did you mean 'level'?", not a silently ignored line), then
checks what a schema cannot say: references between entries, articulations and level rules.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict


class _Entry(BaseModel):
    model_config = ConfigDict(extra="forbid")


class PlacementSpec(_Entry):
    xy: list[float]
    yaw_deg: float
    distractors: int = 0


class CategorySpec(_Entry):
    id: str
    asset: str
    articulation: str
    domain: str = ""
    nouns: list[str] = []


class PartSpec(_Entry):
    id: str
    joint: str
    articulation: str
    axis: list[float]
    words: list[str] = []


class InstanceSpec(_Entry):
    id: str
    category: str
    params: dict[str, Any] = {}  # the asset builder's arguments, checked by the builder
    parts: list[PartSpec]
    words: list[str] = []


class StepSpec(_Entry):
    primitive: str
    target: str


class TaskSpecEntry(_Entry):
    id: str
    horizon: str
    steps: list[StepSpec]


class VariationSpec(_Entry):
    id: str
    split: str
    level: str | None = None
    base: str | None = None
    task: str | None = None
    instance: str | None = None
    part: str | None = None
    items: list[str] = []
    instructions: list[str] | None = None


class SuiteFile(_Entry):
    suite: str
    version: int
    placements: dict[str, PlacementSpec]
    categories: list[CategorySpec]
    instances: list[InstanceSpec]
    tasks: list[TaskSpecEntry]
    variations: list[VariationSpec]
    scenery: dict[str, str] = {}  # domain → the room its scenes are built in (``envs/scenery.py``)


KINDS = {"categories": "category", "instances": "instance", "tasks": "task", "variations": "variation",
         "placements": "placement"}


def where_in(doc: Any, loc: tuple) -> str:
    """A pydantic location in a suite document, as its messages name it: ``suite``,
    ``variation 'open_drawer/drawer/top'``, ``part 'drawer.top'``, ``task 'open_drawer' step 0``."""
    if not loc:
        return "suite"
    kind, rest = loc[0], loc[1:]
    if kind not in KINDS or not rest:
        return "suite"
    entry = doc[kind][rest[0]] if isinstance(doc.get(kind), list | dict) else None
    name = entry.get("id", rest[0]) if isinstance(entry, dict) and isinstance(rest[0], int) else rest[0]
    if kind == "instances" and len(rest) >= 3 and rest[1] == "parts" and isinstance(entry, dict):
        part = entry["parts"][rest[2]]
        return f"part '{name}.{part.get('id', rest[2]) if isinstance(part, dict) else rest[2]}'"
    if kind == "tasks" and len(rest) >= 3 and rest[1] == "steps":
        return f"task {name!r} step {rest[2]}"
    return f"{KINDS[kind]} {name!r}"
