"""LeRobot's per-episode feature statistics, with its quantile estimator vectorised.

LeRobot computes an episode's statistics (``lerobot.datasets.compute_stats.compute_episode_stats``)
inside ``LeRobotDataset.save_episode``. Per column (a vector's entry, an image's channel) it fills a
5 000-bin histogram with ``np.histogram`` and reads each quantile with its own cumulative sum, in a
Python loop. A fused point cloud is a 6 144-column feature (1 024 points × xyz rgb) and each camera
gives ~1.6 M pixel values per channel, so that cost ~1.7 s per episode, an eighth of generating a
split (``bench/generation_profile.py``).

``episode_stats`` gives the same dictionary, to the bit (``tests/datasets/test_episode_stats.py``
compares the two on recorded episodes, their camera frames and synthetic edge cases). Float columns
of a 2-D feature go through ``vector_stats`` and image/video features (sampled and loaded by
LeRobot's ``sample_images``) through ``image_stats``; both run LeRobot's estimator (the same bin
edges, the same half-open bins, the same interpolation inside a bin, in the same float widths) on
every column at once, from the sorted values or from per-value counts, without building the
histograms. Everything else (strings, 1-D and non-float features, episodes of one frame) goes to
LeRobot's function unchanged. Hand-written because no library exposes LeRobot's histogram
quantiles in vectorised form; ``install`` swaps it in where ``save_episode`` looks the function up.
"""

from __future__ import annotations

import math

import numpy as np

#: LeRobot's ``RunningQuantileStats`` defaults, which ``get_feature_stats`` uses
N_BINS = 5000
EDGE_PAD = 1e-10


class _Edges:
    """Bin edges of D columns, any edge computed on demand exactly as LeRobot's per-column
    ``np.linspace(lo - pad, hi + pad, N_BINS + 1)`` computes it (same float width, same operations:
    ``j * step + start``, or ``j / n * delta + start`` on a column whose step rounds to zero, and the
    last edge set to ``stop``), without building the (D, 5001) table."""

    def __init__(self, lo: np.ndarray, hi: np.ndarray, n: int):
        self.n = n
        self.start = (lo - EDGE_PAD)[:, None]  # float32 - Python float stays float32, as in LeRobot
        self.stop = (hi + EDGE_PAD)[:, None]
        self.delta = self.stop - self.start
        self.step = self.delta / n
        self.flat = self.step == 0

    def __call__(self, j: np.ndarray) -> np.ndarray:
        jf = j.astype(self.start.dtype)
        e = np.where(self.flat, (jf / self.n) * self.delta, jf * self.step) + self.start
        return np.where(j == self.n, self.stop, e)


def _bin_index(x: np.ndarray, edges: _Edges) -> np.ndarray:
    """(D, T) bin of every value of ``x`` (D, T): the k with edges[k] <= v < edges[k + 1], the last
    bin also holding v == edges[-1] (``np.histogram``'s bins). A uniform guess, then corrected by
    comparing with the actual edges until no value moves."""
    n = edges.n
    with np.errstate(divide="ignore", invalid="ignore"):
        guess = np.floor((x - edges.start).astype(np.float64) / edges.delta.astype(np.float64) * n)
    k = np.clip(np.nan_to_num(guess, nan=n - 1, posinf=n - 1, neginf=0), 0, n - 1).astype(np.int64)
    while True:
        down = (x < edges(k)) & (k > 0)  # a value outside the edges (a zero count) stays clipped
        up = (x >= edges(k + 1)) & (k < n - 1)
        if not (down.any() or up.any()):
            return k
        k = k - down + up


def _quantile(bins: np.ndarray, counts: np.ndarray, total: int, edges: _Edges, q: float) -> np.ndarray:
    """LeRobot's ``_compute_single_quantile`` of every row, from the rows' values in ascending
    order given as their bins (D, V) and how many times each occurs (D, V); ``total`` values a row.

    LeRobot takes the first bin whose cumulative count reaches ``target = q * total``; with integer
    counts that is the bin of the ``ceil(target)``-th smallest value, and the counts before and in
    that bin are sums of the counts against it, so the 5 000-bin histogram is never built. (Its
    "past the last bin" and "empty bin" branches cannot occur: the found bin holds that value.)"""
    target = q * total
    m = math.ceil(target)
    if m >= 1:
        first = (np.cumsum(counts, axis=1) < m).sum(axis=1)  # the first value with that many at or below
        idx = bins[np.arange(len(bins)), first]
    else:
        idx = np.zeros(len(bins), dtype=np.int64)
    inner = idx > 0
    before = (counts * (bins < idx[:, None])).sum(axis=1).astype(np.float64)
    in_bin = (counts * (bins == idx[:, None])).sum(axis=1).astype(np.float64)
    lo = edges(idx[:, None])[:, 0]
    if not inner.any():  # LeRobot builds the row from edge scalars only (float32 for float32 data)
        return lo
    step = edges(idx[:, None] + 1)[:, 0] - lo  # in the edges' width, as LeRobot's
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = (target - before) / in_bin
    return np.where(inner, lo + frac * step, lo)


