"""Self-describing policy checkpoints: safetensors weights + a JSON config, written to survive a kill.

Layout of a run's checkpoints::

    runs/<run_id>/checkpoints/
        step-00000500/
            model.safetensors   weights, normaliser buffers included
            config.json         {"format", "policy", "model": ArtiDiffusionConfig, "normalization", "step", "meta"}
            train_state.pt      optimizer, LR scheduler, RNG states, step (only what resuming needs)
        last                    the name of the newest complete checkpoint directory

A checkpoint directory is written under a temporary name and renamed into place, and ``last`` is
replaced atomically afterwards, so a kill at any moment leaves the previous checkpoint intact and
``last`` always names a complete one.

A policy published as a Hub model repo (``artibench publish --checkpoint``) holds the same
``model.safetensors`` and ``config.json``; ``hf:<org>/<name>`` (``@<revision>`` optional) names it
wherever a checkpoint is asked for, and is downloaded once into the Hugging Face cache.
"""

from __future__ import annotations

import json
import os
import shutil
from dataclasses import asdict
from pathlib import Path

import torch
from safetensors.torch import load_file, save_file

from artibench.datasets.atomic import fsync_dir, write_bytes_atomic
from artibench.models.artidiffusion.configuration import ArtiDiffusionConfig, Normalization

FORMAT = "artibench.policy/1"
WEIGHTS, CONFIG, TRAIN_STATE, LAST = "model.safetensors", "config.json", "train_state.pt", "last"


def step_dir_name(step: int) -> str:
    return f"step-{step:08d}"


def save_checkpoint(ckpt_root: Path, policy: torch.nn.Module, step: int, train_state: dict | None = None,
                    meta: dict | None = None, keep: int = 2) -> Path:
    """Write ``policy`` (and what resuming needs) as ``ckpt_root/step-<step>``; point ``last`` at it.

    Args:
        ckpt_root: the run's ``checkpoints`` directory (created if missing).
        policy: an ``ArtiDiffusionPolicy`` (anything with ``config`` and ``normalization``).
        step: optimisation steps done.
        train_state: optimizer / scheduler / RNG states for ``resume``; omitted for export-only.
        meta: JSON-ready facts stored in ``config.json`` (dataset, run id, code version, …).
        keep: complete checkpoints to keep; older ones are removed after the new one is in place.
    Returns:
        The checkpoint directory.
    """
    ckpt_root = Path(ckpt_root)
    ckpt_root.mkdir(parents=True, exist_ok=True)
    final = ckpt_root / step_dir_name(step)
    tmp = ckpt_root / f".{final.name}.tmp-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    state = {k: v.detach().contiguous().cpu() for k, v in policy.state_dict().items()}
    save_file(state, str(tmp / WEIGHTS))
    doc = {"format": FORMAT, "policy": policy.config.policy_name, "model": asdict(policy.config),
           "normalization": asdict(policy.normalization), "step": step, "meta": meta or {}}
    (tmp / CONFIG).write_text(json.dumps(doc, indent=2, sort_keys=True))
    if train_state is not None:
        torch.save({**train_state, "step": step}, tmp / TRAIN_STATE)
    for f in tmp.iterdir():
        with open(f, "rb") as fh:
            os.fsync(fh.fileno())
    if final.exists():  # re-saving the same step (a resumed run): the new copy wins
        shutil.rmtree(final)
    os.replace(tmp, final)
    fsync_dir(ckpt_root)
    write_bytes_atomic(ckpt_root / LAST, final.name.encode())
    for old in sorted(p for p in ckpt_root.glob("step-*") if p.is_dir())[:-keep]:
        shutil.rmtree(old, ignore_errors=True)
    return final


#: the prefix of a checkpoint published as a Hub model repo: ``hf:<org>/<name>[@<revision>]``
HUB_PREFIX = "hf:"


