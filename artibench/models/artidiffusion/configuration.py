"""ArtiDiffusion's configuration: a typed dataclass, validated on construction.

One config describes both policies of the paper's comparison:
  * ``artidiffusion`` (``use_affordance=True``): PointNet(cloud) ‖ MLP(state) ‖ MLP(contact point)
    ‖ Transformer(post-contact trajectory) → global condition of a FiLM 1-D temporal U-Net;
  * ``dp`` (``use_affordance=False``): the same network without the two affordance encoders — the
    diffusion-policy baseline the paper compares against.

Presets (``PRESETS``): ``default`` trains to a useful policy on CPU within an hour or two on
ArtiBench-S's training set, reading the cloud within 0.3 m of the part's path (``crop_radius``);
``tiny`` is for tests (seconds per hundred steps) and reads the whole cloud.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field, fields, replace
from typing import Annotated, Literal

import tyro

from artibench.datasets.features import ACTION_NAMES, STATE_NAMES
from artibench.models.tcp_actions import TCP_ACTION_DIM


@dataclass(frozen=True)
class ArtiDiffusionConfig:
    """Model and sampling hyper-parameters (shapes below: B batch, To obs steps, H horizon)."""

    # What the policy sees and does. The policy (artidiffusion | dp) is chosen by name, not by a flag,
    # and the two widths by the dataset's features.

    use_affordance: Annotated[bool, tyro.conf.Suppress] = True  # False: the `dp` baseline (no affordance encoders)
    n_obs_steps: int = 1  # To: observation frames in the condition (current frame and To-1 before)
    horizon: int = 16  # H: predicted action-sequence length (a multiple of 2 ** (len(down_dims) - 1))
    n_action_steps: int = 8  # actions executed from each predicted chunk before re-planning
    state_dim: Annotated[int, tyro.conf.Suppress] = len(STATE_NAMES)  # observation.state width
    action_dim: Annotated[int, tyro.conf.Suppress] = len(ACTION_NAMES)  # action width
    n_points: int = 256  # points fed to PointNet: the stored cloud's farthest-point-ordered prefix
    traj_len: int = 16  # post-contact trajectory waypoints, resampled by arc length
    # True: PointNet also sees every point's offset from the contact point and the state MLP the hand's
    # (in CONTACT_SCALE units), so the condition says where the target part is relative to the hand.
    # artidiffusion only; checkpoints from before the field existed load as False
    contact_frame: bool = False
    # > 0: PointNet reads only the stored points within this many metres of the contact point or a
    # trajectory waypoint (the first n_points of them, processor.crop_points), in training and at
    # inference, so what stands beside the object (the held-out L0 scenes' distractors) is left out
    # of the condition. 0: the whole cloud's prefix. artidiffusion only; older checkpoints load as 0
    crop_radius: float = 0.0
    # what a chunk's actions are: "joint" (the stored joint targets + gripper, action_dim wide), "tcp"
    # (the hand's target pose + gripper, TCP_ACTION_DIM wide, models/tcp_actions.py: converted from the
    # stored joint targets by forward kinematics for training and back by inverse kinematics at inference)
    # or "delta" (the joint targets as offsets from the current joints, models/relative_actions.py).
    # Checkpoints from before the field existed load as "joint"
    action_space: Literal["joint", "tcp", "delta"] = "joint"

    # Encoders.

    # shared per-point MLP widths, max-pooled; small, because PointNet is the largest part of a training
    # step on CPU (docs/BENCHMARKS.md, "The policy")
    pointnet_dims: tuple[int, ...] = (64, 128)
    state_dims: tuple[int, ...] = (64, 64)  # the state MLP's widths
    contact_dims: tuple[int, ...] = (64, 64)  # the contact point MLP's widths (artidiffusion only)
    traj_dim: int = 64  # Transformer width
    traj_layers: int = 2  # Transformer layers over the trajectory
    traj_heads: int = 4  # Transformer attention heads

    # The denoiser: LeRobot's FiLM conditional U-Net.

    down_dims: tuple[int, ...] = (128, 256)  # U-Net widths: a chunk within 50 ms on one core (bench/policy_latency.py)
    kernel_size: int = 3
    n_groups: int = 8
    diffusion_step_embed_dim: int = 128
    use_film_scale_modulation: bool = True

    # Diffusion, with diffusers' schedulers.

    num_train_timesteps: int = 100  # K of DDPM training (k ~ U(1, K))
    num_inference_steps: int = 10  # DDIM steps at inference
    beta_schedule: Literal["linear", "scaled_linear", "squaredcos_cap_v2"] = "squaredcos_cap_v2"
    clip_sample: bool = True
    clip_sample_range: float = 1.0

    def __post_init__(self) -> None:
        def need(ok: bool, what: str) -> None:
            if not ok:
                raise ValueError(f"ArtiDiffusionConfig.{what}")

        for name in ("n_obs_steps", "horizon", "n_action_steps", "state_dim", "action_dim", "n_points",
                     "traj_len", "traj_dim", "traj_layers", "traj_heads", "kernel_size", "n_groups",
                     "diffusion_step_embed_dim", "num_train_timesteps", "num_inference_steps"):
            need(getattr(self, name) >= 1, f"{name} must be >= 1, got {getattr(self, name)!r}")
        for name in ("pointnet_dims", "state_dims", "contact_dims", "down_dims"):
            dims = tuple(getattr(self, name))
            need(len(dims) >= 1 and all(int(d) >= 1 for d in dims), f"{name} must be positive widths, got {dims!r}")
            object.__setattr__(self, name, tuple(int(d) for d in dims))
        need(self.n_action_steps <= self.horizon - self.n_obs_steps + 1,
             f"n_action_steps={self.n_action_steps} must be <= horizon - n_obs_steps + 1 = "
             f"{self.horizon - self.n_obs_steps + 1}")
        stride = 2 ** (len(self.down_dims) - 1)
        need(self.horizon % stride == 0,
             f"horizon={self.horizon} must be a multiple of {stride} (the U-Net halves it {len(self.down_dims) - 1}x)")
        need(all(d % self.n_groups == 0 for d in self.down_dims),
             f"down_dims={self.down_dims} must be multiples of n_groups={self.n_groups}")
        need(self.traj_dim % self.traj_heads == 0,
             f"traj_dim={self.traj_dim} must be a multiple of traj_heads={self.traj_heads}")
        need(self.use_affordance or not self.contact_frame,
             "contact_frame=True needs use_affordance=True (the dp baseline has no contact point)")
        need(self.crop_radius >= 0, f"crop_radius must be >= 0 metres, got {self.crop_radius!r}")
        need(self.use_affordance or self.crop_radius == 0,
             "crop_radius > 0 needs use_affordance=True (the dp baseline has no contact point)")
        need(self.action_space in ACTION_SPACES,
             f"action_space={self.action_space!r} is not one of {sorted(ACTION_SPACES)}")
        need(self.num_inference_steps <= self.num_train_timesteps,
             f"num_inference_steps={self.num_inference_steps} must be <= num_train_timesteps="
             f"{self.num_train_timesteps}")
        need(self.beta_schedule in BETA_SCHEDULES,
             f"beta_schedule={self.beta_schedule!r} is not one of {sorted(BETA_SCHEDULES)}")
        need(self.clip_sample_range > 0, f"clip_sample_range must be > 0, got {self.clip_sample_range!r}")

    # ------------------------------------------------------------------ derived
    @property
    def policy_name(self) -> str:
        return "artidiffusion" if self.use_affordance else "dp"

    @property
    def output_dim(self) -> int:
        """Width of one predicted action: ``action_dim`` in joint space, TCP_ACTION_DIM (17) in hand space."""
        return ACTION_SPACES[self.action_space] or self.action_dim

    @property
    def global_cond_dim(self) -> int:
        """Width of the concatenated condition f_t."""
        per_step = self.pointnet_dims[-1] + self.state_dims[-1]
        extra = self.contact_dims[-1] + self.traj_dim if self.use_affordance else 0
        return per_step * self.n_obs_steps + extra

    # ------------------------------------------------------------------ (de)serialisation
    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=2, sort_keys=True)

    @classmethod
    def from_dict(cls, data: dict) -> ArtiDiffusionConfig:
        """Build from a stored dict (JSON lists become the tuples the fields hold); unknown keys are an
        error naming them, and missing ones take their defaults (configs stored before a field existed)."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(f"ArtiDiffusionConfig: unknown field(s) {unknown}")
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in data.items()})


