"""The OpenAI-compatible reasoner against a real HTTP server on loopback (the hosted API is unreachable)."""

import json
import logging
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

from artibench.agent.chat_reasoner import ChatReasoner
from artibench.agent.reasoner import PLAN_SCHEMA, scene_from_variation
from artibench.agent.reasoners import make_reasoner
from artibench.agent.rule_reasoner import RuleReasoner
from artibench.datasets.suite import load_suite

SUITE = load_suite("artibench-s")
SCENE = scene_from_variation(SUITE, SUITE.variations["open_drawer/drawer/middle"])
KEY = "sk-test-secret-123"
GOOD = {"instruction": "open the middle drawer", "steps": [
    {"primitive": "open", "target": "drawer", "part": "middle", "item": None,
     "success": {"predicate": "part_open", "part": "middle"}}]}


class FakeChatServer:
    """Answers ``POST /v1/chat/completions`` with the queued contents, recording each request; with
    ``reject_schema`` a ``json_schema`` response format is refused with 400, as servers without it do."""

    def __init__(self, answers: list[str]):
        self.answers, self.requests, self.reject_schema = list(answers), [], False
        outer = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self):  # noqa: N802 (http.server's naming)
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                outer.requests.append({"path": self.path, "auth": self.headers.get("Authorization"), "body": body})
                if outer.reject_schema and body["response_format"]["type"] == "json_schema":
                    status, data = 400, b'{"error": "response_format json_schema is not supported"}'
                else:
                    content = outer.answers.pop(0) if outer.answers else "{}"
                    status = 200
                    data = json.dumps({"choices": [{"message": {"role": "assistant", "content": content}}]}).encode()
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

            def log_message(self, *args):
                pass

        self.server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.server.server_address[1]}/v1"
        threading.Thread(target=self.server.serve_forever, daemon=True).start()

    def close(self):
        self.server.shutdown()
        self.server.server_close()


@pytest.fixture
def server(request):
    s = FakeChatServer(request.param)
    yield s
    s.close()


def reasoner(url: str) -> ChatReasoner:
    return ChatReasoner(RuleReasoner.for_suite(SUITE), url, "test-model", KEY, timeout=5)


@pytest.mark.parametrize("server", [[json.dumps(GOOD)]], indirect=True)
def test_a_valid_answer_is_the_plan(server, caplog):
    caplog.set_level(logging.DEBUG)
    plan = reasoner(server.url).plan("open the middle drawer", SCENE)
    assert plan.reasoner == "chat:test-model" and plan.steps[0].part == "middle"
    (req,) = server.requests
    assert req["path"] == "/v1/chat/completions" and req["auth"] == f"Bearer {KEY}"
    assert req["body"]["model"] == "test-model" and "drawer" in req["body"]["messages"][1]["content"]
    fmt = req["body"]["response_format"]  # the plan's own schema constrains the answer
    assert fmt["type"] == "json_schema" and fmt["json_schema"]["schema"] == PLAN_SCHEMA
    assert KEY not in caplog.text and KEY not in repr(reasoner(server.url))


BAD_PART = json.dumps({**GOOD, "steps": [{**GOOD["steps"][0], "part": "lid"}]})


@pytest.mark.parametrize("server", [["not json at all", BAD_PART, "```json\n" + json.dumps(GOOD) + "\n```"]],
                         indirect=True)
def test_malformed_json_then_an_ungroundable_plan_then_a_valid_one(server):
    plan = reasoner(server.url).plan("open the middle drawer", SCENE)
    assert plan.reasoner == "chat:test-model" and plan.steps[0].part == "middle" and len(server.requests) == 3
    second, third = (r["body"]["messages"][-1]["content"] for r in server.requests[1:])
    assert "invalid" in second and "Expecting value" in second  # the JSON error, said back
    assert "'lid' is not a part of 'drawer'" in third  # the grounding error, said back


@pytest.mark.parametrize("server", [[BAD_PART, BAD_PART, BAD_PART]], indirect=True)
def test_invalid_answers_to_the_last_attempt_fall_back_to_the_rules_with_a_logged_reason(server, caplog):
    plan = reasoner(server.url).plan("open the middle drawer", SCENE)
    assert plan.reasoner.startswith("rules (fallback: invalid answer") and plan.steps[0].part == "middle"
    assert len(server.requests) == 3
    assert "falling back" in caplog.text and "'lid' is not a part of 'drawer'" in caplog.text
    assert KEY not in caplog.text


@pytest.mark.parametrize("server", [[json.dumps(GOOD)]], indirect=True)
def test_a_server_without_json_schema_is_asked_for_a_json_object(server):
    server.reject_schema = True
    r = reasoner(server.url)
    assert r.plan("open the middle drawer", SCENE).reasoner == "chat:test-model"
    assert [q["body"]["response_format"]["type"] for q in server.requests] == ["json_schema", "json_object"]
    r.plan("open the middle drawer", SCENE)  # remembered: json_object from then on
    assert server.requests[-1]["body"]["response_format"]["type"] == "json_object"


@pytest.mark.parametrize("server", [[json.dumps(GOOD)]], indirect=True)
def test_the_parts_state_is_given_to_the_model(server):
    reasoner(server.url).plan("open the middle drawer", SCENE, {"drawer": {"top": 0.6, "middle": 0.0}})
    assert '"top": 0.6' in server.requests[0]["body"]["messages"][1]["content"]


def test_an_unreachable_server_falls_back_at_once(caplog):
    plan = reasoner("http://127.0.0.1:9/v1").plan("open the middle drawer", SCENE)
    assert plan.reasoner.startswith("rules (fallback: request failed")


def test_configuration_comes_from_the_environment(monkeypatch):
    monkeypatch.delenv("ARTIBENCH_LLM_BASE_URL", raising=False)
    with pytest.raises(ValueError, match="needs ARTIBENCH_LLM_BASE_URL and ARTIBENCH_LLM_MODEL"):
        make_reasoner("chat", SUITE)
    monkeypatch.setenv("ARTIBENCH_LLM_BASE_URL", "http://127.0.0.1:9/v1")
    monkeypatch.setenv("ARTIBENCH_LLM_MODEL", "m")
    monkeypatch.setenv("ARTIBENCH_LLM_API_KEY", KEY)
    r = make_reasoner("openai", SUITE)
    assert isinstance(r, ChatReasoner) and KEY not in repr(r)
