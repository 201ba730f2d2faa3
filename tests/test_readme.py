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


def _parses(command: str) -> bool:
    """Whether `artibench <command>` parses with the verb's own parser (placeholders filled in; the
    verb is not run). A value the config refuses for this machine (a GPU renderer) still parsed."""
    import contextlib
    import functools
    import importlib
    import io
    import shlex

    import tyro

    from artibench.cli import VERBS, _taking

    command = command.replace("[", "").replace("]", "")
    for key, value in {"<uid>": "0123456789ab", "<org>/<name>": "org/name", "<org>/<policy>": "org/policy"}.items():
        command = command.replace(key, value)
    name, *args = shlex.split(re.sub(r"<[^>]+>", "r", command))
    verb = VERBS[name]
    module = importlib.import_module(verb.module)
    run = getattr(module, verb.run)
    # the verb's own parser, with what it would run replaced by handing back what was parsed
    target = (functools.wraps(run)(lambda *a, **k: (a, k)) if verb.config is None
              else _taking(getattr(module, verb.config), lambda cfg: cfg))
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            tyro.cli(target, args=args)
    except SystemExit:
        return False
    except ValueError:
        return True
    return True


def test_every_command_the_readme_shows_parses_with_its_verbs_own_flags():
    """Each `$A …` line is parsed, so a renamed or removed flag breaks this test rather than a
    reader's first try."""
    lines = re.findall(r"^\$A (\w.*)$", README.read_text(), re.M)
    assert len(lines) >= 10
    bad = [line for line in lines if not _parses(line.split("  #")[0])]
    assert not bad, bad
    assert not _parses("train --policy artidiffusion")  # it can fail


def test_every_command_the_docs_show_parses():
    """The same for every `artibench …` line of the docs' shell blocks, but those that elide flags
    ("…") and the generated reference."""
    commands = []
    for page in sorted((README.parent / "docs").glob("*.md")):
        for block in re.findall(r"```bash\n(.*?)```", page.read_text(), re.S):
            for line in block.replace("\\\n", " ").splitlines():
                m = re.match(r"^(?:\.venv/bin/)?artibench (\w.*)$", line.strip())
                if m and page.name != "CLI.md" and "..." not in line and "…" not in line and line.count('"') % 2 == 0:
                    commands.append((page.name, m.group(1).split("  #")[0].split(" # ")[0]))
    assert len(commands) >= 40
    bad = [(page, c) for page, c in commands if "--help" not in c and not _parses(c)]
    assert not bad, bad
