"""artibench.yaml is what scripts/make_artibench_suite.py makes from its tables and ArtiBench-S."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_the_committed_suite_is_current():
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "make_artibench_suite.py"), "--check"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def test_a_stale_suite_is_caught(tmp_path, monkeypatch):
    sys.path.insert(0, str(ROOT / "scripts"))
    import make_artibench_suite as m

    stale = tmp_path / "artibench.yaml"
    stale.write_text(m.render(m.build()).replace("tool_chest_wide", "tool_chest_broad", 1))
    monkeypatch.setattr(m, "OUT", stale)
    monkeypatch.setattr(sys, "argv", ["make_artibench_suite.py", "--check"])
    try:
        m.main()
    except SystemExit as exc:
        assert "differs" in str(exc.code)
    else:
        raise AssertionError("--check passed a stale file")
