# The two commands of the README. Both run the idempotent setup first.
.PHONY: setup demo test bench lock

setup:
	@bash scripts/setup.sh

demo: setup
	.venv/bin/artibench quickstart

test: setup
	.venv/bin/python -m pytest

bench: setup
	.venv/bin/python bench/expert_success.py
	.venv/bin/python bench/policy_latency.py

# refresh requirements.lock to the newest versions pyproject.toml allows, install them, run the tests
lock:
	@bash scripts/lock.sh
