"""Evaluation episodes per hour with every frame's pictures against the observed ones, on the same episodes.

    python bench/eval_pictures.py --home H --checkpoint RUN [--agent policy --agent artibrain]
        [--levels L0] [--seeds 1] [--episodes 2] [--only VARIATION ...] [--max-steps 200]

For each agent, runs the same evaluation (same suite, split seed, seeds and episodes, one worker)
twice in the data root ``H`` (which holds the checkpoint's demonstrations and their memory):
``--pictures all`` (every frame rendered, stored as videos and clouds: the old path) and
``--pictures observed`` (only the frames the agent reads; the new default). A one-episode warm-up
run first pays the process's one-off costs (imports, the renderer's shaders) for both. Each run's
memory scope is its own run, so neither retrieves the other's rollouts.

Prints per agent: episodes, seconds per episode and episodes per hour of each path, their ratio,
for the whole job (what a user waits for: start-up, the physics gate, scenes, the commit) and for
the steady state (the median gap between consecutive episodes' creation times: what a long study
pays per episode once it runs), whether
every paired episode has the same outcome (success, failure reason, failing frame, frame count) and
the same actions, and the floor of an observed-path episode: physics (the stored actions replayed
without a camera), the pictures the agent read (a render of both cameras times the frames it
read) and policy inference (the sidecars' timing), against what the episode cost.
"""

from __future__ import annotations

import argparse
import glob
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq

from artibench.datasets.root import DataRoot
from artibench.datasets.sidecar import read_sidecar
from artibench.envs.replay import env_for, replay_states
from artibench.pipelines.eval_config import eval_config_of
from artibench.pipelines.evaluate import evaluate


def _run(args, agent: str, pictures: str, run_id: str, episodes: int | None = None, only=None) -> float:
    cfg = eval_config_of({"agent": agent, "checkpoint": args.checkpoint, "levels": args.levels, "seeds": args.seeds,
                          "episodes": episodes or args.episodes, "only": only if only is not None else args.only,
                          "max_steps": args.max_steps, "run_id": run_id, "home": args.home, "workers": 1,
                          "pictures": pictures, "wandb_mode": "disabled", "progress": False})
    start = time.perf_counter()
    evaluate(cfg)
    return time.perf_counter() - start


def _episodes(root: DataRoot, run_id: str) -> dict:
    """(variation, seed) → (success, failure reason, failing frame, frames, actions, record)."""
    with root.catalog(read_only=True) as c:
        records = c.episodes(f"eval/{run_id}")
    ds = root.path / "datasets" / "eval" / run_id
    table = pq.read_table(sorted(glob.glob(str(ds / "data" / "*" / "*.parquet")))).to_pandas()
    out = {}
    for r in records:
        rows = table[table["episode_index"] == r.episode_index].sort_values("frame_index")
        out[(r.variation, r.seed)] = (r.success, r.failure_reason, r.failed_step, r.frames,
                                      np.stack(rows["action"].to_numpy()), r)
    return out


def _steady(eps: dict) -> float:
    """Median seconds between consecutive episodes' creation times."""
    from datetime import datetime

    stamps = sorted(datetime.fromisoformat(e[5].created_at).timestamp() for e in eps.values())
    return float(np.median(np.diff(stamps))) if len(stamps) > 1 else float("nan")


def _floor(root: DataRoot, eps: dict) -> tuple[float, float, float, float]:
    """Mean seconds per episode of physics, observed pictures and policy inference, and the mean
    number of frames read, over the observed path's episodes."""
    phys, pics, infer, read = [], [], [], []
    for *_, actions, record in eps.values():
        sidecar = read_sidecar(root.path / record.sidecar_path)
        env = env_for(record)
        start = time.perf_counter()
        replay_states(env, record.seed, actions)
        phys.append(time.perf_counter() - start)
        u = env.unwrapped
        start = time.perf_counter()
        for _ in range(5):
            u._get_obs_sensor_data()
        per_picture = (time.perf_counter() - start) / 5
        env.close()
        frames = len(sidecar.observed_frames)
        pics.append(per_picture * frames)
        read.append(frames)
        timing = sidecar.plan.get("timing", {})
        policy_ms = timing.get("policy_ms", sum(sidecar.plan.get("chunk_ms", [])))
        infer.append(policy_ms / 1000)
    return float(np.mean(phys)), float(np.mean(pics)), float(np.mean(infer)), float(np.mean(read))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--home", type=Path, required=True)
    ap.add_argument("--checkpoint", type=Path, required=True)
    ap.add_argument("--agent", action="append", choices=("policy", "artibrain"))
    ap.add_argument("--levels", nargs="+", default=["L0"])
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--episodes", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=[])
    ap.add_argument("--max-steps", type=int, default=200)
    ap.add_argument("--tag", default=time.strftime("%H%M%S"), help="suffix of the run ids (a fresh pair each call)")
    args = ap.parse_args()
    root = DataRoot(args.home)
    agents = args.agent or ["policy", "artibrain"]
    _run(args, agents[0], "all", f"warmup-{args.tag}", episodes=1)
    rows = []
    for agent in agents:
        ids = {p: f"pictures-{agent}-{p}-{args.tag}" for p in ("all", "observed")}
        secs = {p: _run(args, agent, p, ids[p]) for p in ("all", "observed")}
        eps = {p: _episodes(root, ids[p]) for p in ids}
        same_outcome = all(eps["all"][k][:4] == eps["observed"][k][:4] for k in eps["all"]) \
            and set(eps["all"]) == set(eps["observed"])
        same_actions = all(np.array_equal(eps["all"][k][4], eps["observed"][k][4]) for k in eps["all"])
        n = len(eps["all"])
        phys, pics, infer, read = _floor(root, eps["observed"])
        frames = float(np.mean([e[3] for e in eps["observed"].values()]))
        rows.append((agent, n, frames, secs, same_outcome, same_actions, phys, pics, infer, read,
                     {p: _steady(eps[p]) for p in ids}))
    print("| agent | episodes | frames / episode | measure | all: s / episode | observed: s / episode | "
          "all: episodes / h | observed: episodes / h | ratio | same outcomes | same actions |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for agent, n, frames, secs, so, sa, *_, steady in rows:
        for measure, a, o in (("whole job", secs["all"] / n, secs["observed"] / n),
                              ("steady state", steady["all"], steady["observed"])):
            print(f"| {agent} | {n} | {frames:.0f} | {measure} | {a:.2f} | {o:.2f} | {3600 / a:.0f} | {3600 / o:.0f} | "
                  f"{a / o:.2f} | {'yes' if so else 'NO'} | {'yes' if sa else 'NO'} |")
    print()
    print("| agent | observed: s / episode (steady) | physics | pictures read (frames) | policy inference | floor | "
          "rest (recording, storing, agent) |")
    print("|---|---|---|---|---|---|---|")
    for agent, _n, _frames, _secs, _so, _sa, phys, pics, infer, read, steady in rows:
        o = steady["observed"]
        floor = phys + pics + infer
        print(f"| {agent} | {o:.2f} | {phys:.2f} | {pics:.2f} ({read:.1f}) | {infer:.2f} | {floor:.2f} | "
              f"{o - floor:.2f} |")


if __name__ == "__main__":
    main()
