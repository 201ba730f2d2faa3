"""What the lean scene (``lean_visuals=True``, the default) costs and changes over one expert episode.

    python bench/render_lean.py [--task open_drawer] [--seed 0] [--n-points 1024]

Records the same episode twice, with the wrist camera mount's full visual mesh (425 k triangles)
and with its decimated copy (``MOUNT_TRIANGLES``), and prints the time per frame of each and, per
camera, how many frames differ and by how many pixel values at most.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from artibench.datasets.tasks import get_task
from artibench.envs.factory import make_env
from artibench.envs.lean_visuals import MOUNT_TRIANGLES
from artibench.envs.recorder import RecorderConfig, record_episode
from artibench.envs.registry import EXPERTS


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--task", default="open_drawer")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--n-points", type=int, default=1024)
    args = ap.parse_args()
    spec = get_task(args.task)
    episodes = {}
    for lean in (False, True):
        env = make_env(spec, lean_visuals=lean)
        t = time.perf_counter()
        ep = record_episode(env, EXPERTS[spec.expert](), args.seed, spec.variation, spec.level,
                            RecorderConfig(n_points=args.n_points))
        seconds = time.perf_counter() - t
        env.close()
        episodes[lean] = ep
        label = f"lean (mount {MOUNT_TRIANGLES:,} triangles)" if lean else "full (mount 425 k triangles)"
        print(f"{label:34s} {ep.num_frames} frames, success {bool(ep.success)}, {seconds:.1f} s, "
              f"{seconds / ep.num_frames * 1e3:.0f} ms/frame")
    full, lean = episodes[False].frames, episodes[True].frames
    for key in sorted(k for k in full if k.startswith("observation.images")):
        a, b = np.asarray(full[key]).astype(int), np.asarray(lean[key]).astype(int)
        changed = (np.abs(a - b).reshape(len(a), -1) > 0).sum(1)
        print(f"{key:26s} frames differing {int((changed > 0).sum())}/{len(a)}, at most {int(changed.max())} "
              f"of {a[0].size} values, largest difference {int(np.abs(a - b).max())}/255")
    same = all(np.array_equal(full[k], lean[k]) for k in ("observation.state", "action"))
    print(f"states and actions identical: {same}")


if __name__ == "__main__":
    main()
