"""Checkpoints describe themselves, round-trip exactly and survive a half-written save."""

import json

import pytest
import torch

from artibench.models.artidiffusion import make_config
from artibench.models.artidiffusion.modeling import ArtiDiffusionPolicy
from artibench.models.checkpoint import (
    load_policy,
    load_train_state,
    read_checkpoint_config,
    resolve_checkpoint,
    save_checkpoint,
)
from tests.models.test_artidiffusion import NORM, _batch


def test_save_load_gives_identical_outputs(tmp_path):
    cfg = make_config("artidiffusion", "tiny")
    torch.manual_seed(0)
    policy = ArtiDiffusionPolicy(cfg, NORM).eval()
    ckpt = save_checkpoint(tmp_path / "checkpoints", policy, step=5, meta={"dataset": "d"})
    loaded = load_policy(tmp_path)  # a run directory resolves to its last checkpoint
    assert resolve_checkpoint(tmp_path) == ckpt
    batch = _batch(cfg)
    a = policy.sample_actions(batch, generator=torch.Generator().manual_seed(3))
    b = loaded.sample_actions(batch, generator=torch.Generator().manual_seed(3))
    assert torch.equal(a, b)
    doc = read_checkpoint_config(ckpt)
    assert doc["policy"] == "artidiffusion" and doc["step"] == 5 and doc["meta"] == {"dataset": "d"}
    assert doc["normalization"]["action_max"] == NORM.action_max  # the stats travel with the weights
    with pytest.raises(FileNotFoundError, match="holds no train_state.pt"):
        load_train_state(ckpt)


def test_last_always_names_a_complete_checkpoint(tmp_path):
    cfg = make_config("dp", "tiny")
    policy = ArtiDiffusionPolicy(cfg, NORM)
    root = tmp_path / "checkpoints"
    for step in (1, 2, 3):
        save_checkpoint(root, policy, step, train_state={"optimizer": {}}, keep=2)
    assert sorted(p.name for p in root.glob("step-*")) == ["step-00000002", "step-00000003"]
    # a save killed half-way leaves a temporary folder that nothing points at
    (root / ".step-00000004.tmp-1").mkdir()
    (root / ".step-00000004.tmp-1" / "model.safetensors").write_bytes(b"partial")
    assert resolve_checkpoint(root.parent).name == "step-00000003"
    assert load_train_state(root.parent)["step"] == 3


def test_missing_or_foreign_checkpoint_is_named(tmp_path):
    with pytest.raises(FileNotFoundError, match=f"no checkpoint at {tmp_path}"):
        resolve_checkpoint(tmp_path)
    policy = ArtiDiffusionPolicy(make_config("dp", "tiny"), NORM)
    ckpt = save_checkpoint(tmp_path / "checkpoints", policy, 1)
    doc = json.loads((ckpt / "config.json").read_text())
    (ckpt / "config.json").write_text(json.dumps({**doc, "format": "other/9"}))
    with pytest.raises(ValueError, match="format 'other/9'"):
        load_policy(ckpt)