BETA_SCHEDULES = {"linear", "scaled_linear", "squaredcos_cap_v2"}
#: action space → predicted width (None: the dataset's action width); models/tcp_actions.py for "tcp",
#: models/relative_actions.py for "delta"
ACTION_SPACES: dict[str, int | None] = {"joint": None, "tcp": TCP_ACTION_DIM, "delta": None}

#: named model sizes; ``policy`` (artidiffusion | dp) is applied on top with ``make_config``
PRESETS: dict[str, ArtiDiffusionConfig] = {
    # the part's neighbourhood only: the rest of the cloud is the scene, which the action does not
    # depend on (docs/BENCHMARKS.md, "The policy's cloud cropped"); the field's own default stays 0 so
    # checkpoints stored before it existed still load as the whole cloud
    "default": ArtiDiffusionConfig(crop_radius=0.3),
    "tiny": ArtiDiffusionConfig(
        horizon=8, n_action_steps=4, n_points=128, traj_len=8, pointnet_dims=(32, 64), state_dims=(32,),
        contact_dims=(32,), traj_dim=32, traj_layers=1, traj_heads=2, down_dims=(32, 64), kernel_size=3,
        diffusion_step_embed_dim=32, num_train_timesteps=50, num_inference_steps=5),
}

#: policy name → whether it is conditioned on the affordance
POLICIES: dict[str, bool] = {"artidiffusion": True, "dp": False}
#: what each policy and preset is, for the command line's help
DESCRIPTIONS = {"artidiffusion": "ArtiDiffusion: the point cloud, the state and the affordance (contact point and "
                                 "trajectory) condition the denoiser",
                "dp": "the diffusion-policy baseline: the same network without the affordance",
                "default": "", "tiny": "; the test-sized model (seconds per hundred steps)"}