def _default(quantiles):
    from lerobot.datasets.compute_stats import DEFAULT_QUANTILES

    return DEFAULT_QUANTILES if quantiles is None else quantiles


def vector_stats(array: np.ndarray, quantiles=None) -> dict[str, np.ndarray]:
    """``get_feature_stats(array, axis=0, keepdims=False)`` of LeRobot for a float (T, D) array, T >= 2.

    Returns min, max, mean, std (D,), count (1,) and one (D,) row per quantile (``q01`` … ``q99``)."""
    if array.ndim != 2 or array.shape[0] < 2 or not np.issubdtype(array.dtype, np.floating):
        raise ValueError(f"vector_stats: a float (T >= 2, D) array is needed, got {array.dtype} {array.shape}")
    mean, mean_sq = np.mean(array, axis=0), np.mean(array**2, axis=0)
    lo, hi = np.min(array, axis=0), np.max(array, axis=0)
    stats = {"min": lo.copy(), "max": hi.copy(), "mean": mean,
             "std": np.sqrt(np.maximum(0, mean_sq - mean**2)), "count": np.array([array.shape[0]])}
    edges = _Edges(lo, hi, N_BINS)
    bins = _bin_index(np.sort(array.T, axis=1), edges)
    ones = np.ones_like(bins)
    for q in _default(quantiles):
        stats[f"q{int(q * 100):02d}"] = _quantile(bins, ones, array.shape[0], edges, q)
    return stats


def image_stats(images: np.ndarray, quantiles=None) -> dict[str, np.ndarray]:
    """LeRobot's statistics of an image or video feature from its sampled uint8 (N, C, H, W) frames:
    per channel, over every pixel, divided by 255, each (C, 1, 1); count (1,) = N.

    LeRobot's estimator on 256 possible values: one count per value and channel, from which the sums,
    the extremes and the quantiles follow. LeRobot squares the pixels in uint8 (so they wrap
    modulo 256) before averaging; that is kept, the result has to be the same."""
    if images.ndim != 4 or images.dtype != np.uint8:
        raise ValueError(f"image_stats: uint8 (N, C, H, W) frames are needed, got {images.dtype} {images.shape}")
    n, c = images.shape[:2]
    flat = images.transpose(1, 0, 2, 3).reshape(c, -1)
    total = flat.shape[1]
    counts = np.stack([np.bincount(row, minlength=256) for row in flat])  # (C, 256)
    values = np.arange(256, dtype=np.int64)
    present = counts > 0
    lo = np.argmax(present, axis=1).astype(np.uint8)
    hi = (255 - np.argmax(present[:, ::-1], axis=1)).astype(np.uint8)
    mean = (counts @ values) / total  # exact integer sums, as numpy's float64 sums of them
    mean_sq = (counts @ ((values * values) & 255)) / total
    stats = {"min": lo, "max": hi, "mean": mean, "std": np.sqrt(np.maximum(0, mean_sq - mean**2))}
    edges = _Edges(lo, hi, N_BINS)
    bins = _bin_index(np.broadcast_to(values.astype(np.float64), (c, 256)), edges)
    for q in _default(quantiles):
        stats[f"q{int(q * 100):02d}"] = _quantile(bins, counts, total, edges, q)
    out = {k: (v / 255.0).reshape(c, 1, 1) for k, v in stats.items()}
    return {"min": out["min"], "max": out["max"], "mean": out["mean"], "std": out["std"],
            "count": np.array([n]), **{k: v for k, v in out.items() if k.startswith("q")}}


def _vectorised(value, feature: dict) -> bool:
    return (feature["dtype"] not in ("image", "video", "string") and isinstance(value, np.ndarray)
            and value.ndim == 2 and value.shape[0] >= 2 and np.issubdtype(value.dtype, np.floating))


def episode_stats(episode_data: dict, features: dict, quantile_list=None) -> dict:
    """``compute_episode_stats(episode_data, features, quantile_list)`` of LeRobot, the same result.

    Image and video features are sampled and loaded by LeRobot's own ``sample_images``."""
    from lerobot.datasets.compute_stats import compute_episode_stats, sample_images

    fast = {k for k, v in episode_data.items() if _vectorised(v, features[k])}
    pictures = {k for k in episode_data if features[k]["dtype"] in ("image", "video")}
    rest = {k: v for k, v in episode_data.items() if k not in fast | pictures}
    stats = compute_episode_stats(rest, features, quantile_list)
    stats.update({k: vector_stats(episode_data[k], quantile_list) for k in fast})
    stats.update({k: image_stats(sample_images(episode_data[k]), quantile_list) for k in pictures})
    return {k: stats[k] for k in episode_data if k in stats}  # LeRobot's key order


def install() -> None:
    """Make ``LeRobotDataset.save_episode`` use ``episode_stats`` (idempotent; results unchanged)."""
    import lerobot.datasets.lerobot_dataset as lds

    lds.compute_episode_stats = _call


def _call(episode_data: dict, features: dict, quantile_list=None) -> dict:
    # looked up at call time, so that a profiler wrapping ``episode_stats`` sees every call
    return episode_stats(episode_data, features, quantile_list)
