"""The recorder's episode budget and outcome flags, the same for every controller."""

from __future__ import annotations

import pytest

from artibench.datasets.suite import load_suite
from artibench.envs.factory import episode_budget, make_env
from artibench.envs.recorder import RecorderConfig, record_episode
from artibench.envs.registry import EXPERTS
from artibench.envs.suite_envs import task_spec_for

CFG = RecorderConfig(n_points=64, pictures="observed")


@pytest.fixture(scope="module")
def spec():
    suite = load_suite("artibench-s")
    return task_spec_for(suite, suite.variations["close_drawer/drawer/middle"])


def test_the_budget_ends_an_experts_episode_too(spec):
    env = make_env(spec)
    try:
        full = record_episode(env, EXPERTS[spec.expert](), 0, spec.variation, spec.level, CFG)
        cut = record_episode(env, EXPERTS[spec.expert](), 0, spec.variation, spec.level, CFG, max_frames=12)
    finally:
        env.close()
    assert full.success and full.success_any and full.num_frames > 12 and not full.success_at_reset
    assert cut.num_frames == 12 and not cut.success and cut.failure_reason == "budget_exhausted"
    assert cut.failed_step == 11 and not cut.success_any


def test_an_episode_whose_predicate_holds_at_reset_is_never_a_success(spec):
    env = make_env(spec, initial_open_fraction=0.0)  # the drawer to close starts closed
    try:
        ep = record_episode(env, EXPERTS[spec.expert](), 0, spec.variation, spec.level, CFG)
    finally:
        env.close()
    assert ep.success_at_reset and not ep.success and ep.failure_reason == "success_at_reset"


def test_an_episodes_default_budget_is_its_envs():
    suite = load_suite("artibench-s")
    short = task_spec_for(suite, suite.variations["close_drawer/drawer/middle"])
    chain = task_spec_for(suite, suite.variations["box_store_toy/box/apple"])
    assert (episode_budget(short), episode_budget(chain), episode_budget(chain, 50)) == (200, 800, 50)


def test_a_controller_without_the_optional_report_gives_the_empty_one():
    from artibench.envs.recorder import report_of

    class Bare:
        def reset(self, env): ...
        def act(self, t, obs): ...

    class Reporting(Bare):
        phases, events, failure_reason = {"approach": 3}, ["e"], "step_failed:open"

        def summary(self):
            return {"k": 1}

    assert [report_of(Bare(), n) for n in ("phases", "events", "failure_reason", "summary")] == [{}, [], None, {}]
    assert [report_of(Reporting(), n) for n in ("phases", "events", "failure_reason", "summary")] == [
        {"approach": 3}, ["e"], "step_failed:open", {"k": 1}]
