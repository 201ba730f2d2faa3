"""Plan steps and their verdicts from a sidecar's phases and the episode's outcome."""

from artibench.viewer.timeline import FAILED, NOT_REACHED, PASSED, SUCCEEDED, failed_plan_step, plan_steps

PHASES = {"approach": 0, "grasp": 30, "pull": 50, "retreat": 100}


def test_a_success_passes_every_step():
    steps = plan_steps(PHASES, 120, True, None)
    assert [(s.name, s.start, s.end) for s in steps] == [("approach", 0, 29), ("grasp", 30, 49), ("pull", 50, 99),
                                                          ("retreat", 100, 119)]
    assert [s.verdict for s in steps] == [PASSED, PASSED, PASSED, SUCCEEDED]
    assert failed_plan_step(steps) is None


def test_the_step_holding_the_failing_frame_failed_and_later_ones_were_not_reached():
    steps = plan_steps(PHASES, 120, False, 60)
    assert [s.verdict for s in steps] == [PASSED, PASSED, FAILED, NOT_REACHED]
    assert failed_plan_step(steps).name == "pull"


def test_no_phases_is_one_step_and_an_empty_episode_failed_at_planning():
    (step,) = plan_steps(None, 8, False, 7)
    assert (step.name, step.start, step.end, step.verdict) == ("episode", 0, 7, FAILED)
    (step,) = plan_steps(PHASES, 0, False, 0)
    assert step.verdict == FAILED and step.end == 0
    # phases past the stored frames (an episode cut short) are dropped
    assert [s.name for s in plan_steps(PHASES, 40, False, 39)] == ["approach", "grasp"]
