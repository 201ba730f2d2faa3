from artibench.cli import main


def test_unknown_task_is_a_one_line_error(tmp_path, capsys):
    assert main(["generate", "--task", "nope", "--home", str(tmp_path / "h")]) == 2
    err = capsys.readouterr().err
    assert "artibench: error: unknown task 'nope'" in err and "Traceback" not in err
    assert not (tmp_path / "h").exists()


def test_view_without_catalog(tmp_path, capsys):
    assert main(["view", "--episode", "abcdef", "--home", str(tmp_path)]) == 2
    assert "catalog not found" in capsys.readouterr().err
