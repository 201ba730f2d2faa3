"""The agent registry: which agents exist, their settings' types, which grow the memory."""

import pytest

from artibench.agent.artibrain import ArtiBrainConfig
from artibench.agent.registry import AGENTS, ExpertAgentConfig, PolicyAgentConfig, agent_name, grows_memory


@pytest.mark.parametrize(("agent", "motion", "grows"), [
    ("artibrain", "policy", True), ("artibrain", "trajectory", True), ("artibrain", None, True),
    ("artibrain", "expert", False),  # the scripted-motion reference acted on the experts' affordances
    ("policy", "policy", False), ("expert", None, False), ("oracle", None, False),
])
def test_only_the_agents_own_motions_grow_the_memory(agent, motion, grows):
    assert grows_memory(agent, motion) is grows


def test_each_agent_is_named_by_its_config_type():
    assert [agent_name(c) for c in (ExpertAgentConfig(), PolicyAgentConfig(checkpoint="c"), ArtiBrainConfig())] == \
        list(AGENTS)
    with pytest.raises(ValueError, match="dict is not a registered agent config"):
        agent_name({})
    with pytest.raises(ValueError, match="affordance='none' is not one of"):
        PolicyAgentConfig(checkpoint="c", affordance="none")
