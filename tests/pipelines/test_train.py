"""`artibench train` on a real tiny dataset: it learns, checkpoints, resumes after SIGKILL, logs to W&B."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import pytest
import torch
from safetensors.torch import load_file, save_file

from artibench.cli import main
from artibench.datasets.catalog import Catalog
from artibench.models.artidiffusion.configuration import CHOICES
from artibench.models.checkpoint import load_policy, load_train_state, resolve_checkpoint
from artibench.pipelines.train import TrainConfig, train
from artibench.pipelines.train_config import train_config_of
from tests.conftest import tree_digest

TINY = CHOICES["artidiffusion-tiny"]  # the test-sized ArtiDiffusion

#: the overfitting bound: the noise-prediction MSE starts at ~1 (predicting zero noise)
OVERFIT_LOSS = 0.5


@pytest.fixture(scope="module")
def home(generated, tmp_path_factory) -> Path:
    src, _ = generated
    dst = tmp_path_factory.mktemp("train") / "home"
    shutil.copytree(src, dst, symlinks=True)
    return dst


def _wandb_records(run_dir: Path) -> dict[str, list]:
    """The records of the offline W&B run, read with wandb's own datastore reader."""
    from wandb.proto import wandb_internal_pb2
    from wandb.sdk.internal import datastore

    (path,) = run_dir.glob("wandb/offline-run-*/run-*.wandb")
    ds = datastore.DataStore()
    ds.open_for_scan(str(path))
    out: dict[str, list] = {}
    while (data := ds.scan_data()) is not None:
        rec = wandb_internal_pb2.Record()
        rec.ParseFromString(data)
        out.setdefault(rec.WhichOneof("record_type"), []).append(rec)
    return out


