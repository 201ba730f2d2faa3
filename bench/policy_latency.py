"""Action-chunk latency of ArtiDiffusion on one CPU core: DDIM-10 vs DDPM-100.

    python bench/policy_latency.py [--preset default] [--policy artidiffusion] [--repeats 20] [--checkpoint RUN]

Times ``predict_action`` (encoders once + the denoising loop) on a 1024-point cloud with
``torch.set_num_threads(1)``. Without ``--checkpoint`` the weights are freshly initialised: latency
does not depend on their values. Prints median and p95 per sampler and the DDPM/DDIM ratio.
Goals (issue 5): DDIM-10 ≤ 50 ms for the default model; DDPM-100 / DDIM-10 ≥ 8×.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from artibench.datasets import features as F
from artibench.models.artidiffusion import Normalization, make_config
from artibench.models.artidiffusion.modeling import ArtiDiffusionPolicy
from artibench.models.checkpoint import load_policy


def time_chunks(policy, obs: dict, sampler: str, steps: int, repeats: int) -> list[float]:
    policy.predict_action(obs, sampler, steps)  # warm-up: first-call allocations
    out = []
    for i in range(repeats):
        policy.reset()
        t = time.perf_counter()
        policy.predict_action(obs, sampler, steps, seed=i)
        out.append((time.perf_counter() - t) * 1000)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--preset", default="default")
    ap.add_argument("--policy", default="artidiffusion")
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--repeats", type=int, default=20)
    args = ap.parse_args()
    torch.set_num_threads(1)
    if args.checkpoint:
        policy = load_policy(args.checkpoint)
    else:
        cfg = make_config(args.policy, args.preset)
        policy = ArtiDiffusionPolicy(cfg, Normalization([-1.0] * 16, [1.0] * 16, [-1.0] * 8, [1.0] * 8)).eval()
    cfg = policy.config
    rng = np.random.default_rng(0)
    obs = {F.OBS_STATE: rng.uniform(-1, 1, 16).astype(np.float32),
           F.OBS_POINTCLOUD: rng.uniform(0, 1, (1024, 6)).astype(np.float32),
           "affordance": {"contact_point": [0.5, 0.0, 0.4], "trajectory": [[0.5, 0.0, 0.4], [0.3, 0.0, 0.4]]}}
    params = sum(p.numel() for p in policy.parameters()) / 1e6
    print(f"{cfg.policy_name} ({args.checkpoint or args.preset}): {params:.2f} M parameters, horizon {cfg.horizon}, "
          f"{cfg.n_points} points, 1 thread")
    res = {}
    for sampler, steps in (("ddim", 10), ("ddpm", 100)):
        reps = args.repeats if sampler == "ddim" else max(3, args.repeats // 4)
        ms = time_chunks(policy, obs, sampler, steps, reps)
        res[sampler] = float(np.median(ms))
        print(f"  {sampler.upper()}-{steps:<4d} median {np.median(ms):7.1f} ms   p95 {np.percentile(ms, 95):7.1f} ms"
              f"   ({reps} chunks)")
    ratio = res["ddpm"] / res["ddim"]
    ddim_ok, ratio_ok = res["ddim"] <= 50, ratio >= 8
    print(f"  DDPM-100 / DDIM-10 = {ratio:.1f}x   goals: DDIM-10 <= 50 ms ({'met' if ddim_ok else 'NOT met'}),"
          f" ratio >= 8x ({'met' if ratio_ok else 'NOT met'})")


if __name__ == "__main__":
    main()
