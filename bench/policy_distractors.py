"""An evaluation run's held-out L0 scenes again: as stored, and with the distractors taken away.

    python bench/policy_distractors.py --home H --run policy-RUN --checkpoint H/runs/RUN
                                       [--only 'open_*'] [--max-steps 300]

L0 test scenes differ from the training scenes in two ways at once (the suite's ``placements``):
the object stands farther off its nominal pose (x ± 6 cm, y ± 12 cm, yaw ± 20° against ± 4 cm,
± 8 cm, ± 10°) and two rigid distractors stand beside it, inside the fused point cloud's workspace
box. This separates the two. For every L0 episode of ``--run`` whose variation matches ``--only``,
it rebuilds the scene from the episode's seed and runs the policy alone with the oracle affordance
(what ``artibench eval policy`` runs) twice: once as evaluated (the rerun should give the
stored outcome: the rollout is deterministic on the CPU), once with ``distractors=0``. The
distractors are drawn from the episode's RNG after the object's pose, so both runs place the
object exactly where the evaluation did. Printed per episode: the stored outcome, the two reruns,
the object's offset from its nominal pose, and which of x, y, yaw lie outside the training range.
Nothing is stored. About 20 s per episode run here (two runs per episode; 12 episodes in 8 minutes).
"""

from __future__ import annotations

import argparse
import fnmatch
import json
from pathlib import Path

import numpy as np
import torch

from artibench.agent.registry import AgentContext, PolicyAgentConfig, make_agent
from artibench.datasets.root import DataRoot
from artibench.datasets.suite import load_suite
from artibench.envs.factory import make_env
from artibench.envs.recorder import RecorderConfig, record_episode
from artibench.envs.suite_envs import task_spec_for
from artibench.models.checkpoint import read_checkpoint_config, resolve_checkpoint
from artibench.pipelines.eval_config import flat_run_config


def placement_offset(env) -> tuple[float, float, float]:
    """The object's offset from its nominal pose: (dx m, dy m, dyaw degrees)."""
    u = env.unwrapped
    p, q = u.cabinet.pose.p[0].numpy(), u.cabinet.pose.q[0].numpy()
    yaw = np.rad2deg(2 * np.arctan2(q[3], q[0])) - 180.0  # the object faces the robot at yaw π
    return float(p[0] - u.cabinet_x), float(p[1] - u.cabinet_y), float((yaw + 180.0) % 360.0 - 180.0)


def run_once(spec, seed: int, ctx: AgentContext, recorder: RecorderConfig, **overrides):
    """One closed-loop episode of the policy agent; returns (episode, placement offset)."""
    env = make_env(spec, **overrides)
    try:
        ep = record_episode(env, make_agent(ctx, spec), seed, spec.variation, spec.level, recorder)
        return ep, placement_offset(env)
    finally:
        env.close()


def outcome(ep) -> str:
    return "success" if ep.success else str(ep.failure_reason)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--home", type=Path, required=True)
    ap.add_argument("--run", required=True, help="the evaluation run id (its catalog rows give the seeds)")
    ap.add_argument("--checkpoint", type=Path, required=True, help="the policy that run evaluated")
    ap.add_argument("--suite", default="artibench-s")
    ap.add_argument("--only", nargs="*", default=["open_*"], help="variation patterns (fnmatch)")
    ap.add_argument("--max-steps", type=int, default=300)
    args = ap.parse_args()

    torch.set_num_threads(1)
    root, suite = DataRoot(args.home), load_suite(args.suite)
    with root.catalog(read_only=True) as cat:
        rows = cat.con.execute("SELECT variation, seed, success, failure_reason FROM episodes "
                       "WHERE run_id = ? AND level = 'L0' ORDER BY variation, seed", [args.run]).fetchall()
        stored = cat.con.execute("SELECT config FROM runs WHERE run_id = ?", [args.run]).fetchall()
    # rerun as the run ran: its lead gain (1 for runs stored before the setting existed)
    lead_gain = flat_run_config(json.loads(stored[0][0]) if stored else {})["lead_gain"]
    rows = [r for r in rows if any(fnmatch.fnmatch(r[0], p) for p in args.only)]
    if not rows:
        raise SystemExit(f"--run {args.run!r}: no L0 episodes matching {args.only} in {root.catalog_path}")
    ckpt = resolve_checkpoint(args.checkpoint)
    recorder = RecorderConfig(n_points=int(read_checkpoint_config(ckpt)["meta"].get("cloud_points", 1024)))
    ctx = AgentContext(agent=PolicyAgentConfig(checkpoint=ckpt, lead_gain=lead_gain), recorder=recorder,
                       max_steps=args.max_steps)
    train = suite.placements["train"]
    print(f"run {args.run}; checkpoint {ckpt}; {len(rows)} L0 episodes; training range x ±{train.xy[0] * 100:.0f} cm, "
          f"y ±{train.xy[1] * 100:.0f} cm, yaw ±{train.yaw_deg:.0f}°")
    print(f"{'variation':34s} {'seed':>10s}  {'stored':22s} {'rerun':22s} {'no distractors':22s} "
          "offset (cm, cm, °)  out")
    tally = {"stored": 0, "rerun": 0, "clean": 0}
    for variation, seed, success, reason in rows:
        spec = task_spec_for(suite, suite.variations[variation])
        as_run, off = run_once(spec, seed, ctx, recorder)
        clean, off_clean = run_once(spec, seed, ctx, recorder, distractors=0)
        assert np.allclose(off, off_clean, atol=1e-4), f"{variation} {seed}: placement moved without distractors"
        limits = (train.xy[0], train.xy[1], train.yaw_deg)
        out = "".join(k for k, v, lim in zip("xyw", np.abs(off), limits, strict=True) if v > lim + 1e-9) or "-"
        tally["stored"] += bool(success)
        tally["rerun"] += bool(as_run.success)
        tally["clean"] += bool(clean.success)
        print(f"{variation:34s} {seed:>10d}  {'success' if success else str(reason):22s} {outcome(as_run):22s} "
              f"{outcome(clean):22s} {off[0] * 100:+5.1f} {off[1] * 100:+5.1f} {off[2]:+5.1f}  {out}", flush=True)
    n = len(rows)
    print(f"successes: stored {tally['stored']}/{n}, rerun {tally['rerun']}/{n}, "
          f"without distractors {tally['clean']}/{n}")


if __name__ == "__main__":
    main()
