"""Pre- and post-processing around ArtiDiffusion: normalisation, point and trajectory resampling.

Everything here is deterministic, so training and inference see inputs prepared the same way.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import Tensor, nn

from artibench.models.artidiffusion.configuration import Normalization

#: ranges narrower than this are constant streams (e.g. a finger joint that never moves): they map to 0
MIN_RANGE = 1e-4


class MinMaxNormalizer(nn.Module):
    """Maps state and action to [-1, 1] with per-dimension min/max kept as buffers (so in the weights)."""

    def __init__(self, norm: Normalization):
        super().__init__()
        for name in ("state", "action"):
            lo = torch.tensor(getattr(norm, f"{name}_min"), dtype=torch.float32)
            hi = torch.tensor(getattr(norm, f"{name}_max"), dtype=torch.float32)
            self.register_buffer(f"{name}_lo", lo)
            self.register_buffer(f"{name}_range", torch.clamp(hi - lo, min=MIN_RANGE))

    def _norm(self, name: str, x: Tensor) -> Tensor:
        lo, rng = getattr(self, f"{name}_lo"), getattr(self, f"{name}_range")
        return (x - lo) / rng * 2.0 - 1.0

    def state(self, x: Tensor) -> Tensor:
        return self._norm("state", x)

    def action(self, x: Tensor) -> Tensor:
        return self._norm("action", x)

    def unnormalize_action(self, x: Tensor) -> Tensor:
        return (x + 1.0) / 2.0 * self.action_range + self.action_lo


def first_points(cloud: Tensor, n_points: int) -> Tensor:
    """(…, M, 6) or flat (…, M * 6) → (…, n_points, 6): the first ``n_points`` points.

    Stored clouds are farthest-point sampled, so any prefix is itself a well-spread subset; taking
    the prefix (not a random subset) keeps training and inference inputs identical.
    """
    if cloud.shape[-1] != 6:
        cloud = cloud.reshape(*cloud.shape[:-1], -1, 6)
    if cloud.shape[-2] < n_points:
        raise ValueError(f"the stored point cloud has {cloud.shape[-2]} points; the model needs {n_points}")
    return cloud[..., :n_points, :]


def crop_points(cloud: Tensor, centers: Tensor, radius: float, n_points: int) -> Tensor:
    """(…, M, 6) or flat (…, M * 6), ``centers`` (…, K, 3) → (…, n_points, 6): the points within
    ``radius`` metres of any centre, the first ``n_points`` of them in stored order.

    Stored clouds are farthest-point ordered, so the points kept are a well-spread subset of the
    region. Fewer than ``n_points`` inside: they repeat cyclically (PointNet's max-pool is blind to
    repeats); none inside: the point nearest a centre repeats. The result is idempotent, so a window
    cropped once when a dataset reads it crops to itself again in the model.
    """
    if cloud.shape[-1] != 6:
        cloud = cloud.reshape(*cloud.shape[:-1], -1, 6)
    dist = torch.cdist(cloud[..., :3], centers).amin(dim=-1)  # (…, M)
    inside = dist <= radius
    # a stable sort on "outside" lists the inside points first, each in its stored order
    order = torch.sort((~inside).to(torch.uint8), dim=-1, stable=True).indices
    count = inside.sum(dim=-1, keepdim=True)  # (…, 1)
    slot = torch.arange(n_points, device=cloud.device) % count.clamp(min=1)  # (…, n_points)
    idx = torch.where(count > 0, torch.gather(order, -1, slot), dist.argmin(dim=-1, keepdim=True))
    return torch.gather(cloud, -2, idx[..., None].expand(*idx.shape, 6))


def crop_centers(contact: Tensor, trajectory: Tensor) -> Tensor:
    """(…, 3) contact point and (…, L, 3) post-contact trajectory → (…, L + 1, 3): where the part is
    over the motion, the centres ``crop_points`` keeps the cloud around."""
    return torch.cat([contact[..., None, :], trajectory], dim=-2)


def resample_trajectory(trajectory: np.ndarray, n: int) -> np.ndarray:
    """(K, 3) waypoints → (n, 3) evenly spaced by arc length (K ≥ 1; a single point repeats)."""
    traj = np.asarray(trajectory, dtype=np.float64).reshape(-1, 3)
    if len(traj) == 0:
        raise ValueError("the affordance trajectory is empty")
    if len(traj) == 1:
        return np.repeat(traj, n, axis=0).astype(np.float32)
    seg = np.linalg.norm(np.diff(traj, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] < 1e-9:
        return np.repeat(traj[:1], n, axis=0).astype(np.float32)
    t = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(t, s, traj[:, i]) for i in range(3)], axis=1).astype(np.float32)


def affordance_arrays(affordance: dict, traj_len: int) -> tuple[np.ndarray, np.ndarray]:
    """A sidecar/memory affordance dict → (contact point (3,), trajectory (traj_len, 3)), float32, world frame.

    Raises:
        ValueError: the dict lacks ``contact_point`` or ``trajectory``.
    """
    missing = [k for k in ("contact_point", "trajectory") if k not in affordance]
    if missing:
        raise ValueError(f"affordance lacks {missing}")
    contact = np.asarray(affordance["contact_point"], dtype=np.float32).reshape(3)
    return contact, resample_trajectory(affordance["trajectory"], traj_len)
