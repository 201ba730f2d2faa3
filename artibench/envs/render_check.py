"""`python -m artibench.envs.render_check`: can SAPIEN render on this machine? Exit 0 if so."""

from __future__ import annotations

import sys


def check_render() -> str:
    """Render one small picture with SAPIEN and return the device it used.

    Raises:
        RuntimeError: no rendering device (no Vulkan driver, or Mesa older than 24).
    """
    import numpy as np
    import sapien

    scene = sapien.Scene()
    scene.add_ground(0)
    cam = scene.add_camera("check", 32, 32, 1.0, 0.01, 10.0)
    cam.set_local_pose(sapien.Pose([-1, 0, 0.5]))
    scene.update_render()
    cam.take_picture()
    rgba = cam.get_picture("Color")
    if not np.isfinite(rgba).all():
        raise RuntimeError("SAPIEN rendered non-finite pixels")
    return str(sapien.render.get_device_summary() if hasattr(sapien.render, "get_device_summary") else "ok")


def main() -> int:
    try:
        check_render()
    except Exception as exc:  # the message is what the user needs; the type varies by driver
        print(f"[render check] SAPIEN cannot render: {exc}", file=sys.stderr)
        return 1
    print("[render check] SAPIEN renders")
    return 0


if __name__ == "__main__":
    sys.exit(main())
