"""`artibench train`: a LeRobot dataset → an ArtiDiffusion / DP checkpoint, tracked in W&B and the catalog.

Writes under ``<data root>/runs/<run_id>/``::

    train_config.json     the full training + model config of the run
    metrics.jsonl         one line per logged step (step, loss, lr, samples_per_s) — DuckDB reads it
    loss.png              the loss curve
    checkpoints/          see ``models/checkpoint.py`` (kill-safe; ``last`` names the newest)
    wandb/                the W&B run (offline by default: ``wandb sync runs/<run_id>/wandb/offline-run-*``)

Weight averaging: with ``ema`` (the default) the checkpoints' ``model.safetensors`` hold an
exponential moving average of the weights (diffusers' ``EMAModel``, decay warm-up with power 0.75 up
to 0.9999, as in Diffusion Policy), which is what evaluation loads; the raw weights and the average's
state are in ``train_state.pt`` for resuming.

Determinism and resume: the sample order is a per-epoch permutation seeded by (seed, epoch)
(``pipelines/sampling.py``; ``oversample`` repeats chosen variations' samples within it) and the
diffusion noise of step s is seeded by (seed, s), so a run killed and resumed from a checkpoint
continues exactly where the checkpoint stood: same batches, same noise, restored optimizer and
LR-scheduler state. Steps after the last checkpoint are redone (at most ``save_every``).
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass, field
from datetime import UTC, datetime
from pathlib import Path

import torch
from diffusers.optimization import get_scheduler
from torch.utils.data import DataLoader
from tqdm.auto import tqdm

from artibench.datasets.atomic import write_bytes_atomic
from artibench.datasets.root import DataRoot, default_home
from artibench.models.artidiffusion.configuration import ArtiDiffusionConfig
from artibench.models.checkpoint import (
    load_policy,
    load_train_state,
    read_checkpoint_config,
    resolve_checkpoint,
    save_checkpoint,
)
from artibench.models.policy_dataset import PolicyDataset, SampleCache
from artibench.pipelines.sampling import EpochSampler, sample_repeats
from artibench.pipelines.tracked_run import WandbSpec, tracked_run
from artibench.pipelines.train_config import TrainConfig


@dataclass
class TrainSummary:
    """What a training run wrote where."""

    run_id: str
    run_dir: Path
    checkpoint: Path
    policy: str
    dataset: str
    episodes: int
    samples: int
    start_step: int
    steps: int
    final_loss: float
    seconds: float
    samples_per_s: float
    wandb_dir: Path | None
    metrics: dict = field(default_factory=dict)
    loader: str = ""  # where the batches came from, e.g. "cached in memory (116 MB, read in 13 s)"

    def render(self) -> str:
        resumed = f" (resumed at step {self.start_step})" if self.start_step else ""
        lines = [
            f"run         {self.run_id}  ({self.policy} on {self.dataset}: {self.episodes} episodes, "
            f"{self.samples} samples)",
            f"steps       {self.steps}{resumed} in {self.seconds:.0f} s ({self.samples_per_s:.0f} samples/s)",
            f"final loss  {self.final_loss:.4f}",
            f"samples     {self.loader}",
            f"checkpoint  {self.checkpoint}",
            f"metrics     {self.run_dir / 'metrics.jsonl'}  (plot: {self.run_dir / 'loss.png'})",
        ]
        if self.wandb_dir is not None:
            lines.append(f"wandb       {self.wandb_dir}   (upload: wandb sync {self.wandb_dir})")
        lines.append(f"roll out    artibench rollout --checkpoint {self.run_dir}")
        return "\n".join(lines)


def _to_device(batch: dict, device: str) -> dict:
    return {k: v.to(device) if isinstance(v, torch.Tensor) else v for k, v in batch.items()}


def make_optimizer(policy: torch.nn.Module, lr: float, weight_decay: float) -> torch.optim.AdamW:
    """AdamW with Diffusion Policy's betas, on torch's fused kernel: the same update as the default
    ``foreach`` one, 28 → 7 ms a step for the default model on 2 CPU cores (docs/BENCHMARKS.md,
    "The fused optimizer"). A resumed run keeps the kernel it was started with: ``load_state_dict``
    restores the stored param group's ``fused`` flag."""
    return torch.optim.AdamW(policy.parameters(), lr=lr, betas=(0.95, 0.999), eps=1e-8, weight_decay=weight_decay,
                             fused=True)


def _make_ema(policy: torch.nn.Module, state: dict | None):
    """diffusers' ``EMAModel`` over the policy's parameters (Diffusion Policy's settings), restored from
    ``state`` when resuming."""
    from diffusers.training_utils import EMAModel

    ema = EMAModel(policy.parameters(), decay=0.9999, min_decay=0.0, update_after_step=0, use_ema_warmup=True,
                   inv_gamma=1.0, power=0.75, foreach=True)
    if state is not None:
        ema.load_state_dict(state)
    return ema


