"""Embedders of a target part's first-frame view: (RGB crop, part point cloud) → unit vector.

Every embedder has a ``name`` and a ``version``; both are stored with each memory row, and
retrieval only compares rows of the querying embedder, so changing an embedder is a new version,
never a silent mix.

``crop_geom@1`` (the default) is offline, weight-free and deterministic. Its three blocks:
  * appearance (48): the crop at 4×4, mean colour removed — the part's layout (a handle's dark bar
    across a lighter panel) independent of overall brightness;
  * colour (24): per-channel 8-bin histograms, square-rooted (Hellinger) — material and paint;
  * geometry (9): the part cloud in its principal frame — extents (size: a small vs a long drawer),
    their ratios (shape), and how vertical the principal axes are (a drawer front vs a lid).
Blocks are normalised separately and weighted so that geometry counts for as much as appearance:
the paper's retrieval must find parts that move alike, and geometry says more about that.

``clip@1`` is an optional extra: an open_clip image model loaded from a local path the user names
(nothing is downloaded); it embeds the crop only.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Protocol

import numpy as np
from PIL import Image


class Embedder(Protocol):
    name: str
    version: str
    dim: int

    def embed(self, crop: np.ndarray, cloud: np.ndarray) -> np.ndarray:
        """(H, W, 3) uint8 crop and (N, 3) world points → (dim,) float32 with unit norm."""


def _unit(v: np.ndarray) -> np.ndarray:
    n = float(np.linalg.norm(v))
    return v / n if n > 1e-12 else v


class CropGeometryEmbedder:
    """The default embedder (see the module docstring)."""

    name = "crop_geom"
    version = "1"
    dim = 48 + 24 + 9
    weights = (1.0, 0.7, 1.2)  # appearance, colour, geometry

    def embed(self, crop: np.ndarray, cloud: np.ndarray) -> np.ndarray:
        crop = np.asarray(crop, dtype=np.uint8)
        small = np.asarray(Image.fromarray(crop).resize((4, 4), Image.BOX), dtype=np.float32) / 255.0
        appearance = _unit((small - small.reshape(-1, 3).mean(0)).ravel())
        hist = np.concatenate([np.histogram(crop[..., c], bins=8, range=(0, 256))[0] for c in range(3)])
        colour = _unit(np.sqrt(hist / max(hist.sum(), 1)).astype(np.float32))
        geometry = _unit(self._geometry(np.asarray(cloud, dtype=np.float64)))
        w = self.weights
        out = np.concatenate([w[0] * appearance, w[1] * colour, w[2] * geometry]).astype(np.float32)
        return _unit(out).astype(np.float32)

    @staticmethod
    def _geometry(cloud: np.ndarray) -> np.ndarray:
        if len(cloud) < 3 or not np.isfinite(cloud).all() or np.ptp(cloud, axis=0).max() < 1e-6:
            return np.zeros(9, dtype=np.float32)
        centred = cloud - cloud.mean(0)
        _, _, vt = np.linalg.svd(centred, full_matrices=False)  # rows: principal axes, major first
        proj = centred @ vt.T
        extents = np.ptp(proj, axis=0)  # metres along each principal axis
        ratios = extents[1:] / max(extents[0], 1e-6)
        verticality = np.abs(vt[:, 2])  # |z| of each axis: 1 = vertical
        size = np.log1p(extents / 0.05)  # log scale: a 5 cm vs 50 cm part differ, 50 vs 55 barely
        return np.concatenate([size, ratios, verticality, [np.log1p(len(cloud) / 256)]]).astype(np.float32)


class ClipEmbedder:
    """open_clip image embeddings from a local checkpoint (optional extra ``artibench[clip]``).

    Args:
        path: a local open_clip checkpoint file.
        model: the open_clip architecture name the checkpoint belongs to.
    """

    name = "clip"
    version = "1"

    def __init__(self, path: str | Path | None = None, model: str = "ViT-B-32"):
        if path is None or not Path(path).is_file():
            raise FileNotFoundError(f"clip embedder: no local checkpoint at {path!r}; pass --embedder-path "
                                    "with an open_clip weights file (nothing is downloaded)")
        try:
            import open_clip
        except ImportError as exc:
            raise ImportError("clip embedder needs open_clip: pip install 'artibench[clip]'") from exc
        self._model, _, self._preprocess = open_clip.create_model_and_transforms(model, pretrained=str(path))
        self._model.eval()
        self.dim = int(self._model.visual.output_dim)
        self.version = f"1:{model}:{Path(path).name}"

    def embed(self, crop: np.ndarray, cloud: np.ndarray) -> np.ndarray:
        import torch

        with torch.no_grad():
            x = self._preprocess(Image.fromarray(np.asarray(crop, dtype=np.uint8))).unsqueeze(0)
            v = self._model.encode_image(x)[0].float().numpy()
        return _unit(v).astype(np.float32)


EMBEDDERS: dict[str, Callable[..., Embedder]] = {"crop_geom": CropGeometryEmbedder, "clip": ClipEmbedder}
DEFAULT_EMBEDDER = "crop_geom"


def make_embedder(name: str = DEFAULT_EMBEDDER, path: str | Path | None = None) -> Embedder:
    """Build a registered embedder; ``path`` is the local weights file of those that need one."""
    if name not in EMBEDDERS:
        raise ValueError(f"unknown embedder {name!r}; known: {sorted(EMBEDDERS)}")
    return EMBEDDERS[name](path) if name == "clip" else EMBEDDERS[name]()
