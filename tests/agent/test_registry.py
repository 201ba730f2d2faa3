"""The agent registry: which agents exist, which need a checkpoint, which grow the memory."""

import pytest

from artibench.agent.registry import AGENTS, GROWS_MEMORY, NEEDS_CHECKPOINT, grows_memory


@pytest.mark.parametrize(("agent", "motion", "grows"), [
    ("artibrain", "policy", True), ("artibrain", "trajectory", True), ("artibrain", None, True),
    ("artibrain", "expert", False),  # the scripted-motion reference acted on the experts' affordances
    ("policy", "policy", False), ("expert", None, False),
])
def test_only_the_agents_own_motions_grow_the_memory(agent, motion, grows):
    assert grows_memory(agent, motion) is grows


def test_the_sets_name_registered_agents():
    assert GROWS_MEMORY <= set(AGENTS) and NEEDS_CHECKPOINT <= set(AGENTS)