def _save_averaged(ckpt_root: Path, policy: torch.nn.Module, ema, step: int, train_state: dict, meta: dict) -> None:
    """A checkpoint whose weights are the average; the raw weights and the EMA state go to the train state."""
    raw = {k: v.detach().clone().cpu() for k, v in policy.state_dict().items()}
    params = list(policy.parameters())
    ema.store(params)
    ema.copy_to(params)
    try:
        save_checkpoint(ckpt_root, policy, step, {**train_state, "model": raw, "ema": ema.state_dict()}, meta)
    finally:
        ema.restore(params)


def _truncate_metrics(path: Path, after_step: int) -> None:
    """Drop metric lines past ``after_step`` (a resumed run redoes them)."""
    if not path.is_file():
        return
    keep = [ln for ln in path.read_text().splitlines() if ln and json.loads(ln)["step"] <= after_step]
    write_bytes_atomic(path, ("".join(f"{ln}\n" for ln in keep)).encode())


def plot_loss(metrics_path: Path, out: Path, title: str) -> Path | None:
    """Loss (log scale) against step from ``metrics.jsonl``, as a PNG; None when nothing was logged."""
    rows = [json.loads(ln) for ln in metrics_path.read_text().splitlines() if ln] if metrics_path.is_file() else []
    if not rows:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=100)
    ax.plot([r["step"] for r in rows], [r["loss"] for r in rows])
    ax.set_yscale("log")
    ax.set_xlabel("step")
    ax.set_ylabel("noise-prediction MSE")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return out


