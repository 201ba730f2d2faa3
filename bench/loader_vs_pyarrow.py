"""The training loader's frames per second against a plain pyarrow read of the same parquet files.

    python bench/loader_vs_pyarrow.py --home H [--dataset quickstart/open_drawer] [--preset default]
                                      [--batch-size 64] [--num-workers 1] [--batches 20]

``pyarrow``: ``pyarrow.parquet.read_table`` of the dataset's data files, every column the loader
uses converted to numpy (a frame = a row). ``loader``: ``PolicyDataset`` (LeRobot's dataset with
the model's delta-timestamp windows, padding masks and the per-episode affordance join) read in
order, in this process, and through a ``DataLoader`` as training runs it (shuffled, batched,
``--num-workers``). A loader sample is a window of frames; it is counted as one frame, the unit a
training step consumes. Prints frames/s of each and their ratio. Run it with the machine idle.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import torch
from torch.utils.data import DataLoader

from artibench.datasets.root import DataRoot
from artibench.models.artidiffusion import make_config
from artibench.models.policy_dataset import PolicyDataset
from artibench.pipelines.train import EpochSampler

COLUMNS = ["observation.state", "action", "observation.pointcloud", "episode_index", "frame_index", "index",
           "timestamp"]


def _numpy(arr: pa.Array) -> np.ndarray:
    """A column's values as one numpy array (nested lists flattened: the bytes a loader must touch)."""
    while pa.types.is_list(arr.type) or pa.types.is_fixed_size_list(arr.type) or pa.types.is_large_list(arr.type):
        arr = arr.flatten()
    return arr.to_numpy(zero_copy_only=False)


def pyarrow_fps(dataset_dir: Path, repeats: int = 3) -> tuple[float, int]:
    files = sorted((dataset_dir / "data").rglob("*.parquet"))
    best, rows = float("inf"), 0
    for _ in range(repeats):
        t = time.perf_counter()
        rows = 0
        for f in files:
            table = pq.read_table(f, columns=[c for c in COLUMNS if c in pq.read_schema(f).names])
            for name in table.column_names:
                _numpy(table[name].combine_chunks())
            rows += table.num_rows
        best = min(best, time.perf_counter() - t)
    return rows / best, rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--home", type=Path, required=True)
    ap.add_argument("--dataset", default="quickstart/open_drawer")
    ap.add_argument("--preset", default="default")
    ap.add_argument("--batch-size", type=int, default=64)
    ap.add_argument("--num-workers", type=int, default=1)
    ap.add_argument("--batches", type=int, default=20)
    args = ap.parse_args()
    torch.set_num_threads(1)
    dataset_dir = DataRoot(args.home).dataset_path(args.dataset).resolve()
    arrow, rows = pyarrow_fps(dataset_dir)
    data = PolicyDataset(dataset_dir, args.home, make_config("artidiffusion", args.preset))
    n = min(len(data), args.batches * args.batch_size)
    data[0]  # opens the files
    t = time.perf_counter()
    for i in range(n):
        data[i]
    in_order = n / (time.perf_counter() - t)
    loader = DataLoader(data, batch_size=args.batch_size, sampler=EpochSampler(len(data), 0),
                        num_workers=args.num_workers, drop_last=True, persistent_workers=args.num_workers > 0,
                        prefetch_factor=4 if args.num_workers else None)
    it = iter(loader)
    next(it)  # worker start-up is not a per-frame cost
    t = time.perf_counter()
    got = 0
    for _ in range(args.batches - 1):
        try:
            got += len(next(it)["action"])
        except StopIteration:
            break
    batched = got / (time.perf_counter() - t)
    print(f"{args.dataset}: {rows} frames in {len(list((dataset_dir / 'data').rglob('*.parquet')))} parquet file(s)")
    print(f"pyarrow read_table + numpy      {arrow:10.0f} frames/s")
    print(f"PolicyDataset in order          {in_order:10.0f} frames/s  ({in_order / arrow:.4f} of pyarrow)")
    print(f"DataLoader, {args.num_workers} worker(s), batch {args.batch_size} {batched:8.0f} frames/s  "
          f"({batched / arrow:.4f} of pyarrow)")


if __name__ == "__main__":
    main()
