"""requirements.lock: the exact versions setup installs, consistent with pyproject.toml and installed here."""

import hashlib
import re
import tomllib
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from packaging.requirements import Requirement

from artibench.datasets.provenance import LOCK_FILE, environment, lock_sha256

ROOT = Path(__file__).resolve().parents[2]


def _lock() -> dict[str, str]:
    pins = {}
    for line in LOCK_FILE.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            name, _, ver = line.partition("==")
            assert ver, f"requirements.lock: {line!r} is not pinned with =="
            pins[re.sub(r"[-_.]+", "-", name).lower()] = ver
    return pins


def test_the_lock_pins_every_requirement_of_the_project_within_its_range():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    pins = _lock()
    for spec in project["dependencies"] + project["optional-dependencies"]["dev"]:
        req = Requirement(spec)
        name = re.sub(r"[-_.]+", "-", req.name).lower()
        assert name in pins, f"requirements.lock lacks {req.name} (run `make lock`)"
        assert req.specifier.contains(pins[name], prereleases=True), \
            f"requirements.lock pins {req.name}=={pins[name]}, outside pyproject.toml's {req.specifier}"


def test_the_environment_holds_exactly_the_locked_versions():
    wrong = []
    for name, pinned in _lock().items():
        try:
            got = version(name)
        except PackageNotFoundError:
            got = "not installed"
        if got != pinned:
            wrong.append(f"{name} {got} (locked {pinned})")
    assert not wrong, "installed versions differ from requirements.lock (run `make setup`): " + ", ".join(wrong)


def test_a_runs_environment_names_the_lock_by_its_hash():
    assert lock_sha256() == hashlib.sha256(LOCK_FILE.read_bytes()).hexdigest()
    assert environment()["lock_sha256"] == lock_sha256() and environment()["code_version"]
