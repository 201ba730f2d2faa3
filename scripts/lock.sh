#!/usr/bin/env bash
# Refresh requirements.lock: resolve the newest versions pyproject.toml allows, install exactly them
# (scripts/setup.sh installs from the lock), then run the tests. Keep the new lock only if they pass
# (`git checkout requirements.lock` takes the old one back, and `make setup` reinstalls it).
# The lock is for the platform setup.sh supports: Linux x86_64, CPython 3.11.
set -euo pipefail
cd "$(dirname "$0")/.."
VENV="${ARTIBENCH_VENV:-.venv}"
bash scripts/setup.sh  # the tools (uv is a dev dependency) at the current lock
constraints=()
# constraints this machine's pip applies (a cap on torch, say): the refreshed lock must install here
for c in "${PIP_CONSTRAINT:-}" /etc/xdg/pip/constraints.txt; do
  [ -n "$c" ] && [ -f "$c" ] && constraints+=(-c "$c")
done
"$VENV/bin/uv" pip compile pyproject.toml --extra dev --upgrade "${constraints[@]}" --python "$VENV/bin/python" \
  --no-annotate --custom-compile-command "make lock" --quiet -o requirements.lock
git --no-pager diff --stat -- requirements.lock || true
bash scripts/setup.sh  # the lock's hash changed: installs its versions
"$VENV/bin/python" -m pytest