def hub_checkpoint(ref: str) -> Path:
    """The local folder of published policy ``ref`` (``hf:<org>/<name>[@<revision>]``), downloaded into
    the Hugging Face cache the first time (the endpoint is ``HF_ENDPOINT``'s; with ``HF_HUB_OFFLINE=1``
    set by the user, only the cache answers).

    Raises:
        FileNotFoundError: the repo (or revision) cannot be had; the message names it and why.
    """
    from huggingface_hub import snapshot_download
    from huggingface_hub.errors import HfHubHTTPError, LocalEntryNotFoundError, RepositoryNotFoundError

    from artibench.datasets.hub_offline import named_download

    repo_id, _, revision = ref.removeprefix(HUB_PREFIX).partition("@")
    try:
        with named_download():  # the user named it: not held back by ArtiBench's offline default
            return Path(snapshot_download(repo_id, repo_type="model", revision=revision or None,
                                          allow_patterns=[WEIGHTS, CONFIG, "train_config.json", "README.md"]))
    except (RepositoryNotFoundError, LocalEntryNotFoundError, HfHubHTTPError, ValueError) as exc:
        raise FileNotFoundError(f"checkpoint {ref}: the model repo {repo_id!r} cannot be downloaded "
                                f"({type(exc).__name__}: {str(exc).splitlines()[0]})") from None


def resolve_checkpoint(path: Path) -> Path:
    """A checkpoint directory from itself, a run's ``checkpoints`` directory, a run directory, or a
    published policy (``hf:<org>/<name>``, see ``hub_checkpoint``).

    Raises:
        FileNotFoundError: nothing there holds a complete checkpoint (the message says what was looked at).
    """
    if str(path).startswith(HUB_PREFIX):
        path = hub_checkpoint(str(path))
    path = Path(path)
    if (path / CONFIG).is_file() and (path / WEIGHTS).is_file():
        return path
    for root in (path / "checkpoints", path):
        last = root / LAST
        if last.is_file():
            ckpt = root / last.read_text().strip()
            if (ckpt / CONFIG).is_file() and (ckpt / WEIGHTS).is_file():
                return ckpt
            raise FileNotFoundError(f"{last} names {ckpt.name}, which is not a complete checkpoint")
    raise FileNotFoundError(f"no checkpoint at {path} (expected {CONFIG} + {WEIGHTS}, or a 'last' pointer "
                            f"in {path}/checkpoints)")


def read_checkpoint_config(path: Path) -> dict:
    """The ``config.json`` of the checkpoint at ``path`` (see ``resolve_checkpoint``), format-checked."""
    ckpt = resolve_checkpoint(path)
    doc = json.loads((ckpt / CONFIG).read_text())
    if doc.get("format") != FORMAT:
        raise ValueError(f"{ckpt / CONFIG}: format {doc.get('format')!r} is not {FORMAT!r}")
    return doc


def load_policy(path: Path, device: str = "cpu"):
    """The policy stored at ``path`` in eval mode, built from its own config (nothing else is needed)."""
    from artibench.models.artidiffusion.modeling import ArtiDiffusionPolicy  # heavy: torch + diffusers

    ckpt = resolve_checkpoint(path)
    doc = read_checkpoint_config(ckpt)
    policy = ArtiDiffusionPolicy(ArtiDiffusionConfig.from_dict(doc["model"]),
                                 Normalization(**doc["normalization"]))
    policy.load_state_dict(load_file(str(ckpt / WEIGHTS), device=device))
    return policy.to(device).eval()


def load_train_state(path: Path) -> dict:
    """What ``save_checkpoint`` stored for resuming (raises FileNotFoundError if it was export-only)."""
    ckpt = resolve_checkpoint(path)
    f = ckpt / TRAIN_STATE
    if not f.is_file():
        raise FileNotFoundError(f"{ckpt} holds no {TRAIN_STATE}: it cannot be resumed from")
    return torch.load(f, map_location="cpu", weights_only=False)
