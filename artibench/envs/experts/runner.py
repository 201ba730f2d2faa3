"""Run a scripted expert to its end in an env, without recording (benchmarks, gates, tests)."""

from __future__ import annotations

from dataclasses import dataclass

from artibench.envs.experts.drawer_expert import ExpertFailure


@dataclass
class ExpertRun:
    """Outcome of one expert episode."""

    success: bool
    failure_reason: str | None
    steps: int
    open_fraction: float | None


def run_expert(env, expert, seed: int) -> ExpertRun:
    """Reset ``env`` with ``seed``, plan with ``expert`` and execute every action.

    An unreachable keyframe is a failed run with the expert's reason, not an exception.
    """
    env.reset(seed=seed)
    try:
        expert.reset(env.unwrapped)
    except ExpertFailure as exc:
        return ExpertRun(False, exc.reason, 0, None)
    t, info = 0, None
    while (action := expert.act(t, None)) is not None:
        _, _, _, _, info = env.step(action)
        t += 1
    ok = bool(info["success"][0])
    reason = None if ok else getattr(expert, "failure_reason", None) or "predicate_false_at_end"
    return ExpertRun(ok, reason, t, float(info["open_fraction"][0]))
