"""The training view of an ArtiBench LeRobot dataset: LeRobot's loader with its delta-timestamp windows,
joined with each episode's affordance from its MCAP sidecar.

One item (To = ``n_obs_steps``, H = ``horizon``, M stored points, L = ``traj_len``)::

    observation.state        (To, Ds)     frames t-To+1 … t (LeRobot repeats the first frame at an episode start)
    observation.pointcloud   (To, N * 6)  the first N = ``n_points`` of the M stored points, flat (with
                                          ``crop_radius``: the first N near the contact point or trajectory)
    action                   (H, Da')     actions t-To+1 … t+H-To (the last one repeats past the episode end), in
                                          the model's action space (hand space: converted once, at load)
    action_is_pad            (H,) bool    True where LeRobot padded past the episode's ends
    episode_index            ()           the LeRobot episode index
    affordance.contact_point (3,)         artidiffusion only: the demonstration's own contact point
    affordance.trajectory    (L, 3)       artidiffusion only: its post-contact trajectory, arc-length resampled

The affordance's single source of truth is the sidecar's ``/affordance`` message (the memory bank
copies it; it is read here once per episode, not per frame).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from lerobot.datasets.lerobot_dataset import LeRobotDataset, LeRobotDatasetMetadata
from torch.utils.data import Dataset

from artibench.datasets import features as F
from artibench.datasets.lerobot_io import quiet_libav
from artibench.datasets.root import read_manifest
from artibench.datasets.sidecar import read_affordance
from artibench.models.artidiffusion.configuration import ArtiDiffusionConfig, Normalization
from artibench.models.artidiffusion.processor import affordance_arrays, crop_centers, crop_points
from artibench.models.relative_actions import relative_range, to_relative
from artibench.models.tcp_actions import joint_to_tcp

# the streams a policy reads; LeRobot also returns index/timestamp/task bookkeeping we drop
POLICY_KEYS = (F.OBS_STATE, F.OBS_POINTCLOUD, F.ACTION, "action_is_pad", "episode_index")


class _FramesOnly(LeRobotDataset):
    """LeRobot's dataset, its windows and padding unchanged, with input-speed changes:

    * no video decoding: ArtiDiffusion reads no camera, and decoding two video frames per sample
      would cost more than the model step it feeds;
    * Arrow → torch through ``datasets``' own torch formatter instead of LeRobot's per-row
      ``torch.tensor(python list)`` transform: a 1024-point cloud is 6144 floats per frame, and the
      list path was measured at ~22 ms per sample (the loader, not the model, bounded training);
    * the windowed streams (state, cloud, action) are read from zero-copy numpy views of the
      memory-mapped Arrow columns, and the row read that precedes the windows skips them: each
      ``hf_dataset[key]`` builds a ``datasets`` column object (a deep copy of the features), which
      was 2.5 of the 3.8 ms per sample once the model got faster (bench/train_throughput.py).
    """

    def load_hf_dataset(self):
        hf = super().load_hf_dataset()
        hf.reset_format()
        windowed = set(self.delta_timestamps or ())
        hf.set_format("torch", columns=[c for c in hf.column_names if c not in windowed])
        self._views = {key: _ColumnViews(hf, key) for key in windowed}
        return hf

    def _query_hf_dataset(self, query_indices: dict[str, list[int]]) -> dict:
        rel = self._absolute_to_relative_idx
        return {key: torch.from_numpy(self._views[key].rows(q if rel is None else [rel[i] for i in q]))
                for key, q in query_indices.items() if key not in self.meta.video_keys}

    def _query_videos(self, query_timestamps, ep_idx):  # noqa: D401 - LeRobot's hook
        return {}


class _ColumnViews:
    """Rows of one fixed-size-list float column as numpy, without copying the memory-mapped table.

    ``rows(r)`` → (len(r), width) float32 for logical rows ``r`` of the ``datasets.Dataset``.

    Pickled (a DataLoader worker under the ``spawn`` start method, macOS' and Windows' default), a
    view of the stored column travels as its ``datasets.Dataset``, which pickles its memory-mapped
    table by file path, and is rebuilt on arrival: pickling the arrays would copy the column (413 MB
    of clouds for ArtiBench-S's training split, measured). A replaced column travels as its rows.
    """

    def __init__(self, hf, key: str):
        self._hf, self._key, self._replaced = hf, key, False
        if hf._indices is not None:  # a filtered view: map logical rows to the table's rows
            self._index = np.asarray(hf._indices.column(0).to_numpy())
        else:
            self._index = None
        column = hf.data.column(key)
        self.chunks = [c.flatten().to_numpy(zero_copy_only=False).reshape(len(c), -1) for c in column.chunks
                       if len(c)]
        self.starts = np.cumsum([0] + [len(c) for c in self.chunks])

    def table(self) -> np.ndarray:
        """Every row of the table, in table order, (rows, width) (a copy)."""
        return np.concatenate(self.chunks)

    def replace(self, table_rows: np.ndarray) -> None:
        """Serve ``table_rows`` (one row per row of the table, in table order) instead of the column."""
        if len(table_rows) != self.starts[-1]:
            raise ValueError(f"a replacement column needs {self.starts[-1]} rows, got {len(table_rows)}")
        self.chunks = [table_rows[a:b] for a, b in zip(self.starts[:-1], self.starts[1:], strict=True)]
        self._replaced = True

    def __getstate__(self) -> dict:
        if self._replaced:
            return self.__dict__
        return {"_hf": self._hf, "_key": self._key}

    def __setstate__(self, state: dict) -> None:
        if "chunks" in state:
            self.__dict__.update(state)
        else:
            self.__init__(state["_hf"], state["_key"])

    def rows(self, rows: list[int]) -> np.ndarray:
        r = np.asarray(rows, dtype=np.int64)
        if self._index is not None:
            r = self._index[r]
        which = np.searchsorted(self.starts, r, side="right") - 1
        return np.stack([self.chunks[c][i - self.starts[c]] for c, i in zip(which, r, strict=True)])


def delta_timestamps(config: ArtiDiffusionConfig, fps: int) -> dict[str, list[float]]:
    """LeRobot's ``delta_timestamps`` for the observation and action windows of ``config``."""
    obs = [i / fps for i in range(1 - config.n_obs_steps, 1)]
    act = [i / fps for i in range(1 - config.n_obs_steps, config.horizon - config.n_obs_steps + 1)]
    return {F.OBS_STATE: obs, F.OBS_POINTCLOUD: obs, F.ACTION: act}


class PolicyDataset(Dataset):
    """Training samples for ArtiDiffusion / DP from a committed ArtiBench dataset.

    Args:
        dataset_dir: the dataset folder (``<data root>/datasets/<suite>/<split>``).
        data_root: the data root its sidecar paths are relative to.
        config: the model config (windows, trajectory length, whether the affordance is needed).
    Raises:
        FileNotFoundError: the folder holds no committed ArtiBench dataset.
        ValueError: it holds no successful episode, or a sidecar lacks the affordance (named).
    """

    def __init__(self, dataset_dir: Path, data_root: Path, config: ArtiDiffusionConfig):
        dataset_dir, data_root = Path(dataset_dir), Path(data_root)
        records = read_manifest(dataset_dir)
        if not records:
            raise FileNotFoundError(f"{dataset_dir} holds no committed ArtiBench dataset (no episode manifest)")
        kept = [r for r in records if r.episode_index is not None and r.success]
        if not kept:
            raise ValueError(f"{dataset_dir}: none of its {len(records)} episodes is a kept success to train on")
        self.config, self.records = config, kept
        self.affordance: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        if config.use_affordance:
            for r in kept:
                try:
                    self.affordance[r.episode_index] = affordance_arrays(
                        read_affordance(data_root / r.sidecar_path), config.traj_len)
                except ValueError as exc:
                    raise ValueError(f"episode {r.uid}: {exc}") from exc
        quiet_libav()
        # the frame rate fixes the delta_timestamps windows: read it from the metadata alone
        self.fps = int(LeRobotDatasetMetadata(f"artibench/{dataset_dir.name}", root=dataset_dir).fps)
        self.lerobot = _FramesOnly(f"artibench/{dataset_dir.name}", root=dataset_dir,
                                   episodes=sorted(r.episode_index for r in kept),
                                   delta_timestamps=delta_timestamps(config, self.fps))
        self.features = self.lerobot.meta.features
        for key, want in ((F.OBS_STATE, config.state_dim), (F.ACTION, config.action_dim)):
            have = self.features[key]["shape"][0]
            if have != want:
                raise ValueError(f"{dataset_dir}: {key} has {have} dims; the model config expects {want}")
        self.cloud_points = points = F.pointcloud_shape(self.features[F.OBS_POINTCLOUD])[0]
        if points < config.n_points:
            raise ValueError(f"{dataset_dir}: clouds hold {points} points; the model config asks n_points="
                             f"{config.n_points}")
        self._action_range: tuple[np.ndarray, np.ndarray] | None = None
        if config.action_space == "tcp":
            self._to_hand_space()
        elif config.action_space == "delta":
            state, action, episode, kept_rows = self._table()
            self._action_range = relative_range(state, action, episode, kept_rows, config.n_obs_steps,
                                                config.horizon)

    def _table(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Every table row's state, action and episode index, and whether its episode is trained on."""
        views = self.lerobot._views
        episode = np.asarray(self.lerobot.hf_dataset.data.column("episode_index").to_numpy())
        kept = np.isin(episode, [r.episode_index for r in self.records])
        return views[F.OBS_STATE].table(), views[F.ACTION].table(), episode, kept

    def _to_hand_space(self) -> None:
        """Replace the action column the windows read by its hand-space conversion (every table row at
        once, so a window reads converted rows exactly as it read stored ones, padding included)."""
        state, action, episode, kept = self._table()
        contact = np.zeros((len(episode), 3))
        for ep, (point, _traj) in self.affordance.items():  # dp (no affordance): world-frame positions
            contact[episode == ep] = point
        hand = joint_to_tcp(state, action, contact)
        self._action_range = hand[kept].min(axis=0), hand[kept].max(axis=0)
        self.lerobot._views[F.ACTION].replace(hand)

    @property
    def num_episodes(self) -> int:
        return len(self.records)

    def __len__(self) -> int:
        return len(self.lerobot)

    def sample_variations(self) -> list[str]:
        """The variation id of every sample's episode, in sample order (what ``--oversample`` matches)."""
        hf = self.lerobot.hf_dataset
        episode = np.asarray(hf.data.column("episode_index").to_numpy())
        if hf._indices is not None:  # a filtered view: its logical rows are these table rows
            episode = episode[np.asarray(hf._indices.column(0).to_numpy())]
        by_episode = {r.episode_index: r.variation for r in self.records}
        return [by_episode[int(e)] for e in episode]

    def __getitem__(self, idx: int) -> dict[str, torch.Tensor]:
        item = self.lerobot[idx]
        out = {k: item[k] for k in POLICY_KEYS}
        if self.config.action_space == "delta":  # offsets from the window's current joints
            out[F.ACTION] = torch.from_numpy(to_relative(out[F.ACTION].numpy(), out[F.OBS_STATE][-1].numpy()))
        # only the N points the model reads (clouds are stored farthest-point ordered, M * 6 flat):
        # shipping all M points to the training process would cost M / n_points times the copy
        cloud = out[F.OBS_POINTCLOUD]
        if self.config.use_affordance:
            contact, traj = self.affordance[int(item["episode_index"])]
            out[F.AFFORDANCE_CONTACT] = torch.from_numpy(contact)
            out[F.AFFORDANCE_TRAJECTORY] = torch.from_numpy(traj)
        if self.config.crop_radius > 0:  # around the part's path, as the model crops it
            centers = crop_centers(out[F.AFFORDANCE_CONTACT], out[F.AFFORDANCE_TRAJECTORY])
            out[F.OBS_POINTCLOUD] = crop_points(cloud, centers.expand(cloud.shape[0], -1, 3),
                                                self.config.crop_radius, self.config.n_points).flatten(-2)
        else:
            out[F.OBS_POINTCLOUD] = cloud[..., : self.config.n_points * 6]
        return out

    def normalization(self) -> Normalization:
        """Min/max of state and action over the dataset (LeRobot's stored statistics; hand-space actions:
        over the converted rows of the episodes trained on; relative actions: over every window's)."""
        stats = self.lerobot.meta.stats

        def vals(key: str, which: str) -> list[float]:
            return [float(v) for v in np.asarray(stats[key][which], dtype=np.float64).ravel()]

        if self._action_range is None:
            act_lo, act_hi = vals(F.ACTION, "min"), vals(F.ACTION, "max")
        else:
            act_lo, act_hi = ([float(v) for v in a] for a in self._action_range)
        return Normalization(vals(F.OBS_STATE, "min"), vals(F.OBS_STATE, "max"), act_lo, act_hi)


class SampleCache:
    """Every sample of a ``PolicyDataset``, read once through it and held as stacked tensors.

    ``batch(indices)`` → the dict a ``DataLoader`` with the default collate would give for those
    indices (each key (B, *item shape), the same dtypes and values), by one gather per key;
    ``batches(order, B)`` → the batches of a ``DataLoader`` over that sample order with ``drop_last``.

    Why: a DataLoader worker reads about a millisecond per sample, and on a 2-core machine that
    worker takes its share of the cores from the model step; read once, the same windows cost the
    training loop almost nothing per batch. ``nbytes`` is about 7 kB a sample at the default model
    (ArtiBench-S's 16.7 k-sample training split: about 120 MB).
    """

    def __init__(self, data: Dataset, progress: bool = False):
        from tqdm.auto import tqdm

        n = len(data)
        if n == 0:
            raise ValueError("SampleCache: the dataset holds no sample")
        first = data[0]
        self.tensors = {k: torch.empty((n, *v.shape), dtype=v.dtype) for k, v in first.items()}
        for i in tqdm(range(n), desc="cache samples", unit="sample", disable=not progress, mininterval=2.0):
            item = first if i == 0 else data[i]
            for k, v in item.items():
                self.tensors[k][i] = v

    def __len__(self) -> int:
        return len(next(iter(self.tensors.values())))

    @property
    def nbytes(self) -> int:
        return sum(t.numel() * t.element_size() for t in self.tensors.values())

    def batch(self, indices) -> dict[str, torch.Tensor]:
        idx = torch.as_tensor(np.asarray(indices, dtype=np.int64))
        return {k: t.index_select(0, idx) for k, t in self.tensors.items()}

    def batches(self, order, batch_size: int):
        """The batches a ``DataLoader`` over the sample order ``order`` (an iterable of indices, e.g. a
        sampler) with ``drop_last`` gives, one ``batch`` each."""
        it = iter(order)
        while len(chunk := [i for _, i in zip(range(batch_size), it, strict=False)]) == batch_size:
            yield self.batch(chunk)