def choice_name(policy: str, preset: str = "default") -> str:
    """The name ``train`` knows a policy at a preset size by: ``artidiffusion``, ``dp-tiny``, …"""
    return policy if preset == "default" else f"{policy}-{preset}"


def make_config(policy: str, preset: str = "default", **overrides) -> ArtiDiffusionConfig:
    """The config of ``policy`` (artidiffusion | dp) at size ``preset`` with ``overrides`` applied."""
    if policy not in POLICIES:
        raise ValueError(f"unknown policy {policy!r}; known: {sorted(POLICIES)}")
    if preset not in PRESETS:
        raise ValueError(f"unknown model preset {preset!r}; known: {sorted(PRESETS)}")
    base = replace(PRESETS[preset], use_affordance=POLICIES[policy],
                   contact_frame=PRESETS[preset].contact_frame and POLICIES[policy],
                   crop_radius=PRESETS[preset].crop_radius if POLICIES[policy] else 0.0)
    return replace(base, **overrides)


@dataclass(frozen=True)
class Normalization:
    """Min/max of the streams normalised to [-1, 1] (state and action, in the model's action space),
    stored in the checkpoint."""

    state_min: list[float] = field(default_factory=list)
    state_max: list[float] = field(default_factory=list)
    action_min: list[float] = field(default_factory=list)
    action_max: list[float] = field(default_factory=list)

    def __post_init__(self) -> None:
        for a, b in (("state_min", "state_max"), ("action_min", "action_max")):
            lo, hi = getattr(self, a), getattr(self, b)
            if len(lo) != len(hi):
                raise ValueError(f"Normalization.{a} has {len(lo)} values but {b} has {len(hi)}")
            if any(x > y for x, y in zip(lo, hi, strict=True)):
                raise ValueError(f"Normalization.{a} exceeds {b} somewhere: {lo} vs {hi}")


#: every policy at every preset size, by ``choice_name``: what ``train`` offers as its subcommands
CHOICES: dict[str, ArtiDiffusionConfig] = {choice_name(p, s): make_config(p, s) for p in POLICIES for s in PRESETS}
CHOICE_DESCRIPTIONS = {choice_name(p, s): DESCRIPTIONS[p] + DESCRIPTIONS[s] for p in POLICIES for s in PRESETS}
