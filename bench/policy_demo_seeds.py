"""A trained policy closed-loop on the scenes of its own training demos (their seeds), or on unseen seeds of them.

    python bench/policy_demo_seeds.py --home H --checkpoint RUN [--dataset artibench-s/train]
                                      [--suite artibench-s] [--episodes 2] [--max-steps 200] [--only PATTERN ...]
                                      [--sampler ddim|ddpm] [--num-steps K] [--n-action-steps N]
                                      [--held-out [--split-seed 0]] [--lead-gain G]

``bench/policy_fit.py`` asks whether the policy reproduces its training frames open loop; this asks
whether it succeeds closed loop on the very scenes it was trained on: the first ``--episodes`` demos
(by seed) of every training variation, rebuilt from their seeds, with the oracle affordance (the
scripted expert's plan for that scene, as in training). A policy that fails here fails from fit,
not from generalisation. Printed per episode: success or failure reason, and the hand's closest
approach to the contact point (m). Nothing is stored.

``--held-out`` asks the issue's own question instead: success on held-out seeds of the training
variations. A split drawn with ``n`` episodes per variation holds the first ``n`` draws of the
standard 50-episode manifest (``artibench.datasets.splits``); the scenes run are the lowest
``--episodes`` seeds of that standard draw that the dataset does not store, for every variation, so
they come from the training distribution (the same placement ranges, no distractors) and no demo
was recorded on them. The script stops if a stored seed is not in the draw (another split seed or
suite file).
"""

from __future__ import annotations

import argparse
import dataclasses
import fnmatch
from pathlib import Path

import numpy as np
import torch

from artibench.agent.controllers import DEFAULT_LEAD_GAIN, PolicyController, oracle_affordance
from artibench.datasets import features as F
from artibench.datasets.root import DataRoot
from artibench.datasets.splits import build_manifest
from artibench.datasets.suite import load_suite
from artibench.envs.factory import make_env
from artibench.envs.recorder import RecorderConfig, record_episode
from artibench.envs.suite_envs import task_spec_for
from artibench.models.artidiffusion.modeling import TCP_XYZ
from artibench.models.checkpoint import load_policy, read_checkpoint_config, resolve_checkpoint


def stored_seeds(root: DataRoot, dataset: str, only: list[str]) -> dict[str, list[int]]:
    """variation → the seeds of its stored successful demos, ascending."""
    with root.catalog(read_only=True) as cat:
        records = [r for r in cat.episodes(dataset) if r.episode_index is not None and r.success]
    out: dict[str, list[int]] = {}
    for r in sorted(records, key=lambda r: (r.variation, r.seed)):
        if not only or any(fnmatch.fnmatch(r.variation, p) for p in only):
            out.setdefault(r.variation, []).append(int(r.seed))
    return out


def held_out_seeds(suite, split_seed: int, stored: dict[str, list[int]], per: int) -> dict[str, list[int]]:
    """variation → the lowest ``per`` seeds of the standard training draw that hold no stored demo.

    Raises ``SystemExit`` naming the variation if a stored seed is not in that draw: the dataset was
    then drawn with another split seed or suite file, and "unseen" could not be told apart.
    """
    draw: dict[str, list[int]] = {}
    for row in build_manifest(suite, split_seed).rows_of("train"):
        draw.setdefault(row.variation, []).append(row.episode_seed)
    out: dict[str, list[int]] = {}
    for variation, seeds in stored.items():
        standard = draw.get(variation, [])
        if not set(seeds) <= set(standard):
            raise SystemExit(f"{variation}: stored seeds {sorted(set(seeds) - set(standard))[:3]} are not in the "
                             f"split-seed-{split_seed} draw of suite {suite.name}; pass the dataset's --split-seed")
        out[variation] = [s for s in standard if s not in set(seeds)][:per]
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
    ap.add_argument("--episodes", type=int, default=2, help="scenes per variation")
    ap.add_argument("--max-steps", type=int, default=200)
    ap.add_argument("--only", nargs="*", default=[], help="variation patterns (fnmatch)")
    ap.add_argument("--sampler", default="ddim", choices=["ddim", "ddpm"])
    ap.add_argument("--num-steps", type=int, default=None, help="denoising steps (default: the model's)")
    ap.add_argument("--n-action-steps", type=int, default=None,
                    help="actions executed per chunk (default: the model's); an inference-time choice")
    ap.add_argument("--held-out", action="store_true",
                    help="unseen seeds of the training variations instead of the demos' own")
    ap.add_argument("--split-seed", type=int, default=0, help="the dataset's split seed (with --held-out)")
    ap.add_argument("--lead-gain", type=float, default=DEFAULT_LEAD_GAIN,
                    help="the controller's gain on the arm's targets (1: the targets as predicted)")
    args = ap.parse_args()

    torch.set_num_threads(1)
    root = DataRoot(args.home)
    policy = load_policy(resolve_checkpoint(args.checkpoint))
    if args.n_action_steps is not None:  # validated by the config's own checks
        policy.config = dataclasses.replace(policy.config, n_action_steps=args.n_action_steps)
    suite = load_suite(args.suite)
    stored = stored_seeds(root, args.dataset, args.only)
    scenes = (held_out_seeds(suite, args.split_seed, stored, args.episodes) if args.held_out
              else {v: seeds[:args.episodes] for v, seeds in stored.items()})
    which = "held-out seeds of the training variations" if args.held_out else "the demos' own seeds"
    recorder = RecorderConfig(n_points=int(read_checkpoint_config(resolve_checkpoint(args.checkpoint))["meta"]
                                           .get("cloud_points", 1024)))
    print(f"checkpoint {args.checkpoint}; dataset {args.dataset}; {sum(map(len, scenes.values()))} scenes: {which}; "
          f"lead gain {args.lead_gain}")
    wins = total = 0
    for variation, seeds in scenes.items():
        spec = task_spec_for(suite, suite.variations[variation])
        env = make_env(spec)
        oracle = oracle_affordance(spec)
        controller = MeasuredController(policy, oracle if policy.config.use_affordance else None, recorder,
                                        args.max_steps, sampler=args.sampler, num_steps=args.num_steps,
                                        oracle=oracle, lead_gain=args.lead_gain)
        for seed in seeds:
            ep = record_episode(env, controller, seed, spec.variation, spec.level, recorder)
            approach = (np.linalg.norm(np.asarray(ep.frames[F.OBS_STATE])[:, TCP_XYZ] - controller.contact,
                                       axis=1).min() if controller.contact is not None and ep.num_frames
                        else float("nan"))
            wins, total = wins + bool(ep.success), total + 1
            print(f"{variation:34s} {seed:>10d}  {'success' if ep.success else ep.failure_reason:24s} "
                  f"frames {ep.num_frames:3d}  closest approach {approach:.3f} m", flush=True)
        env.close()
    print(f"closed loop on {which}: {wins}/{total}")


if __name__ == "__main__":
    main()
