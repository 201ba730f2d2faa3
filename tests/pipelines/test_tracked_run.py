"""One lifecycle for every recorded job: finished, failed or killed in the catalog, with its metrics,
and its offline W&B run closed the same way."""

import json

import pytest

from artibench.datasets.provenance import code_version, lock_sha256
from artibench.datasets.root import DataRoot
from artibench.pipelines.tracked_run import WandbSpec, check_wandb_mode, tracked_run, wandb_mode


def _run(root: DataRoot, run_id: str) -> tuple[str, dict, str]:
    with root.catalog(read_only=True) as c:
        status, metrics, kind = c.query("SELECT status, metrics, kind FROM runs WHERE run_id = ?", [run_id])[0]
    return status, json.loads(metrics), kind


def test_a_run_that_returns_is_finished_with_its_metrics_and_its_wandb_run_closed(tmp_path):
    root = DataRoot(tmp_path / "home")
    spec = WandbSpec("artibench-test", "offline", "eval", tmp_path / "wb", {"agent": "expert"})
    with tracked_run(root, "r1", "eval", {"agent": "expert"}, "runs/r1", spec) as run:
        assert _run(root, "r1")[0] == "running"  # other readers see it running meanwhile
        run.wandb.log({"success/L0": 0.5})
        run.metrics = {"success/L0": 0.5}
    assert _run(root, "r1") == ("finished", {"success/L0": 0.5}, "eval")
    with root.catalog(read_only=True) as c:  # the config as given, and the environment it ran in
        (config,) = c.query("SELECT config FROM runs WHERE run_id = 'r1'")[0]
    assert json.loads(config) == {"agent": "expert", "environment": {"code_version": code_version(),
                                                                     "lock_sha256": lock_sha256()}}
    assert lock_sha256() is not None  # a checkout runs with its lock
    (offline,) = (tmp_path / "wb" / "wandb").glob("offline-run-*-r1")
    assert list(offline.glob("*.wandb")), "no offline W&B run file"


@pytest.mark.parametrize(("error", "status"), [(ValueError("boom"), "failed"), (KeyboardInterrupt(), "killed")])
def test_a_run_that_raises_is_failed_or_killed_and_keeps_what_it_measured(tmp_path, error, status):
    root = DataRoot(tmp_path / "home")
    with pytest.raises(type(error)), tracked_run(root, "r2", "generate", {}) as run:
        run.metrics = {"episodes": 3}
        raise error
    assert _run(root, "r2") == (status, {"episodes": 3}, "generate")


def test_the_wandb_mode_is_the_configs_then_the_environments_then_offline(monkeypatch):
    monkeypatch.delenv("WANDB_MODE", raising=False)
    assert wandb_mode(None) == "offline" and wandb_mode("disabled") == "disabled"
    monkeypatch.setenv("WANDB_MODE", "disabled")
    assert wandb_mode(None) == "disabled" and wandb_mode("offline") == "offline"
    with pytest.raises(ValueError, match=r"EvalConfig.wandb_mode='cloud' is not one of offline \| online"):
        check_wandb_mode("EvalConfig", "cloud")


def test_a_disabled_wandb_run_is_none(tmp_path):
    root = DataRoot(tmp_path / "home")
    with tracked_run(root, "r3", "train", {}, wandb=WandbSpec("p", "disabled", "train", tmp_path, {})) as run:
        assert run.wandb is None
    assert _run(root, "r3")[0] == "finished" and not (tmp_path / "wandb").exists()
