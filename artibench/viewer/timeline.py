"""The plan of a stored episode as a timeline: its steps, each with a frame span and a verdict.

A sidecar's ``/plan`` names its steps by their first frame (``phases``: the expert's approach,
grasp, pull, …, or one step for a policy). The span of a step runs to the frame before the next
one starts; the verdict comes from the episode's outcome: with a failure at frame ``f`` the step
holding ``f`` failed, the steps before it passed and the later ones were never reached.

This is what the viewer draws on the time line and what ``artibench failures`` reports as "the
step that failed".
"""

from __future__ import annotations

from dataclasses import dataclass

#: a step's verdict
PASSED, FAILED, NOT_REACHED, SUCCEEDED = "passed", "failed", "not reached", "succeeded"


@dataclass(frozen=True)
class PlanStep:
    """One step of an episode's plan: frames ``start … end`` (inclusive)."""

    index: int
    name: str
    start: int
    end: int
    verdict: str

    def describe(self, total: int) -> str:
        return f"step {self.index + 1}/{total} {self.name} [{self.start}–{self.end}] {self.verdict}"


def plan_steps(phases: dict[str, int] | None, frames: int, success: bool, failed_step: int | None) -> list[PlanStep]:
    """The steps of a plan over an episode of ``frames`` frames.

    Args:
        phases: step name → first frame (the sidecar plan's ``phases``); empty or ``None`` gives a
            single step ``episode`` over all frames.
        frames: number of stored frames (0 for an episode that failed before its first action).
        success: the episode's outcome.
        failed_step: the frame where it failed (``None`` on success).

    Returns:
        Steps in time order; steps that start at or after ``frames`` are dropped.
    """
    if frames <= 0:
        return [PlanStep(0, "plan", 0, 0, SUCCEEDED if success else FAILED)]
    starts = sorted((int(v), k) for k, v in (phases or {}).items() if 0 <= int(v) < frames)
    if not starts or starts[0][0] != 0:
        starts.insert(0, (0, "episode" if not starts else "start"))
    steps = []
    for i, (start, name) in enumerate(starts):
        end = starts[i + 1][0] - 1 if i + 1 < len(starts) else frames - 1
        if success:
            verdict = SUCCEEDED if i == len(starts) - 1 else PASSED
        else:
            f = frames - 1 if failed_step is None else min(int(failed_step), frames - 1)
            verdict = PASSED if end < f else FAILED if start <= f else NOT_REACHED
        steps.append(PlanStep(i, name, start, end, verdict))
    return steps


def failed_plan_step(steps: list[PlanStep]) -> PlanStep | None:
    """The step that failed, or ``None`` for a successful episode."""
    return next((s for s in steps if s.verdict == FAILED), None)


def plan_markdown(steps: list[PlanStep]) -> str:
    """The plan as a Markdown table (the recording's plan document)."""
    rows = ["| # | step | frames | verdict |", "|---|---|---|---|"]
    rows += [f"| {s.index + 1} | {s.name} | {s.start}–{s.end} | {s.verdict} |" for s in steps]
    return "\n".join(rows)
