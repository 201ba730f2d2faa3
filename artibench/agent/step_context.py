"""What a step runner is given and what it gives back: the only contract between ArtiBrain and its steps.

A runner (``steps.py``, ``trajectory_step.py``) reads a ``StepContext`` — the agent's settings, the
plan and where the step stands in it, the scene's parts, the memory it retrieves from, the frame
budget of an attempt, the agent's tools (verifier, GeoKeyframe, policy) and what earlier steps
left (the openings a close may undo) — and writes only its own ``StepReport``: the log, the phases
it started, the events it raised, the time it spent, the affordance it acts on, the approach
keyframes it planned, how it opened its part, and how it ended. The controller
(``artibrain.py``) builds the context and merges the reports into the episode's sidecar; a runner
never reads or writes the controller itself, so one can be run, and tested, on a context alone.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from artibench.datasets.sidecar import SidecarEvent


@dataclass(frozen=True)
class StepContext:
    """What a runner reads (see the module docstring); frozen: a runner changes none of it."""

    cfg: Any  # the agent's settings (``artibrain.ArtiBrainConfig``)
    plan: tuple  # the episode's plan steps (``reasoner.PlanStep``)
    index: int  # this step's place in ``plan``
    joints: Mapping[str, str]  # part id → joint name of the scene's articulated object
    budget: int  # frames per attempt of an articulated step
    verifier: Any = None  # ``verifier.Verifier``: judges each step, keeps its history
    geo: Any = None  # ``geokeyframe.GeoKeyframe``: plans pick and place
    policy: Any = None  # ``controllers.PolicyController`` acting on ``StepReport.affordance``; None: no policy
    root: Path | Any = None  # the data root (``datasets.root.DataRoot``) whose memory is retrieved from
    embedder: Any = None  # the memory's embedder
    articulation: str = ""  # the part's memory bucket (prismatic | revolute)
    primitive_of: Callable[[str], str | None] = lambda task: None  # a memory entry's primitive, by its task
    part_expert: Callable[[Any, str], str] = lambda env, primitive: ""  # the scene's part expert id for a primitive
    holding: Callable[[], bool] = lambda: False  # the hand holds a handle (the last action closed it)
    opened: Mapping[str, Any] = field(default_factory=dict)  # part → how an earlier step opened it

    @property
    def later(self) -> tuple:
        """The plan's steps after this one."""
        return tuple(self.plan[self.index + 1:])


@dataclass
class StepReport:
    """What a runner gives back (see the module docstring); the controller merges it into the episode."""

    log: dict  # the step's entry in the sidecar's ``/plan`` steps
    phases: dict[str, int] = field(default_factory=dict)  # phase name → its first frame
    events: list[SidecarEvent] = field(default_factory=list)  # verdicts and retries, in frame order
    timing: dict[str, float] = field(default_factory=dict)  # ms spent by stage (retrieve_ms, transfer_ms, geo_ms)
    affordance: dict | None = None  # the affordance the step acts on now (world contact point and trajectory)
    keyframes: dict = field(default_factory=dict)  # the approach keyframes of the attempt acting now
    opening: Any = None  # how the step opened its part (``trajectory_step.Opening``), once met
    met: bool = False
    failure: str | None = None  # why it ended unmet

    def spend(self, stage: str, ms: float) -> None:
        self.timing[stage] = self.timing.get(stage, 0.0) + ms
