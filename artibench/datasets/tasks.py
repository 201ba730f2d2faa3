"""Task variations as declarative data: what to simulate, how to instruct, which level.

This is the foundation's built-in table (one task). The suite spec (``suites/*.yaml``) will
produce the same ``TaskSpec`` records for every task of ArtiBench-S and the full ArtiBench, so
pipelines never depend on where a spec came from.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

from artibench.datasets.features import LEVELS


@dataclass(frozen=True)
class TaskSpec:
    """One task variation.

    Args:
        task: task id (e.g. ``open_drawer``).
        variation: variation id, unique within the suite.
        level: generalization level of this variation.
        env_id: the registered ManiSkill env.
        env_kwargs: JSON-serialisable kwargs that build the scene (asset parameters, target part).
        instructions: paraphrases; episode ``seed`` uses ``instructions[seed % len]``.
        expert: scripted expert id (``name@version``).
        primitive: open | close | pick | place | …
        articulation: prismatic | revolute | none.
    """

    task: str
    variation: str
    level: str
    env_id: str
    env_kwargs: dict = field(default_factory=dict)
    instructions: tuple[str, ...] = ()
    expert: str = ""
    primitive: str = "open"
    articulation: str = "prismatic"
    instance: str = ""  # suite instance id (the manipulated object)
    part: str = ""  # its part id
    category: str = ""  # the instance's category

    def __post_init__(self) -> None:
        if self.level not in LEVELS:
            raise ValueError(f"task {self.task!r}: level must be one of {LEVELS}, got {self.level!r}")
        if not self.instructions:
            raise ValueError(f"task {self.task!r}: at least one instruction is required")
        try:
            json.dumps(self.env_kwargs)
        except TypeError as exc:
            raise ValueError(f"task {self.task!r}: env_kwargs must be JSON-serialisable ({exc})") from None

    def instruction_for(self, seed: int) -> str:
        """The instruction paraphrase used by episode ``seed`` (deterministic)."""
        return self.instructions[seed % len(self.instructions)]


BUILTIN_TASKS: dict[str, TaskSpec] = {
    "open_drawer": TaskSpec(
        task="open_drawer",
        variation="open_drawer/drawer3/top",
        level="L0",
        env_id="ArtiOpenDrawer-v1",
        env_kwargs={"drawer_index": 0, "cabinet": {"n_drawers": 3}},
        instructions=("open the top drawer", "pull the top drawer open", "slide out the top drawer"),
        expert="drawer_ik@2",
        # the default cabinet is ArtiBench-S's "drawer" instance (same parameters)
        instance="drawer", part="top", category="drawer_cabinet",
    ),
}


def get_task(name: str) -> TaskSpec:
    """Look up a task by id; an unknown id names the known ones."""
    try:
        return BUILTIN_TASKS[name]
    except KeyError:
        raise ValueError(f"unknown task {name!r}; known tasks: {sorted(BUILTIN_TASKS)}") from None