def train(cfg: TrainConfig) -> TrainSummary:
    """Train ``cfg.policy`` on ``cfg.dataset``; see the module docstring for what is written."""
    from artibench.models.artidiffusion.modeling import ArtiDiffusionPolicy  # heavy

    home = Path(cfg.home) if cfg.home is not None else default_home()
    root = DataRoot(home)
    run_id = cfg.run_id or f"train-{cfg.new_model_config().policy_name}-{datetime.now(UTC).strftime('%Y%m%dT%H%M%S')}"
    run_dir = root.runs_dir / run_id
    ckpt_root = run_dir / "checkpoints"
    if cfg.resume:
        resolve_checkpoint(ckpt_root)  # FileNotFoundError naming what is missing
    elif run_dir.exists():
        raise FileExistsError(f"run {run_id!r} already exists at {run_dir}; pass --resume to continue it")
    stored_path = run_dir / "train_config.json"
    if cfg.resume:
        stored = json.loads(stored_path.read_text())
        model_cfg, use_ema = cfg.resumed_model_config(stored, stored_path), cfg.resumed_ema(stored, stored_path)
        oversample = cfg.resumed_oversample(stored, stored_path)
    else:
        model_cfg, use_ema, oversample = cfg.new_model_config(), cfg.ema is not False, tuple(cfg.oversample)
    init = resolve_checkpoint(cfg.init_from) if cfg.init_from else None  # a published policy is downloaded here
    if init is not None:
        model_cfg = cfg.initial_model_config(ArtiDiffusionConfig.from_dict(read_checkpoint_config(init)["model"]),
                                             cfg.init_from)
    dataset_dir = root.dataset_path(cfg.dataset)
    data = PolicyDataset(dataset_dir, home, model_cfg)  # raises before anything is written
    t_cache = time.time()
    cache = SampleCache(data, progress=cfg.progress) if cfg.cache_samples else None  # before anything is written
    loader_text = (f"cached in memory ({cache.nbytes / 1e6:.0f} MB, read in {time.time() - t_cache:.0f} s)"
                   if cache is not None else f"streamed by {cfg.num_workers or 'no'} DataLoader worker(s)")
    repeats = sample_repeats(data.sample_variations(), oversample) if oversample else None
    torch.manual_seed(cfg.seed)
    # from a checkpoint: its weights and its normalisation, so that the weights keep their meaning
    policy = (load_policy(init, cfg.device).train() if init is not None
              else ArtiDiffusionPolicy(model_cfg, data.normalization()).to(cfg.device))
    optimizer = make_optimizer(policy, cfg.lr, cfg.weight_decay)
    lr_sched = get_scheduler("cosine", optimizer, num_warmup_steps=cfg.warmup_steps, num_training_steps=cfg.steps)
    start = 0
    if cfg.resume:
        state = load_train_state(ckpt_root)
        # with EMA the checkpoint's weights are the average; the raw ones are in the train state
        raw = state["model"] if "model" in state else load_policy(ckpt_root, cfg.device).state_dict()
        policy.load_state_dict(raw)
        optimizer.load_state_dict(state["optimizer"])
        lr_sched.load_state_dict(state["lr_scheduler"])
        start = int(state["step"])
    ema = _make_ema(policy, state.get("ema") if cfg.resume else None) if use_ema else None
    # the model is stored once, as "model"; the training settings name its policy
    train_fields = {**json.loads(json.dumps(asdict(cfg), default=str)), "policy": model_cfg.policy_name, "ema": use_ema,
                    "oversample": list(oversample)}
    if cfg.resume:  # where its first weights came from stays as the run was started
        train_fields["init_from"] = stored["train"].get("init_from")
    sampler = EpochSampler(len(data), cfg.seed, start * cfg.batch_size, repeats)
    full_config = {"train": train_fields, "model": json.loads(model_cfg.to_json()),
                   "dataset_dir": str(dataset_dir.resolve()), "episodes": data.num_episodes, "samples": len(data),
                   "epoch_samples": sampler.epoch_length}
    run_dir.mkdir(parents=True, exist_ok=True)
    write_bytes_atomic(stored_path, json.dumps(full_config, indent=2).encode())
    metrics_path = run_dir / "metrics.jsonl"
    _truncate_metrics(metrics_path, start)
    tracking = WandbSpec(cfg.wandb_project, cfg.wandb_mode, "train", run_dir, full_config)
    with tracked_run(root, run_id, "train", full_config, str(run_dir.relative_to(home)), tracking) as run:
        wb = run.wandb
        if cache is not None:
            loader = cache.batches(sampler, cfg.batch_size)
        else:
            loader = DataLoader(data, batch_size=cfg.batch_size, sampler=sampler, num_workers=cfg.num_workers,
                                drop_last=True, persistent_workers=cfg.num_workers > 0,
                                prefetch_factor=4 if cfg.num_workers else None)
        meta = {"run_id": run_id, "dataset": cfg.dataset, "dataset_dir": full_config["dataset_dir"],
                "cloud_points": data.cloud_points}
        policy.train()
        started, loss_value, t_log, n_log = time.time(), float("nan"), time.time(), 0
        step = start
        bar = tqdm(total=cfg.steps, initial=start, desc=f"train {model_cfg.policy_name}", unit="step",
                   disable=not cfg.progress)
        try:
            batches = iter(loader)
            with open(metrics_path, "a") as mf:
                while step < cfg.steps:
                    batch = _to_device(next(batches), cfg.device)
                    gen = torch.Generator(device=cfg.device).manual_seed(cfg.seed * 1_000_003 + step)
                    loss = policy.compute_loss(batch, generator=gen)
                    optimizer.zero_grad(set_to_none=True)
                    loss.backward()
                    torch.nn.utils.clip_grad_norm_(policy.parameters(), 10.0)
                    optimizer.step()
                    lr_sched.step()
                    if ema is not None:
                        ema.step(policy.parameters())
                    step += 1
                    n_log += cfg.batch_size
                    loss_value = float(loss.detach())
                    bar.update(1)
                    if step % cfg.log_every == 0 or step == cfg.steps:
                        rate = n_log / max(time.time() - t_log, 1e-9)
                        row = {"step": step, "loss": loss_value, "lr": lr_sched.get_last_lr()[0],
                               "samples_per_s": rate}
                        mf.write(json.dumps(row) + "\n")
                        mf.flush()
                        if wb is not None:
                            wb.log({"train/loss": loss_value, "train/lr": row["lr"], "train/samples_per_s": rate},
                                   step=step)
                        bar.set_postfix(loss=f"{loss_value:.4f}")
                        t_log, n_log = time.time(), 0
                    if step % cfg.save_every == 0 or step == cfg.steps:
                        train_state = {"optimizer": optimizer.state_dict(), "lr_scheduler": lr_sched.state_dict()}
                        if ema is None:
                            save_checkpoint(ckpt_root, policy, step, train_state, meta)
                        else:
                            _save_averaged(ckpt_root, policy, ema, step, train_state, meta)
        finally:
            bar.close()
            seconds = time.time() - started
            run.metrics = metrics = {"final_loss": loss_value, "steps": step, "start_step": start,
                                     "samples_per_s": (step - start) * cfg.batch_size / max(seconds, 1e-9)}
    plot_loss(metrics_path, run_dir / "loss.png", f"{run_id} ({model_cfg.policy_name} on {cfg.dataset})")
    wandb_dir = None
    if wb is not None:
        runs = sorted((run_dir / "wandb").glob(f"*-{run_id}"), key=lambda p: p.stat().st_mtime)
        wandb_dir = runs[-1] if runs else run_dir / "wandb"
    return TrainSummary(run_id=run_id, run_dir=run_dir, checkpoint=resolve_checkpoint(ckpt_root),
                        policy=model_cfg.policy_name, dataset=cfg.dataset, episodes=data.num_episodes,
                        samples=len(data), start_step=start,
                        steps=step, final_loss=loss_value, seconds=seconds, samples_per_s=metrics["samples_per_s"],
                        wandb_dir=wandb_dir, metrics=metrics, loader=loader_text)
