"""Training throughput and input stall of ArtiDiffusion on a stored dataset.

    python bench/train_throughput.py --home H [--dataset quickstart/open_drawer] [--preset default]
                                     [--batch-size 48 128] [--steps 20] [--num-workers 1] [--threads 1]
                                     [--set n_points=256 pointnet_dims=64,128] [--cache-samples]

Measures the optimisation step (forward, backward, AdamW) two ways over the same number of steps:
with batches from the real loader (LeRobot's dataset + delta windows + the affordance join, in a
DataLoader; with ``--cache-samples``, gathered from the in-memory ``SampleCache`` that ``artibench
train`` uses by default) and with one cached batch reused. Prints samples/s for both and the input
stall (real ÷ cached step time; goal ≤ 1.1). Use ``--threads 2`` for what training does on 2 cores.
Several ``--batch-size`` values measure each in turn (a fresh model and optimizer each, the same
loader). On 2 cores a step's cost grows far less than its batch, though a larger batch in the same
time did not open more parts (docs/BENCHMARKS.md, "Bigger batches").
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import torch
from torch.utils.data import DataLoader

from artibench.datasets.root import DataRoot
from artibench.models.artidiffusion import make_config
from artibench.models.artidiffusion.modeling import ArtiDiffusionPolicy
from artibench.models.policy_dataset import PolicyDataset, SampleCache
from artibench.pipelines.train import EpochSampler, make_optimizer


def steps_time(policy, opt, batches, steps: int) -> float:
    start = time.perf_counter()
    for i in range(steps):
        batch = next(batches)
        loss = policy.compute_loss(batch, generator=torch.Generator().manual_seed(i))
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
    return (time.perf_counter() - start) / steps


def parse_overrides(items: list[str]) -> dict:
    """``field=value`` strings → model-config overrides (a comma makes a tuple of ints)."""
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep:
            raise SystemExit(f"--set {item!r}: expected FIELD=VALUE")
        out[key] = tuple(int(v) for v in value.split(",")) if "," in value else int(value)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--home", type=Path, required=True)
    ap.add_argument("--dataset", default="quickstart/open_drawer")
    ap.add_argument("--preset", default="default")
    ap.add_argument("--policy", default="artidiffusion")
    ap.add_argument("--batch-size", type=int, nargs="+", default=[64], help="one or more batch sizes")
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--num-workers", type=int, default=1)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--cache-samples", action="store_true",
                    help="batches from the in-memory sample cache (the training default) instead of a DataLoader")
    ap.add_argument("--set", nargs="*", default=[], metavar="FIELD=VALUE",
                    help="model overrides, e.g. n_points=256 pointnet_dims=64,128")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    cfg = make_config(args.policy, args.preset, **parse_overrides(args.set))
    root = DataRoot(args.home)
    data = PolicyDataset(root.dataset_path(args.dataset), args.home, cfg)
    if args.cache_samples:
        t0 = time.perf_counter()
        cache = SampleCache(data, progress=True)
        print(f"sample cache: {len(cache)} samples, {cache.nbytes / 1e6:.0f} MB, read in "
              f"{time.perf_counter() - t0:.1f} s")
    for b in args.batch_size:
        if args.cache_samples:
            real = cache.batches(EpochSampler(len(data), 0), b)
        else:
            real = iter(DataLoader(data, batch_size=b, sampler=EpochSampler(len(data), 0),
                                   num_workers=args.num_workers, drop_last=True,
                                   persistent_workers=args.num_workers > 0,
                                   prefetch_factor=4 if args.num_workers else None))
        measure(cfg, data, real, b, args)


def measure(cfg, data: PolicyDataset, real, b: int, args: argparse.Namespace) -> None:
    """Step time with one cached batch and with ``real``'s batches, for batch size ``b``."""
    torch.manual_seed(0)
    policy = ArtiDiffusionPolicy(cfg, data.normalization())
    opt = make_optimizer(policy, lr=1e-4, weight_decay=1e-6)  # what `artibench train` steps with
    cached_batch = next(real)
    t0 = time.perf_counter()
    for _ in range(3):
        next(real)
    load_ms = (time.perf_counter() - t0) / 3 * 1000
    steps_time(policy, opt, iter(lambda: cached_batch, None), 3)  # warm-up
    cached = steps_time(policy, opt, iter(lambda: cached_batch, None), args.steps)
    loaded = steps_time(policy, opt, real, args.steps)
    print(f"{cfg.policy_name} {args.preset} on {args.dataset}: {len(data)} samples, batch {b}, "
          f"{'sample cache' if args.cache_samples else f'{args.num_workers} loader worker(s)'}, "
          f"{args.threads} training thread(s)")
    print(f"  loader alone (first batches)  {load_ms:8.1f} ms per batch")
    print(f"  step, cached batch            {cached * 1000:8.1f} ms   {b / cached:7.1f} samples/s")
    print(f"  step, real loader             {loaded * 1000:8.1f} ms   {b / loaded:7.1f} samples/s")
    stall = loaded / cached
    print(f"  input stall = {stall:.2f}   goal <= 1.1 ({'met' if stall <= 1.1 else 'NOT met'})", flush=True)


if __name__ == "__main__":
    main()
