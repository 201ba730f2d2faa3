"""One picture per domain of the paper-scale suite: the scene as a person sees it beside the front
camera's view, written to a PNG.

    python bench/scenery_pictures.py [--out docs/ARTIBENCH-SCENES.png] [--seed 1073741829]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import imageio.v3 as iio
import numpy as np

from artibench.datasets.suite import load_suite
from artibench.envs.factory import make_env
from artibench.envs.suite_envs import task_spec_for

#: one variation per domain, each an object of a category the suite adds
SHOWN = {"kitchen": "open_dishwasher/dishwasher/door", "storage": "open_wardrobe/wardrobe/door",
         "office": "open_printer/printer/lid", "tool": "open_tool_chest/tool_chest/top"}


def picture(suite, vid: str, seed: int) -> np.ndarray:
    """The human camera (384²) beside the front camera (128², scaled ×3) at reset."""
    env = make_env(task_spec_for(suite, suite.variations[vid]), obs_mode="rgb", render_mode="rgb_array",
                   human_render_camera_configs=dict(width=384, height=384))
    try:
        obs, _ = env.reset(seed=seed)
        scene = env.render()[0].cpu().numpy()
        front = obs["sensor_data"]["front_camera"]["rgb"][0].cpu().numpy()
    finally:
        env.close()
    return np.concatenate([scene, np.kron(front, np.ones((3, 3, 1), dtype=np.uint8))], axis=1)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("docs/ARTIBENCH-SCENES.png"))
    ap.add_argument("--seed", type=int, default=2**30 + 5)
    args = ap.parse_args()
    suite = load_suite("artibench")
    rows = [picture(suite, vid, args.seed) for vid in SHOWN.values()]
    iio.imwrite(args.out, np.concatenate(rows, axis=0))
    print(f"{args.out}: {', '.join(f'{d} ({v})' for d, v in SHOWN.items())}, top to bottom")


if __name__ == "__main__":
    main()
