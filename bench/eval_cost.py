"""Evaluation cost per method: episodes per hour, and where an ArtiBrain episode's time goes.

    python bench/eval_cost.py --home H --run RUN [--run RUN ...]

Reads stored evaluation runs only (catalog + sidecars). Seconds per episode is the median gap
between consecutive episodes' creation times (simulation, policy, recording, staging; robust to a
resumed run), or the run's wall time per episode when it has fewer than 3 episodes. For ArtiBrain
the sidecar's ``/plan`` timing splits each episode into reasoning (reasoner + view choice),
retrieval, transfer, policy inference and GeoKeyframe's planning (grasp scoring, floor finding,
IK); simulation and recording is the rest.
"""

from __future__ import annotations

import argparse
import json
from datetime import datetime
from pathlib import Path

import numpy as np

from artibench.datasets.root import DataRoot
from artibench.datasets.sidecar import read_json_topic


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--home", type=Path, required=True)
    ap.add_argument("--run", action="append", required=True)
    args = ap.parse_args()
    root = DataRoot(args.home)
    print("| run | agent | episodes | wall (min) | episodes / hour | reasoning | retrieval | transfer | policy | "
          "geokeyframe | simulation + recording |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    with root.catalog(read_only=True) as c:
        for run_id in args.run:
            rows = c.query("SELECT config, epoch(finished_at) - epoch(started_at) FROM runs WHERE run_id = ?",
                           [run_id])
            if not rows:
                raise SystemExit(f"no run {run_id!r} in {root.catalog_path}")
            conf, wall = json.loads(rows[0][0]), float(rows[0][1] or 0)
            records = c.episodes(conf["dataset"])
            stamps = sorted(datetime.fromisoformat(r.created_at).timestamp() for r in records)
            # consecutive episodes' creation times: robust to a resumed run (whose start time was reset)
            per_ep = float(np.median(np.diff(stamps))) if len(stamps) >= 3 else wall / max(len(records), 1)
            shares = ""
            timings = [read_json_topic(root.path / r.sidecar_path, "/plan").get("timing") for r in records]
            timings = [t for t in timings if t]
            if timings:
                ms = {k: float(np.mean([t.get(k, 0.0) for t in timings])) for k in
                      ("reason_ms", "retrieve_ms", "transfer_ms", "policy_ms", "geo_ms")}
                rest = max(per_ep * 1000 - sum(ms.values()), 0.0)
                total = sum(ms.values()) + rest
                shares = " | ".join(f"{100 * v / total:.1f} %" for v in (*ms.values(), rest))
            else:
                shares = " | ".join(["–"] * 6)
            print(f"| {run_id} | {conf['agent']} | {len(records)} | {wall / 60:.1f} | "
                  f"{3600 / per_ep if per_ep else float('nan'):.0f} | {shares} |")


if __name__ == "__main__":
    main()
