"""ArtiDiffusion: an affordance-conditioned diffusion policy over action chunks.

Shapes: B batch, To = ``n_obs_steps``, H = ``horizon``, Ds / Da state / action widths,
M stored points per cloud, L trajectory waypoints.

Batch contract (``compute_loss`` and ``sample_actions``), tensors float32:
    observation.state        (B, To, Ds)
    observation.pointcloud   (B, To, M * 6) or (B, To, M, 6)
    action                   (B, H, Da')      training only; index 0 is the action at obs step 0; Da' =
                                              ``output_dim``, in the model's action space
    action_is_pad            (B, H) bool      optional; padded steps are left out of the loss
    affordance.contact_point (B, 3)           artidiffusion only
    affordance.trajectory    (B, L, 3)        artidiffusion only

With ``crop_radius`` > 0 PointNet reads the stored points within that radius of the contact point or
a trajectory waypoint (``processor.crop_points``) instead of the cloud's first N.
With ``contact_frame`` PointNet reads (B·To, N, 9) = xyz + rgb + (xyz − contact) / CONTACT_SCALE and
the state MLP Ds + 3 inputs, the last three (tcp − contact) / CONTACT_SCALE.

The denoiser is LeRobot's ``DiffusionConditionalUnet1d`` (1-D temporal U-Net, FiLM conditioning in
every residual block, sinusoidal diffusion-step embedding); DDPM training noise and DDIM / DDPM
sampling are diffusers' schedulers. The four encoders are ``encoders.py``.
"""

from __future__ import annotations

from collections import deque
from types import SimpleNamespace

import numpy as np
import torch
import torch.nn.functional as F
from diffusers.schedulers.scheduling_ddim import DDIMScheduler
from diffusers.schedulers.scheduling_ddpm import DDPMScheduler
from lerobot.policies.diffusion.modeling_diffusion import DiffusionConditionalUnet1d
from torch import Tensor, nn

from artibench.datasets import features as F_
from artibench.models.artidiffusion.configuration import ArtiDiffusionConfig, Normalization
from artibench.models.artidiffusion.encoders import PointNetEncoder, TrajectoryEncoder, mlp
from artibench.models.artidiffusion.processor import (
    MinMaxNormalizer,
    affordance_arrays,
    crop_centers,
    crop_points,
    first_points,
)
from artibench.models.relative_actions import to_absolute
from artibench.models.tcp_actions import kinematics, tcp_to_joint

SAMPLERS = ("ddim", "ddpm")
#: the hand's position inside observation.state
TCP_XYZ = slice(F_.STATE_NAMES.index("tcp_x"), F_.STATE_NAMES.index("tcp_z") + 1)
#: metres per unit of the contact-frame offsets: a 1 cm offset reads 0.1 and a 50 cm one 5, a range
#: the first linear layers pass at their initial scale (raw metres would need weights ~10x larger)
CONTACT_SCALE = 0.1


def _unet_config(cfg: ArtiDiffusionConfig) -> SimpleNamespace:
    """The fields LeRobot's U-Net reads from its ``DiffusionConfig``, and nothing else."""
    return SimpleNamespace(
        diffusion_step_embed_dim=cfg.diffusion_step_embed_dim, down_dims=cfg.down_dims,
        kernel_size=cfg.kernel_size, n_groups=cfg.n_groups, use_film_scale_modulation=cfg.use_film_scale_modulation,
        action_feature=SimpleNamespace(shape=(cfg.output_dim,)))