def test_tiny_model_overfits_and_is_tracked(home):
    s = train(TrainConfig(policy=TINY, steps=300, batch_size=32, lr=1e-3, warmup_steps=20, log_every=25,
                          save_every=150, run_id="overfit", num_workers=0, home=home, progress=False,
                          wandb_mode="offline"))
    rows = [json.loads(ln) for ln in (s.run_dir / "metrics.jsonl").read_text().splitlines()]
    assert [r["step"] for r in rows] == list(range(25, 301, 25))
    first, last3 = rows[0]["loss"], sum(r["loss"] for r in rows[-3:]) / 3
    assert last3 < OVERFIT_LOSS < first, (first, last3)
    assert s.checkpoint == resolve_checkpoint(s.run_dir) and s.checkpoint.name == "step-00000300"
    assert (s.run_dir / "loss.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # W&B offline run: config and metrics are in its run file
    recs = _wandb_records(s.run_dir)
    config_keys = {item.key for item in recs["run"][0].run.config.update}
    assert {"train", "model", "dataset_dir"} <= config_keys
    logged = [json.loads(i.value_json) for r in recs["history"] for i in r.history.item
              if (i.key or "/".join(i.nested_key)) == "train/loss"]
    assert len(logged) == len(rows) and abs(logged[-1] - rows[-1]["loss"]) < 1e-6
    with Catalog(home / "catalog.duckdb", read_only=True) as cat:
        status, metrics, path = cat.query("SELECT status, metrics, path FROM runs WHERE run_id = 'overfit'")[0]
    assert status == "finished" and path == "runs/overfit"
    assert json.loads(metrics)["steps"] == 300


def _cli(home: Path, *args: str) -> list[str]:
    return [sys.executable, "-m", "artibench.cli", "train", "artidiffusion-tiny", "--batch-size", "8",
            "--num-workers", "0", "--no-progress", "--wandb-mode", "disabled", "--home", str(home), *args]


def test_resume_after_sigkill_continues_exactly(home):
    common = ["--steps", "40", "--save-every", "10", "--log-every", "5"]
    straight = subprocess.run(_cli(home, *common, "--run-id", "straight"), capture_output=True, text=True)
    assert straight.returncode == 0, straight.stderr[-2000:]

    proc = subprocess.Popen(_cli(home, *common, "--run-id", "killed"), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    last = home / "runs" / "killed" / "checkpoints" / "last"
    deadline = time.time() + 240
    while time.time() < deadline and not (last.is_file() and last.read_text().strip() >= "step-00000020"):
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    stopped_at = load_train_state(home / "runs" / "killed")["step"]
    assert 20 <= stopped_at < 40, "the run finished before it could be killed; make it longer"

    resumed = subprocess.run(_cli(home, *common, "--run-id", "killed", "--resume"), capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    assert f"resumed at step {stopped_at}" in resumed.stdout
    assert load_train_state(home / "runs" / "killed")["step"] == 40
    a = load_file(str(resolve_checkpoint(home / "runs" / "straight") / "model.safetensors"))
    b = load_file(str(resolve_checkpoint(home / "runs" / "killed") / "model.safetensors"))
    assert a.keys() == b.keys() and all((a[k] == b[k]).all() for k in a), "resumed weights differ"
    steps = [json.loads(ln)["step"] for ln in (home / "runs" / "killed" / "metrics.jsonl").read_text().splitlines()]
    assert steps == list(range(5, 41, 5))  # no duplicate or missing line across the kill


def test_sigterm_marks_the_run_killed_and_keeps_its_checkpoints(home):
    """``kill`` (SIGTERM) stops a run as Ctrl-C does: the catalog says ``killed``, not ``running``;
    the exit code is 128 + 15; the checkpoints stay and ``--resume`` continues from the last."""
    proc = subprocess.Popen(_cli(home, "--steps", "100000", "--save-every", "10", "--run-id", "termed"),
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    last = home / "runs" / "termed" / "checkpoints" / "last"
    deadline = time.time() + 240
    while time.time() < deadline and not (last.is_file() and last.read_text().strip() >= "step-00000010"):
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 128 + signal.SIGTERM, err[-2000:]
    assert "stopped by SIGTERM" in err
    with Catalog(home / "catalog.duckdb", read_only=True) as cat:
        ((status, finished, metrics),) = cat.query("SELECT status, finished_at, metrics FROM runs "
                                                   "WHERE run_id = 'termed'")
    assert status == "killed" and finished is not None
    assert 10 <= json.loads(metrics)["steps"] < 100000
    assert load_train_state(home / "runs" / "termed")["step"] >= 10


def test_a_run_stored_before_a_model_field_existed_resumes(home):
    """Runs trained before ``contact_frame`` existed store no such key; they resume with its default,
    while a resume that asks for another model config is still refused."""
    common = ["--steps", "6", "--save-every", "3", "--log-every", "3", "--run-id", "legacy"]
    first = subprocess.run(_cli(home, *common), capture_output=True, text=True)
    assert first.returncode == 0, first.stderr[-2000:]
    run = home / "runs" / "legacy"
    for path in [run / "train_config.json", *run.glob("checkpoints/step-*/config.json")]:
        doc = json.loads(path.read_text())
        assert doc["model"].pop("contact_frame") is False
        if "train" in doc:  # nor the weight averaging: such runs trained without it
            doc["train"].pop("ema")
        path.write_text(json.dumps(doc))
    for step_dir in run.glob("checkpoints/step-*"):  # their train state held no raw weights or average
        state = torch.load(step_dir / "train_state.pt", weights_only=False)
        save_file(state.pop("model"), str(step_dir / "model.safetensors"))
        state.pop("ema")
        torch.save(state, step_dir / "train_state.pt")
    longer = ["--steps", "9", *common[2:]]
    refused = subprocess.run(_cli(home, *longer, "--resume", "--contact-frame"), capture_output=True, text=True)
    assert refused.returncode != 0 and "another model config: contact_frame=True (stored False)" in refused.stderr
    refused = subprocess.run(_cli(home, *longer, "--resume", "--ema", "True"), capture_output=True, text=True)
    assert refused.returncode != 0 and "trained with ema=False" in refused.stderr
    resumed = subprocess.run(_cli(home, *longer, "--resume"), capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    assert "resumed at step 6" in resumed.stdout and load_train_state(run)["step"] == 9
    assert "ema" not in load_train_state(run)


def test_a_resume_continues_with_the_stored_model_config(home):
    """A resume keeps the run's own model config when the preset's values differ (as after a change
    of the defaults); an explicit override that disagrees with the stored run is refused, naming it."""
    common = dict(batch_size=4, num_workers=0, home=home, progress=False, wandb_mode="disabled", save_every=2,
                  run_id="stored")
    tiny = TINY
    first = train(TrainConfig(steps=2, policy=replace(tiny, n_points=64), **common))
    assert json.loads((first.checkpoint / "config.json").read_text())["model"]["n_points"] == 64
    with pytest.raises(ValueError, match=r"another model config: n_points=32 \(stored 64\); resume it without"):
        train(TrainConfig(steps=4, policy=replace(tiny, n_points=32), resume=True, **common))
    with pytest.raises(ValueError, match=r"use_affordance=False \(stored True\)"):  # another policy
        train(TrainConfig(steps=4, policy=CHOICES["dp-tiny"], resume=True, **common))
    with pytest.raises(ValueError, match=r"n_points=128 \(stored 64\)"):  # the preset's values, named
        train(TrainConfig(steps=4, policy=tiny, resume=True, **common))
    resumed = train(TrainConfig(steps=4, resume=True, **common))  # no policy: the run's own, 64 points
    assert resumed.steps == 4 and resumed.start_step == 2
    assert json.loads((resumed.checkpoint / "config.json").read_text())["model"]["n_points"] == 64


def test_the_unet_widths_are_an_override_the_run_stores(home, capsys):
    """``--down-dims`` reaches the model, the checkpoint describes it, and a resume keeps it; a
    resume that asks for other widths is refused, naming them."""
    common = ["--batch-size", "4", "--num-workers", "0", "--home", str(home), "--no-progress",
              "--wandb-mode", "disabled", "--save-every", "2", "--run-id", "widths"]
    assert main(["train", "artidiffusion-tiny", "--steps", "2", "--down-dims", "16", "32", *common]) == 0
    run = home / "runs" / "widths"
    assert json.loads((resolve_checkpoint(run / "checkpoints") / "config.json").read_text())["model"]["down_dims"] \
        == [16, 32]
    assert main(["train", "artidiffusion-tiny", "--steps", "4", "--down-dims", "32", "64", "--resume", *common]) == 2
    assert "down_dims=(32, 64) (stored (16, 32))" in capsys.readouterr().err
    assert main(["train", "--steps", "4", "--resume", *common]) == 0  # no subcommand: the stored model
    assert load_train_state(run / "checkpoints")["step"] == 4
    assert load_policy(run / "checkpoints").config.down_dims == (16, 32)


def test_ema_checkpoints_hold_the_average_and_leave_training_unchanged(home):
    """The average is what the checkpoint holds; the raw weights it was averaged from are the very
    weights a run without averaging reaches (averaging never feeds back into training)."""
    common = dict(policy=TINY, steps=12, batch_size=4, num_workers=0, home=home, progress=False,
                  wandb_mode="disabled", save_every=6)
    plain = train(TrainConfig(run_id="no-ema", ema=False, **common))
    averaged = train(TrainConfig(run_id="ema", **common))  # on by default
    raw = load_file(str(plain.checkpoint / "model.safetensors"))
    state = load_train_state(averaged.run_dir)
    assert json.loads((averaged.run_dir / "train_config.json").read_text())["train"]["ema"] is True
    assert "ema" not in load_train_state(plain.run_dir) and state["ema"]["optimization_step"] == 12
    assert state["optimizer"]["param_groups"][0]["fused"] is True, "training steps on the fused AdamW kernel"
    assert all((state["model"][k] == raw[k]).all() for k in raw), "averaging changed the trained weights"
    avg = load_file(str(averaged.checkpoint / "model.safetensors"))
    names = [n for n, _ in load_policy(averaged.checkpoint).named_parameters()]
    assert all((avg[n] == s).all() for n, s in zip(names, state["ema"]["shadow_params"], strict=True))
    assert any(not (avg[n] == raw[n]).all() for n in names), "the checkpoint holds the raw weights"


def test_dp_baseline_trains(home):
    s = train(TrainConfig(policy=CHOICES["dp-tiny"], steps=5, batch_size=4, run_id="dp", num_workers=0,
                          home=home, progress=False, wandb_mode="disabled"))
    assert s.policy == "dp" and s.steps == 5
    doc = json.loads((s.checkpoint / "config.json").read_text())
    assert doc["policy"] == "dp" and doc["model"]["use_affordance"] is False


def test_oversampling_repeats_a_variations_samples_and_resumes_with_them(home):
    kw = dict(policy=TINY, batch_size=4, run_id="over", num_workers=0, home=home, progress=False,
              wandb_mode="disabled")
    s = train(TrainConfig(steps=2, oversample=("open_*=3",), **kw))
    stored = json.loads((s.run_dir / "train_config.json").read_text())
    assert stored["train"]["oversample"] == ["open_*=3"]
    assert stored["epoch_samples"] == 3 * stored["samples"] == 3 * s.samples
    with pytest.raises(ValueError, match=r"was trained with oversample=\['open_\*=3'\], not \['open_\*=2'\]"):
        train(TrainConfig(steps=3, resume=True, oversample=("open_*=2",), **kw))
    resumed = train(TrainConfig(steps=3, resume=True, **kw))  # without the flag: the stored rule
    assert resumed.steps == 3
    assert json.loads((s.run_dir / "train_config.json").read_text())["train"]["oversample"] == ["open_*=3"]


def test_bad_input_is_named_and_writes_nothing(home, tmp_path, capsys):
    with pytest.raises(ValueError, match="TrainConfig.steps must be >= 1"):
        TrainConfig(steps=0)
    with pytest.raises(ValueError, match="ArtiDiffusionConfig.horizon=7"):
        replace(CHOICES["artidiffusion-tiny"], horizon=7)
    with pytest.raises(ValueError, match=r"ArtiDiffusionConfig.down_dims=\(60, 128\) must be multiples of n_groups"):
        train_config_of({"down_dims": (60, 128)})
    with pytest.raises(ValueError, match=r"unknown train setting\(s\) \['horizn'\]"):
        train_config_of({"preset": "tiny", "horizn": 8})
    with pytest.raises(ValueError, match="TrainConfig.policy must be a model config"):
        TrainConfig(policy="dp")
    with pytest.raises(ValueError, match="--resume needs --run-id"):
        TrainConfig(resume=True)
    (home / "runs" / "taken").mkdir(parents=True, exist_ok=True)  # a run of that id exists
    before = tree_digest(home)
    assert main(["train", "--dataset", "quickstart/nope", "--home", str(home), "--wandb-mode", "disabled"]) == 2
    assert "holds no committed ArtiBench dataset" in capsys.readouterr().err
    assert main(["train", "--run-id", "ghost", "--resume", "--home", str(home)]) == 2
    assert "no checkpoint at" in capsys.readouterr().err
    assert main(["train", "artidiffusion-tiny", "--run-id", "taken", "--home", str(home)]) == 2
    assert "already exists" in capsys.readouterr().err
    assert main(["train", "artidiffusion-tiny", "--run-id", "none", "--home", str(home), "--oversample",
                 "close_*=2"]) == 2
    assert "'close_*' matches no variation of the dataset" in capsys.readouterr().err
    assert main(["train", "artidiffusion-tiny", "--home", str(home), "--oversample", "open_*=two"]) == 2
    assert "'open_*=two' is not PATTERN=K" in capsys.readouterr().err
    assert tree_digest(home) == before


def test_cached_samples_train_the_same_weights_as_the_streamed_loader(home):
    """``cache_samples`` (the default) changes where the batches come from, not what they are: the same
    seed gives the same weights as the DataLoader path, and the summary says which path ran."""
    common = dict(policy=TINY, steps=6, batch_size=4, home=home, progress=False, wandb_mode="disabled", ema=False)
    cached = train(TrainConfig(run_id="cached", **common))
    streamed = train(TrainConfig(run_id="streamed", cache_samples=False, num_workers=0, **common))
    a = load_file(str(cached.checkpoint / "model.safetensors"))
    b = load_file(str(streamed.checkpoint / "model.safetensors"))
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    stored = json.loads((cached.run_dir / "train_config.json").read_text())["train"]
    assert stored["cache_samples"] is True
    assert "samples     cached in memory (" in cached.render()
    assert "samples     streamed by no DataLoader worker(s)" in streamed.render()


def test_a_new_run_starts_from_another_runs_weights(home):
    """``--init-from``: the checkpoint's model, normalisation and weights, a fresh optimiser, and where
    they came from stored with the run; a policy that disagrees, or with --resume, is refused."""
    common = dict(batch_size=4, num_workers=0, home=home, progress=False, wandb_mode="disabled", ema=False)
    base = train(TrainConfig(policy=replace(TINY, n_points=64), steps=3, run_id="base", **common))
    child = train(TrainConfig(init_from=str(base.run_dir), steps=1, lr=1e-12, warmup_steps=0, run_id="child",
                              **common))
    assert child.start_step == 0 and child.steps == 1
    before, after = load_policy(base.checkpoint), load_policy(child.checkpoint)
    assert after.config == before.config and after.config.n_points == 64  # the checkpoint's, not the preset's
    for (name, a), b in zip(before.state_dict().items(), after.state_dict().values(), strict=True):
        assert torch.allclose(a, b, atol=1e-6), name  # one step at lr 1e-12 from the same weights
    stored = json.loads((child.run_dir / "train_config.json").read_text())
    assert stored["train"]["init_from"] == str(base.run_dir)
    with pytest.raises(ValueError, match=r"--init-from .* holds another model config: n_points=128 \(stored 64\)"):
        train(TrainConfig(policy=TINY, init_from=str(base.run_dir), steps=1, run_id="clash", **common))
    assert not (home / "runs" / "clash").exists()
    with pytest.raises(ValueError, match="--init-from starts a new run"):
        TrainConfig(init_from=str(base.run_dir), resume=True, run_id="child")
