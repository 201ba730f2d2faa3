import subprocess
import sys

import pytest

from artibench.cli import VERBS, main
from artibench.datasets.root import DataRoot


def test_unknown_task_is_a_one_line_error(tmp_path, capsys):
    assert main(["generate", "--task", "nope", "--home", str(tmp_path / "h")]) == 2
    err = capsys.readouterr().err
    assert "artibench: error: unknown task 'nope'" in err and "Traceback" not in err
    assert not (tmp_path / "h").exists()


def test_view_without_catalog(tmp_path, capsys):
    assert main(["view", "--episode", "abcdef", "--home", str(tmp_path)]) == 2
    assert "catalog not found" in capsys.readouterr().err


def test_help_lists_every_verb_without_importing_a_pipeline():
    code = ("import sys; from artibench.cli import main; rc = main(['--help']); "
            "print(rc, sorted(m for m in sys.modules if m.startswith('artibench.pipelines.') or m in "
            "('torch', 'lerobot', 'sapien', 'mani_skill')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.splitlines()[-1] == "0 []"
    assert all(f"  {verb} " in out for verb in VERBS)


def test_memory_sql_imports_neither_the_simulator_nor_the_policy(tmp_path):
    with DataRoot(tmp_path).catalog():
        pass
    code = ("import sys; from artibench.cli import main; rc = main(['memory', 'sql', 'select 41 + 1', '--home', "
            f"{str(tmp_path)!r}]); print(rc, sorted(m for m in ('torch', 'lerobot', 'sapien', 'scipy', 'av') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert "42" in out and out.splitlines()[-1] == "0 []"


@pytest.mark.parametrize("verb", list(VERBS))
def test_every_verb_has_its_help(verb, capsys):
    with pytest.raises(SystemExit) as done:
        main([verb, "--help"])
    assert done.value.code == 0
    out = capsys.readouterr().out
    assert f"usage: artibench {verb}" in out and VERBS[verb].summary.split()[0] in out


def test_no_or_an_unknown_verb_is_named_with_the_list(capsys):
    assert main([]) == 2 and "commands:" in capsys.readouterr().err
    assert main(["dcotor"]) == 2
    err = capsys.readouterr().err
    assert "unknown command 'dcotor'; did you mean 'doctor'?" in err and "memory" in err
