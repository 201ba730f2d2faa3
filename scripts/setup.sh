#!/usr/bin/env bash
# Idempotent setup for ArtiBench on Debian 12 / Ubuntu (no GPU needed).
#   1. system packages: FFmpeg libraries (torchcodec decodes LeRobot videos with them),
#      the Vulkan loader and Mesa's lavapipe >= 24 (SAPIEN renders on the CPU with it;
#      Debian 12's own Mesa 22 cannot, so it comes from bookworm-backports there);
#   2. a virtual environment in .venv with the package and its dev tools at the exact versions
#      of requirements.lock (the ones CI passed with; `make lock` refreshes it), re-installed only
#      when pyproject.toml or the lock changes (a stamp keyed by their hash);
#   3. a render check: SAPIEN takes one picture, or we say what to do.
# A second run installs nothing and takes seconds.
set -euo pipefail
cd "$(dirname "$0")/.."
VENV="${ARTIBENCH_VENV:-.venv}"
PY="${PYTHON:-python3.11}"
command -v "$PY" >/dev/null 2>&1 || PY=python3
say() { printf '[setup] %s\n' "$*"; }

SUDO=""
if [ "$(id -u)" != "0" ]; then command -v sudo >/dev/null 2>&1 && SUDO="sudo"; fi

mesa_major() {  # prints the installed mesa-vulkan-drivers major version, or 0
  local v; v=$(dpkg-query -W -f='${Version}' mesa-vulkan-drivers 2>/dev/null || true)
  v=${v#*:}; echo "${v%%.*}" | grep -E '^[0-9]+$' || echo 0
}
have_pkg() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

# ---------------------------------------------------------------- 1. system packages
if command -v apt-get >/dev/null 2>&1; then
  need=()
  have_pkg ffmpeg || need+=(ffmpeg)
  have_pkg libvulkan1 || need+=(libvulkan1)
  mesa_ok=1; [ "$(mesa_major)" -ge 24 ] || mesa_ok=0
  if [ ${#need[@]} -gt 0 ] || [ $mesa_ok = 0 ]; then
    say "installing system packages: ${need[*]} $( [ $mesa_ok = 0 ] && echo 'mesa-vulkan-drivers(>=24)')"
    export DEBIAN_FRONTEND=noninteractive
    codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
    if [ $mesa_ok = 0 ] && [ "$codename" = "bookworm" ]; then
      if ! grep -rqs "bookworm-backports" /etc/apt/sources.list /etc/apt/sources.list.d/; then
        say "adding bookworm-backports (Mesa >= 24 for lavapipe)"
        echo "deb http://deb.debian.org/debian bookworm-backports main" \
          | $SUDO tee /etc/apt/sources.list.d/bookworm-backports.list >/dev/null
      fi
    fi
    $SUDO apt-get update -qq
    [ ${#need[@]} -gt 0 ] && $SUDO apt-get install -y -qq "${need[@]}" >/dev/null
    if [ $mesa_ok = 0 ]; then
      if [ "$codename" = "bookworm" ]; then
        $SUDO apt-get install -y -qq -t bookworm-backports mesa-vulkan-drivers libvulkan1 >/dev/null
      else
        $SUDO apt-get install -y -qq mesa-vulkan-drivers >/dev/null
      fi
    fi
  fi
else
  say "no apt-get: make sure FFmpeg libraries, a Vulkan loader and Mesa >= 24 (or a GPU driver) are installed"
fi

# ---------------------------------------------------------------- 2. virtual environment
stamp="$VENV/.artibench-deps"
want=$(cat pyproject.toml requirements.lock 2>/dev/null | sha256sum | cut -d' ' -f1)
if [ ! -x "$VENV/bin/python" ]; then
  say "creating $VENV"
  "$PY" -m venv "$VENV"
fi
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  # the venv takes ~11 GB (torch's CUDA wheels come with lerobot's torch range); pip's wheel
  # cache would add ~4 GB more, so it is not kept. Without the room pip fails with ENOSPC minutes
  # in, leaving a half-written venv (two CI runs did), so the space is checked first;
  # ARTIBENCH_MIN_FREE_GB=0 skips the check (e.g. a filesystem whose df is not to be trusted).
  need_gb=12
  # an upgrade: torch and its CUDA libraries are there already (found, not imported: that takes seconds)
  "$VENV/bin/python" -c "import importlib.util as u, sys; sys.exit(u.find_spec('torch') is None)" \
    2>/dev/null && need_gb=2
  need_gb="${ARTIBENCH_MIN_FREE_GB:-$need_gb}"
  where=$(cd "$(dirname "$VENV")" && pwd)
  free_gb=$(df -Pk "$where" 2>/dev/null | awk 'NR==2 {print int($4 / 1048576)}')
  if [ -n "$free_gb" ] && [ "$free_gb" -lt "$need_gb" ]; then
    say "error: ${free_gb} GB free under $where; installing into $VENV needs ${need_gb} GB (a new venv takes about 11)."
    say "free space there (old clones' .venv folders are the usual culprit), or set ARTIBENCH_VENV to a roomier disk"
    exit 1
  fi
  "$VENV/bin/python" -m pip install -q --no-cache-dir --upgrade pip
  # the lock was resolved for Linux x86_64 and CPython 3.11; elsewhere pyproject.toml's ranges resolve afresh
  if [ -f requirements.lock ] && [ "$(uname -s)-$(uname -m)" = "Linux-x86_64" ] \
      && "$VENV/bin/python" -c "import sys; sys.exit(sys.version_info[:2] != (3, 11))"; then
    say "installing the locked dependencies (requirements.lock) and artibench into $VENV (first time: a few minutes)"
    "$VENV/bin/python" -m pip install -q --no-cache-dir -r requirements.lock
    "$VENV/bin/python" -m pip install -q --no-cache-dir --no-deps -e .
  else
    say "requirements.lock is for Linux x86_64 and CPython 3.11: installing the newest versions pyproject.toml allows"
    "$VENV/bin/python" -m pip install -q --no-cache-dir -e ".[dev]"
  fi
  echo "$want" > "$stamp"
elif ! "$VENV/bin/python" -c "import artibench" 2>/dev/null; then
  # the stamp matches but the editable link is gone (e.g. a fresh clone reusing a venv)
  "$VENV/bin/python" -m pip install -q --no-deps -e .
fi

# ---------------------------------------------------------------- 3. render check
if ! "$VENV/bin/python" -m artibench.envs.render_check; then
  cat >&2 <<'MSG'
[setup] SAPIEN could not render. It needs a Vulkan driver:
  - without a GPU: Mesa's lavapipe >= 24 (Debian 12: add bookworm-backports and
    `apt-get install -t bookworm-backports mesa-vulkan-drivers libvulkan1`);
  - with an NVIDIA GPU: the driver's Vulkan ICD (nvidia_icd.json).
  Check with `vulkaninfo --summary` (package vulkan-tools).
MSG
  exit 1
fi
say "ready: $VENV"
