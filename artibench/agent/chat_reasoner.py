"""A Task Reasoner backed by any OpenAI-compatible chat server (``--reasoner chat``): a local model
under llama.cpp's ``llama-server``, Ollama or vLLM, or a hosted one (the paper used a hosted VLM).

Configured from the environment only, never from files or flags, and the key is never logged:

* ``ARTIBENCH_LLM_BASE_URL`` — e.g. ``http://localhost:8080/v1`` (llama.cpp), ``http://localhost:11434/v1``
  (Ollama), ``http://localhost:8000/v1`` (vLLM);
* ``ARTIBENCH_LLM_MODEL`` — the model name the server expects;
* ``ARTIBENCH_LLM_API_KEY`` — sent as ``Authorization: Bearer …`` (optional for local servers).

It asks ``POST {base}/chat/completions`` for the same JSON plan the offline reasoner produces,
constrained by ``response_format = {"type": "json_schema", …}`` with ``reasoner.PLAN_SCHEMA`` (a
server that rejects that is asked for ``json_object`` instead, from then on). Every answer is checked
by ``reasoner.validate_plan`` (schema and grounding in the scene); an invalid one is asked again with
the validation error, up to ``attempts`` answers, and then the offline ``rules`` reasoner plans
instead, with the reason logged and kept in the plan (``rules (fallback: …)``).
"""

from __future__ import annotations

import json
import logging
import os
from dataclasses import replace

import httpx

from artibench.agent.reasoner import PLAN_SCHEMA, SUCCESS, Plan, SceneObject, validate_plan
from artibench.agent.rule_reasoner import RuleReasoner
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

    name = "chat"

    def __init__(self, fallback: RuleReasoner, base_url: str, model: str, api_key: str = "", timeout: float = 30.0,
                 attempts: int = 3):
        if attempts < 1:
            raise ValueError(f"ChatReasoner attempts must be >= 1, got {attempts!r}")
        self.fallback, self.model, self.timeout, self.attempts = fallback, model, timeout, attempts
        self.response_format = {"type": "json_schema", "json_schema": {"name": "plan", "schema": PLAN_SCHEMA}}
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
            raise ValueError(f"reasoner 'chat' needs {ENV_BASE_URL} and {ENV_MODEL} in the environment "
                             f"(and {ENV_API_KEY} if the server wants a key)")
        return cls(RuleReasoner.for_suite(suite), base, model, os.environ.get(ENV_API_KEY, ""))

    def _messages(self, instruction: str, scene: list[SceneObject], state: dict | None = None) -> list[dict]:
        system = ("You plan robot manipulation. Answer with one JSON object only, matching this JSON schema:\n"
                  f"{json.dumps(PLAN_SCHEMA)}\nPrimitives and their success predicates: {json.dumps(SUCCESS)}. "
                  "Use only object ids and part ids of the scene. For 'pick' the target is the item; for "
                  "'place' the target is the container, 'part' its opening and 'item' the item placed.")
        known = ("\nOpen fraction of each part (0 shut, 1 fully open): " + json.dumps(state)) if state else ""
        user = f"Scene objects:\n{_scene_text(scene)}{known}\n\nInstruction: {instruction}"
        return [{"role": "system", "content": system}, {"role": "user", "content": user}]

    def _ask(self, messages: list[dict]) -> dict:
        body = {"model": self.model, "messages": messages, "temperature": 0, "response_format": self.response_format}
        resp = httpx.post(self.url, json=body, headers=self._headers, timeout=self.timeout)
        if resp.status_code in (400, 422) and self.response_format["type"] == "json_schema":
            log.info("chat server %s refused a json_schema response format (%d); asking for json_object",
                     self.url, resp.status_code)
            self.response_format = {"type": "json_object"}
            return self._ask(messages)
        resp.raise_for_status()
        content = resp.json()["choices"][0]["message"]["content"]
        text = content.strip().removeprefix("```json").removeprefix("```").removesuffix("```")
        return json.loads(text)

    def plan(self, instruction: str, scene: list[SceneObject], state: dict | None = None) -> Plan:
        messages = self._messages(instruction, scene, state)
        problem = ""
        for attempt in range(1, self.attempts + 1):
            try:
                doc = self._ask(messages)
                doc.setdefault("instruction", instruction)
                return replace(validate_plan(doc, scene), reasoner=f"chat:{self.model}")
            except httpx.HTTPError as exc:
                problem = f"request failed: {type(exc).__name__}"
                break  # the server is unreachable or refused: asking again will not help
            except (ValueError, KeyError, TypeError, IndexError) as exc:  # bad JSON or an invalid plan
                problem = f"invalid answer ({exc})"
                messages = [*messages, {"role": "user", "content": f"That answer was invalid: {exc}. "
                                                                   "Answer again with the JSON plan only."}]
                log.info("chat reasoner attempt %d invalid: %s", attempt, exc)
        log.warning("chat reasoner %s: %s; falling back to the offline rules", self, problem)
        return replace(self.fallback.plan(instruction, scene, state), reasoner=f"rules (fallback: {problem})")
