"""A trained policy closed-loop on the scenes of its own training demos (their seeds).

    python bench/policy_demo_seeds.py --home H --checkpoint RUN [--dataset artibench-s/train]
                                      [--suite artibench-s] [--episodes 2] [--max-steps 200] [--only PATTERN ...]
                                      [--sampler ddim|ddpm] [--num-steps K] [--n-action-steps N]

``bench/policy_fit.py`` asks whether the policy reproduces its training frames open loop; this asks
whether it succeeds closed loop on the very scenes it was trained on: the first ``--episodes`` demos
(by seed) of every training variation, rebuilt from their seeds, with the oracle affordance (the
scripted expert's plan for that scene, as in training). A policy that fails here fails from fit,
not from generalisation. Printed per episode: success or failure reason, and the hand's closest
approach to the contact point (m). Nothing is stored.
"""

from __future__ import annotations

import argparse
import dataclasses
import fnmatch
from pathlib import Path

import numpy as np
import torch

from artibench.agent.controllers import PolicyController, oracle_affordance
from artibench.datasets import features as F
from artibench.datasets.store import DataRoot
from artibench.datasets.suite import load_suite
from artibench.envs.factory import make_env
from artibench.envs.recorder import RecorderConfig, record_episode
from artibench.envs.suite_envs import task_spec_for
from artibench.models.artidiffusion.modeling import TCP_XYZ
from artibench.models.checkpoint import load_policy, read_checkpoint_config, resolve_checkpoint


def demos_by_variation(root: DataRoot, dataset: str, per: int, only: list[str]) -> dict[str, list]:
    """variation → its first ``per`` stored demos (EpisodeRecords, by seed)."""
    with root.catalog(read_only=True) as cat:
        records = [r for r in cat.episodes(dataset) if r.episode_index is not None and r.success]
    out: dict[str, list] = {}
    for r in sorted(records, key=lambda r: (r.variation, r.seed)):
        if only and not any(fnmatch.fnmatch(r.variation, p) for p in only):
            continue
        if len(out.setdefault(r.variation, [])) < per:
            out[r.variation].append(r)
    return out


class MeasuredController(PolicyController):
    """A ``PolicyController`` that also keeps the scene's oracle contact point, whether or not the
    policy is given it (``dp`` is not), so the closest approach is measured for every policy."""

    def __init__(self, *args, oracle, **kwargs):
        super().__init__(*args, **kwargs)
        self.oracle, self.contact = oracle, None

    def reset(self, env) -> None:
        super().reset(env)
        given = self.affordance
        self.contact = np.asarray((given if given is not None else self.oracle(env))["contact_point"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--home", type=Path, required=True)
    ap.add_argument("--checkpoint", type=Path, required=True)
    ap.add_argument("--dataset", default="artibench-s/train")
    ap.add_argument("--suite", default="artibench-s")
    ap.add_argument("--episodes", type=int, default=2, help="demos per variation")
    ap.add_argument("--max-steps", type=int, default=200)
    ap.add_argument("--only", nargs="*", default=[], help="variation patterns (fnmatch)")
    ap.add_argument("--sampler", default="ddim", choices=["ddim", "ddpm"])
    ap.add_argument("--num-steps", type=int, default=None, help="denoising steps (default: the model's)")
    ap.add_argument("--n-action-steps", type=int, default=None,
                    help="actions executed per chunk (default: the model's); an inference-time choice")
    args = ap.parse_args()

    torch.set_num_threads(1)
    root = DataRoot(args.home)
    policy = load_policy(resolve_checkpoint(args.checkpoint))
    if args.n_action_steps is not None:  # validated by the config's own checks
        policy.config = dataclasses.replace(policy.config, n_action_steps=args.n_action_steps)
    demos = demos_by_variation(root, args.dataset, args.episodes, args.only)
    suite = load_suite(args.suite)
    recorder = RecorderConfig(n_points=int(read_checkpoint_config(resolve_checkpoint(args.checkpoint))["meta"]
                                           .get("cloud_points", 1024)))
    print(f"checkpoint {args.checkpoint}; dataset {args.dataset}; {sum(map(len, demos.values()))} demo seeds")
    wins = total = 0
    for variation, records in demos.items():
        spec = task_spec_for(suite, suite.variations[variation])
        env = make_env(spec)
        oracle = oracle_affordance(spec)
        controller = MeasuredController(policy, oracle if policy.config.use_affordance else None, recorder,
                                        args.max_steps, sampler=args.sampler, num_steps=args.num_steps,
                                        oracle=oracle)
        for r in records:
            ep = record_episode(env, controller, r.seed, spec.variation, spec.level, recorder)
            approach = (np.linalg.norm(np.asarray(ep.frames[F.OBS_STATE])[:, TCP_XYZ] - controller.contact,
                                       axis=1).min() if controller.contact is not None and ep.num_frames
                        else float("nan"))
            wins, total = wins + bool(ep.success), total + 1
            print(f"{variation:34s} {r.seed:>10d}  {'success' if ep.success else ep.failure_reason:24s} "
                  f"frames {ep.num_frames:3d}  closest approach {approach:.3f} m", flush=True)
        env.close()
    print(f"closed loop on the demos' own seeds: {wins}/{total}")


if __name__ == "__main__":
    main()
