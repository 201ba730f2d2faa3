"""An optional Task Reasoner backed by any OpenAI-compatible chat API (the paper used a hosted VLM).

Configured from the environment only, never from files or flags, and the key is never logged:

* ``ARTIBENCH_LLM_BASE_URL`` — e.g. ``http://localhost:8000/v1`` (a local vLLM / llama.cpp server);
* ``ARTIBENCH_LLM_MODEL`` — the model name the server expects;
* ``ARTIBENCH_LLM_API_KEY`` — sent as ``Authorization: Bearer …`` (optional for local servers).

It asks ``POST {base}/chat/completions`` for the same JSON plan the offline reasoner produces
(``reasoner.PLAN_SCHEMA``), validates the answer with ``reasoner.validate_plan`` (schema and
grounding in the scene), asks once more with the validation error if it is wrong, and otherwise
falls back to the offline ``rules`` reasoner, logging why (the plan says ``rules (fallback)``).
"""

from __future__ import annotations

import json
import logging
import os
from dataclasses import replace

import httpx

from artibench.agent.reasoner import PLAN_SCHEMA, SUCCESS, Plan, RuleReasoner, SceneObject, validate_plan
from artibench.datasets.suite import Suite

log = logging.getLogger(__name__)
ENV_BASE_URL, ENV_MODEL, ENV_API_KEY = "ARTIBENCH_LLM_BASE_URL", "ARTIBENCH_LLM_MODEL", "ARTIBENCH_LLM_API_KEY"


def _scene_text(scene: list[SceneObject]) -> str:
    lines = []
    for o in scene:
        kind = "rigid item" if o.is_item else f"articulated object with parts {sorted(o.parts)}"
        lines.append(f"- id {o.id!r}: {kind}; called {', '.join(o.nouns)}" + (f"; described as {', '.join(o.words)}"
                                                                               if o.words else ""))
    return "\n".join(lines)


class ChatReasoner:
    """See the module docstring. ``timeout`` is seconds per request."""

    name = "openai"

    def __init__(self, fallback: RuleReasoner, base_url: str, model: str, api_key: str = "", timeout: float = 30.0):
        self.fallback, self.model, self.timeout = fallback, model, timeout
        self.url = base_url.rstrip("/") + "/chat/completions"
        self._headers = {"Content-Type": "application/json"}
        if api_key:
            self._headers["Authorization"] = f"Bearer {api_key}"

    def __repr__(self) -> str:  # never the key
        return f"ChatReasoner(url={self.url!r}, model={self.model!r})"

    @classmethod
    def for_suite(cls, suite: Suite) -> ChatReasoner:
        base, model = os.environ.get(ENV_BASE_URL), os.environ.get(ENV_MODEL)
        if not base or not model:
            raise ValueError(f"reasoner 'openai' needs {ENV_BASE_URL} and {ENV_MODEL} in the environment "
                             f"(and {ENV_API_KEY} if the server wants a key)")
        return cls(RuleReasoner.for_suite(suite), base, model, os.environ.get(ENV_API_KEY, ""))

    def _messages(self, instruction: str, scene: list[SceneObject]) -> list[dict]:
        system = ("You plan robot manipulation. Answer with one JSON object only, matching this JSON schema:\n"
                  f"{json.dumps(PLAN_SCHEMA)}\nPrimitives and their success predicates: {json.dumps(SUCCESS)}. "
                  "Use only object ids and part ids of the scene. For 'pick' the target is the item; for "
                  "'place' the target is the container, 'part' its opening and 'item' the item placed.")
        user = f"Scene objects:\n{_scene_text(scene)}\n\nInstruction: {instruction}"
        return [{"role": "system", "content": system}, {"role": "user", "content": user}]

    def _ask(self, messages: list[dict]) -> dict:
        body = {"model": self.model, "messages": messages, "temperature": 0,
                "response_format": {"type": "json_object"}}
        resp = httpx.post(self.url, json=body, headers=self._headers, timeout=self.timeout)
        resp.raise_for_status()
        content = resp.json()["choices"][0]["message"]["content"]
        text = content.strip().removeprefix("```json").removeprefix("```").removesuffix("```")
        return json.loads(text)

    def plan(self, instruction: str, scene: list[SceneObject]) -> Plan:
        messages = self._messages(instruction, scene)
        problem = ""
        for attempt in (1, 2):
            try:
                doc = self._ask(messages)
                doc.setdefault("instruction", instruction)
                return replace(validate_plan(doc, scene), reasoner=f"openai:{self.model}")
            except httpx.HTTPError as exc:
                problem = f"request failed: {type(exc).__name__}"
                break  # the server is unreachable or refused: asking again will not help
            except (ValueError, KeyError, TypeError, IndexError) as exc:  # bad JSON or an invalid plan
                problem = f"invalid answer ({exc})"
                messages = [*messages, {"role": "user", "content": f"That answer was invalid: {exc}. "
                                                                   "Answer again with the JSON plan only."}]
                log.info("chat reasoner attempt %d invalid: %s", attempt, exc)
        log.warning("chat reasoner %s: %s; falling back to the offline rules", self, problem)
        return replace(self.fallback.plan(instruction, scene), reasoner=f"rules (fallback: {problem})")
