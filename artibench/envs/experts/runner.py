"""Run a scripted expert to its end in an env, without recording (benchmarks, gates, tests)."""

from __future__ import annotations

from dataclasses import dataclass

from artibench.envs.experts.base import ExpertFailure


@dataclass
class ExpertRun:
    """Outcome of one expert episode."""

    success: bool
    failure_reason: str | None
    steps: int
    open_fraction: float | None


def run_expert(env, expert, seed: int) -> ExpertRun:
    """Reset ``env`` with ``seed``, plan with ``expert`` and execute every action.

    An unreachable keyframe is a failed run with the expert's reason, not an exception. A run whose
    grasp slips (``grasp_lost``, ``item_dropped``: the slip rules of ``recorder.record_episode``)
    fails even if the part ends where the task wanted it: stricter than the recorder, which keeps
    an episode that slipped but ended done as a success (a benchmark of the expert asks that its
    grasp held).
    """
    env.reset(seed=seed)
    try:
        expert.reset(env.unwrapped)
    except ExpertFailure as exc:
        return ExpertRun(False, exc.reason, 0, None)
    u = env.unwrapped
    item = getattr(u, "item", None)
    t, info, slip = 0, None, None
    grasping = holding = False
    while (action := expert.act(t, None)) is not None:
        _, _, _, _, info = env.step(action)
        t += 1
        # the recorder's slip rules: the part let go of before it (or, in a chain, its step) is
        # done; a chain's item let go of outside the receptacle
        now = bool(u.agent.is_grasping(u.target_link)[0])
        if grasping and not now and not (bool(info["success"][0]) or bool(info.get("release_ok", [False])[0])):
            slip = slip or "grasp_lost"
        grasping = now
        if item is not None:
            held = bool(u.agent.is_grasping(item)[0])
            if holding and not held and not bool(info["step_place"][0]):
                slip = slip or "item_dropped"
            holding = held
    ok = bool(info["success"][0]) and slip is None
    reason = None if ok else slip or getattr(expert, "failure_reason", None) or "predicate_false_at_end"
    return ExpertRun(ok, reason, t, float(info["open_fraction"][0]))
