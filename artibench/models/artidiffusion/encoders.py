"""ArtiDiffusion's four observation encoders (shapes: B batch, N points, L waypoints).

The paper conditions its denoiser on f_t = [PointNet(P_t), MLP(S_t), MLP(c), Transformer(τ)].
PyTorch has no PointNet, so the per-point MLP + max-pool is written here (12 lines); the
trajectory encoder is ``torch.nn.TransformerEncoder``.
"""

from __future__ import annotations

import torch
from torch import Tensor, nn


def mlp(in_dim: int, dims: tuple[int, ...], final_activation: bool = True) -> nn.Sequential:
    """Linear layers of widths ``dims`` with Mish between them (and after the last if asked)."""
    layers: list[nn.Module] = []
    for i, d in enumerate(dims):
        layers.append(nn.Linear(in_dim, d))
        if i < len(dims) - 1 or final_activation:
            layers.append(nn.Mish())
        in_dim = d
    return nn.Sequential(*layers)


class PointNetEncoder(nn.Module):
    """PointNet: a shared per-point MLP, then a max over points.

    Input (B, N, in_channels): xyz (world, m) + rgb in [0, 1], then any per-point extras (the
    offsets from the contact point in the contact frame); output (B, dims[-1]).
    LayerNorm after each hidden width keeps the max-pooled feature well scaled whatever the
    cloud's extent (the original uses BatchNorm, which misbehaves with batch size 1 at inference).
    """

    def __init__(self, dims: tuple[int, ...], in_channels: int = 6):
        super().__init__()
        layers: list[nn.Module] = []
        prev = in_channels
        for i, d in enumerate(dims):
            layers.append(nn.Linear(prev, d))
            if i < len(dims) - 1:
                layers += [nn.LayerNorm(d), nn.Mish()]
            prev = d
        self.point_mlp = nn.Sequential(*layers)
        self.out_dim = dims[-1]

    def forward(self, points: Tensor) -> Tensor:
        return self.point_mlp(points).amax(dim=-2)


class TrajectoryEncoder(nn.Module):
    """Transformer encoder over the post-contact trajectory.

    Input (B, L, 3) waypoints (world, m), given relative to the contact point so that the encoder
    sees the motion's shape and direction; output (B, dim), the mean over waypoints.
    """

    def __init__(self, traj_len: int, dim: int, layers: int, heads: int):
        super().__init__()
        self.embed = nn.Linear(3, dim)
        self.position = nn.Parameter(torch.zeros(1, traj_len, dim))
        nn.init.normal_(self.position, std=0.02)
        layer = nn.TransformerEncoderLayer(d_model=dim, nhead=heads, dim_feedforward=dim * 4, dropout=0.0,
                                           activation="gelu", batch_first=True, norm_first=True)
        # nested tensors are an inference fast path for padded batches; ours are dense
        self.encoder = nn.TransformerEncoder(layer, num_layers=layers, enable_nested_tensor=False)
        self.norm = nn.LayerNorm(dim)
        self.out_dim = dim

    def forward(self, trajectory: Tensor) -> Tensor:
        x = self.embed(trajectory) + self.position[:, : trajectory.shape[1]]
        return self.norm(self.encoder(x)).mean(dim=1)