class ArtiDiffusionPolicy(nn.Module):
    """The policy network, its normaliser and its schedulers; see the module docstring for shapes."""

    def __init__(self, config: ArtiDiffusionConfig, normalization: Normalization):
        super().__init__()
        if len(normalization.state_min) != config.state_dim or len(normalization.action_min) != config.output_dim:
            raise ValueError(f"normalization has {len(normalization.state_min)} state / {len(normalization.action_min)}"
                             f" action dims; the config expects {config.state_dim} / {config.output_dim}")
        self.config, self.normalization = config, normalization
        self.normalizer = MinMaxNormalizer(normalization)
        extra = 3 if config.contact_frame else 0  # the offsets from the contact point
        self.pointnet = PointNetEncoder(config.pointnet_dims, in_channels=6 + extra)
        self.state_encoder = mlp(config.state_dim + extra, config.state_dims)
        if config.use_affordance:
            self.contact_encoder = mlp(3, config.contact_dims)
            self.trajectory_encoder = TrajectoryEncoder(config.traj_len, config.traj_dim, config.traj_layers,
                                                        config.traj_heads)
        self.unet = DiffusionConditionalUnet1d(_unet_config(config), global_cond_dim=config.global_cond_dim)
        sched = dict(num_train_timesteps=config.num_train_timesteps, beta_schedule=config.beta_schedule,
                     clip_sample=config.clip_sample, clip_sample_range=config.clip_sample_range,
                     prediction_type="epsilon")
        self.noise_scheduler = DDPMScheduler(**sched)
        self.samplers = {"ddpm": DDPMScheduler(**sched), "ddim": DDIMScheduler(**sched)}
        self._history: deque[dict[str, Tensor]] = deque(maxlen=config.n_obs_steps)

    # ------------------------------------------------------------------ conditioning
    def encode(self, batch: dict[str, Tensor]) -> Tensor:
        """The global condition f_t, (B, global_cond_dim)."""
        cfg = self.config
        state = self.normalizer.state(batch[F_.OBS_STATE])  # (B, To, Ds)
        B, To = state.shape[:2]
        if To != cfg.n_obs_steps:
            raise ValueError(f"{F_.OBS_STATE} has {To} observation steps; the model expects {cfg.n_obs_steps}")
        if cfg.crop_radius > 0:  # around the part's path (idempotent on a window the dataset cropped)
            centers = crop_centers(batch[F_.AFFORDANCE_CONTACT], batch[F_.AFFORDANCE_TRAJECTORY])  # (B, L+1, 3)
            cloud = crop_points(batch[F_.OBS_POINTCLOUD], centers[:, None].expand(B, To, -1, 3), cfg.crop_radius,
                                cfg.n_points)
        else:
            cloud = first_points(batch[F_.OBS_POINTCLOUD], cfg.n_points)  # (B, To, N, 6)
        if cfg.contact_frame:
            contact = batch[F_.AFFORDANCE_CONTACT][:, None]  # (B, 1, 3)
            tcp = batch[F_.OBS_STATE][..., TCP_XYZ]  # (B, To, 3), world frame (not normalised)
            cloud = torch.cat([cloud, (cloud[..., :3] - contact[:, None]) / CONTACT_SCALE], dim=-1)
            state = torch.cat([state, (tcp - contact) / CONTACT_SCALE], dim=-1)
        per_step = torch.cat([self.pointnet(cloud.flatten(0, 1)).reshape(B, To, -1),
                              self.state_encoder(state)], dim=-1)
        parts = [per_step.flatten(1)]
        if cfg.use_affordance:
            contact = batch[F_.AFFORDANCE_CONTACT]  # (B, 3)
            traj = batch[F_.AFFORDANCE_TRAJECTORY]  # (B, L, 3)
            parts += [self.contact_encoder(contact), self.trajectory_encoder(traj - contact[:, None])]
        return torch.cat(parts, dim=-1)

    # ------------------------------------------------------------------ training
    def compute_loss(self, batch: dict[str, Tensor], generator: torch.Generator | None = None) -> Tensor:
        """DDPM noise-prediction MSE: k ~ U{0, K-1}, x_k = add_noise(a, ε, k), loss = ‖ε̂ - ε‖²."""
        cond = self.encode(batch)
        actions = self.normalizer.action(batch[F_.ACTION])  # (B, H, Da)
        if actions.shape[1] != self.config.horizon:
            raise ValueError(f"{F_.ACTION} has {actions.shape[1]} steps; the model's horizon is {self.config.horizon}")
        noise = torch.randn(actions.shape, generator=generator, device=actions.device)
        k = torch.randint(0, self.config.num_train_timesteps, (actions.shape[0],), generator=generator,
                          device=actions.device)
        noisy = self.noise_scheduler.add_noise(actions, noise, k)
        err = F.mse_loss(self.unet(noisy, k, global_cond=cond), noise, reduction="none")
        pad = batch.get("action_is_pad")
        if pad is None:
            return err.mean()
        keep = (~pad.bool()).unsqueeze(-1).float()
        return (err * keep).sum() / (keep.sum() * err.shape[-1]).clamp(min=1.0)

    # ------------------------------------------------------------------ sampling
    def denoising_steps(self, sampler: str, num_steps: int | None = None) -> int:
        """The steps ``sample_actions`` takes: ``num_steps``, else ``num_inference_steps`` for DDIM and K for DDPM."""
        cfg = self.config
        return num_steps or (cfg.num_inference_steps if sampler == "ddim" else cfg.num_train_timesteps)

    @torch.no_grad()
    def sample_actions(self, batch: dict[str, Tensor], sampler: str = "ddim", num_steps: int | None = None,
                       generator: torch.Generator | None = None) -> Tensor:
        """Denoise a full chunk, (B, H, output_dim), unnormalised, in the model's action space (joint
        targets + gripper, or hand poses + gripper: models/tcp_actions.py).

        Args:
            sampler: ``ddim`` (deterministic, eta = 0) or ``ddpm`` (stochastic, all K steps by default).
            num_steps: denoising steps; default ``num_inference_steps`` for DDIM and K for DDPM.
            generator: the source of the initial noise (and of DDPM's per-step noise); fix its seed
                for reproducible chunks.
        """
        if sampler not in SAMPLERS:
            raise ValueError(f"unknown sampler {sampler!r}; known: {list(SAMPLERS)}")
        cfg = self.config
        steps = self.denoising_steps(sampler, num_steps)
        if not 1 <= steps <= cfg.num_train_timesteps:
            raise ValueError(f"num_steps={steps} must be in [1, {cfg.num_train_timesteps}]")
        cond = self.encode(batch)
        B, device = cond.shape[0], cond.device
        x = torch.randn((B, cfg.horizon, cfg.output_dim), generator=generator, device=device)
        scheduler = self.samplers[sampler]
        scheduler.set_timesteps(steps)
        for t in scheduler.timesteps:
            eps = self.unet(x, torch.full((B,), int(t), dtype=torch.long, device=device), global_cond=cond)
            extra = {"eta": 0.0} if sampler == "ddim" else {}
            x = scheduler.step(eps, t, x, generator=generator, **extra).prev_sample
        return self.normalizer.unnormalize_action(x)

    # ------------------------------------------------------------------ the evaluation hook
    def reset(self) -> None:
        """Forget the observation history (call at every episode start)."""
        self._history.clear()

    def observe(self, observation: dict) -> dict[str, Tensor]:
        """Add a frame to the history without sampling (a frame a chunk's action was executed on);
        returns the frame as stored.

        Training windows hold consecutive frames (LeRobot's ``delta_timestamps``), so with
        ``n_obs_steps`` > 1 every frame between two chunks must pass through here (or through
        ``predict_action``, which calls it); else the condition would hold frames ``n_action_steps``
        apart. Only ``observation.state`` and ``observation.pointcloud`` are read.
        """
        frame = {k: torch.as_tensor(np.asarray(observation[k], dtype=np.float32))
                 for k in (F_.OBS_STATE, F_.OBS_POINTCLOUD)}
        if not self._history:
            self._history.extend([frame] * self.config.n_obs_steps)
        else:
            self._history.append(frame)
        return frame

    @torch.no_grad()
    def predict_action(self, observation: dict, sampler: str = "ddim", num_steps: int | None = None,
                       seed: int = 0) -> np.ndarray:
        """One observation → the next ``n_action_steps`` joint-target actions, (n_action_steps, Da) float32
        (in every action space: ``joint_targets`` converts the chunk).

        Args:
            observation: the current frame, unbatched: ``observation.state`` (Ds,),
                ``observation.pointcloud`` (M, 6) or (M * 6,), and for artidiffusion an
                ``affordance`` dict with ``contact_point`` (3,) and ``trajectory`` (K, 3), world frame.
                The last ``n_obs_steps`` frames passed since ``reset`` (here or to ``observe``) form
                the condition (the first frame is repeated until there are enough, as LeRobot's
                padding does).
            seed: seeds the initial noise, so a given history always gives the same chunk.
        """
        cfg = self.config
        frame = self.observe(observation)
        device = next(self.parameters()).device
        batch = {k: torch.stack([h[k] for h in self._history])[None].to(device) for k in frame}
        if cfg.use_affordance:
            if "affordance" not in observation:
                raise ValueError("artidiffusion needs observation['affordance'] (contact_point, trajectory)")
            contact, traj = affordance_arrays(observation["affordance"], cfg.traj_len)
            batch[F_.AFFORDANCE_CONTACT] = torch.as_tensor(contact)[None].to(device)
            batch[F_.AFFORDANCE_TRAJECTORY] = torch.as_tensor(traj)[None].to(device)
        gen = torch.Generator(device=device).manual_seed(seed)
        chunk = self.sample_actions(batch, sampler=sampler, num_steps=num_steps, generator=gen)[0]
        start = cfg.n_obs_steps - 1  # the chunk starts at the oldest observation step
        chunk = chunk[start: start + cfg.n_action_steps].cpu().numpy().astype(np.float32)
        contact = batch[F_.AFFORDANCE_CONTACT][0].cpu().numpy() if cfg.use_affordance else np.zeros(3)
        return self.joint_targets(chunk, frame[F_.OBS_STATE].numpy(), contact)

    def joint_targets(self, chunk: np.ndarray, state: np.ndarray, contact: np.ndarray) -> np.ndarray:
        """A chunk in the model's action space, (n, output_dim) → the controller's joint targets + gripper,
        (n, Da) float32: hand poses by inverse kinematics (seeded at the predicted joints), offsets
        added to the current joints (and held within the arm's limits). ``state`` (Ds,) is the
        current frame; ``contact`` (3,) the contact point (zeros without an affordance)."""
        space = self.config.action_space
        if space == "tcp":
            return tcp_to_joint(chunk, state, contact)
        if space == "delta":
            return to_absolute(chunk, state, kinematics().limits[:7])
        return np.asarray(chunk, dtype=np.float32)
