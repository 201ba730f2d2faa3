"""LeRobot's own training entry point trains its stock diffusion policy on an ArtiBench dataset.

This is the documented command of docs/TRAINING.md, shrunk to one step: it proves the datasets are
LeRobot datasets in LeRobot's sense, not only files our own loader reads.
"""

import json
import os
import subprocess
import sys
from pathlib import Path


def test_lerobot_train_runs_on_an_artibench_dataset(generated, tmp_path):
    _, summary = generated
    exe = Path(sys.executable).parent / "lerobot-train"
    out = tmp_path / "lerobot-run"
    cmd = [str(exe), "--dataset.repo_id=artibench/quickstart__open_drawer", f"--dataset.root={summary.dataset_path}",
           "--policy.type=diffusion", "--policy.device=cpu", "--policy.push_to_hub=false",
           "--policy.down_dims=[32,64]", "--policy.horizon=8", "--policy.n_action_steps=4",
           "--steps=1", "--batch_size=2", "--num_workers=0", "--save_freq=1", "--eval_freq=0",
           "--wandb.enable=false", f"--output_dir={out}"]
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp_path,
                          env={**os.environ, "HF_HUB_OFFLINE": "1"}, timeout=900)
    assert proc.returncode == 0, proc.stderr[-3000:]
    model = out / "checkpoints" / "000001" / "pretrained_model"
    assert (model / "model.safetensors").stat().st_size > 0
    cfg = json.loads((model / "config.json").read_text())
    assert cfg["type"] == "diffusion"
    assert {"observation.images.front", "observation.images.wrist", "observation.state"} <= set(cfg["input_features"])
    assert set(cfg["output_features"]) == {"action"}
