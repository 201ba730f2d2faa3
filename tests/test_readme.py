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


def test_every_command_the_readme_shows_is_a_verb_of_the_cli():
    from artibench.cli import VERBS

    text = README.read_text()
    shown = re.findall(r"^\$A (\w+)", text, re.M)  # `$A --help` starts with a dash: not matched
    assert len(shown) >= 10 and set(shown) <= set(VERBS), set(shown) - set(VERBS)
    assert len(text) <= 12_000  # a guide's front page; the details live in docs/
    for page in re.findall(r"`(docs/[A-Z]+\.md)`", text):
        assert (README.parent / page).is_file(), page
