"""The README's Python snippet runs as written, against a data root at the README's default place."""

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def test_the_readme_loader_snippet_runs_as_written(generated, tmp_path, monkeypatch):
    home, _ = generated
    (tmp_path / "user").mkdir()
    (tmp_path / "user" / ".artibench").symlink_to(home)  # ~/.artibench, the default data root
    monkeypatch.setenv("HOME", str(tmp_path / "user"))
    monkeypatch.chdir(tmp_path)
    (snippet,) = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)[:1]
    scope: dict = {}
    exec(compile(snippet, str(README), "exec"), scope)  # noqa: S102 - the documented code itself
    assert scope["ds"].num_episodes == 2 and scope["cloud"].shape[1] == 6
    assert not (tmp_path / "~").exists()  # no literal ~ folder made by a path LeRobot did not expand
