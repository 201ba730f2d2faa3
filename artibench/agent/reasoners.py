"""The reasoners by name: the rule-based one and the chat-model one (``--reasoner``).

A registry of its own, so that ``chat_reasoner`` (built on ``reasoner``'s plan schema) and
``reasoner`` import one way.
"""

from __future__ import annotations

from collections.abc import Callable

from artibench.agent.rule_reasoner import RuleReasoner
from artibench.datasets.suite import Suite


def _chat(suite: Suite):
    from artibench.agent.chat_reasoner import ChatReasoner  # httpx: only when asked for

    return ChatReasoner.for_suite(suite)


#: reasoner name → factory(suite) → an object with ``plan(instruction, scene) -> Plan``
#: (``openai`` is the name runs stored before ``chat`` was)
REASONERS: dict[str, Callable[[Suite], object]] = {"rules": RuleReasoner.for_suite, "chat": _chat, "openai": _chat}


def make_reasoner(name: str, suite: Suite):
    """A reasoner by registry name, with the suite's vocabulary; an unknown name lists the known ones."""
    if name not in REASONERS:
        raise ValueError(f"unknown reasoner {name!r}; known: {sorted(REASONERS)}")
    return REASONERS[name](suite)
