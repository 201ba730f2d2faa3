"""Drawer tasks on a procedural cabinet: ArtiOpenDrawer-v1 and ArtiCloseDrawer-v1."""

from __future__ import annotations

import numpy as np
import sapien
from mani_skill.utils.registration import register_env

from artibench.envs.assets.cabinet import CabinetSpec, build_cabinet
from artibench.envs.tasks.articulated import ArticulatedTaskEnv


@register_env("ArtiOpenDrawer-v1", max_episode_steps=200)
class ArtiOpenDrawerEnv(ArticulatedTaskEnv):
    """
    **Task Description:**
    Open drawer ``drawer_index`` (0 = top) of a procedural cabinet with the Panda arm by grasping
    its handle and pulling it out along its prismatic joint.

    **Randomizations:**
    As ``ArticulatedTaskEnv``: the cabinet's position and yaw, the arm's joint noise (from the
    Panda "rest" keyframe), distractors.

    **Success Conditions:**
    The versioned predicate ``predicate`` (default ``prismatic_open@1``) holds on the target
    drawer's joint: see ``artibench.envs.predicates``.
    """

    def __init__(self, *args, cabinet: dict | None = None, drawer_index: int = 0,
                 cabinet_x: float = 0.95,  # the Panda's rest pose reaches x = 0.62: keep clear of it
                 predicate: str = "prismatic_open@1", **kwargs):
        self.cabinet_spec = CabinetSpec(**(cabinet or {}))
        if not 0 <= drawer_index < self.cabinet_spec.n_drawers:
            raise ValueError(
                f"drawer_index {drawer_index} out of range for a cabinet with "
                f"{self.cabinet_spec.n_drawers} drawers"
            )
        self.drawer_index = int(drawer_index)
        super().__init__(*args, cabinet_x=cabinet_x, predicate=predicate, **kwargs)

    def _build_object(self, pose: sapien.Pose):
        cabinet = build_cabinet(self.scene, self.cabinet_spec, name="cabinet", initial_pose=pose)
        return cabinet, f"drawer_{self.drawer_index}", f"drawer_{self.drawer_index}_joint"

    @property
    def joint_limit(self) -> float:
        return self.cabinet_spec.joint_limit

    # ------------------------------------------------------------------ privileged geometry
    def handle_pose(self) -> sapien.Pose:
        """World pose of the target handle's grasp point (orientation of the drawer link)."""
        link_pose = self.target_link.pose.sp
        return link_pose * sapien.Pose(self.cabinet_spec.handle_local_position())

    def pull_direction(self) -> np.ndarray:
        """Unit vector, world frame, along which the target drawer opens."""
        rot = self.target_link.pose.sp.to_transformation_matrix()[:3, :3]
        return rot[:, 0]


@register_env("ArtiCloseDrawer-v1", max_episode_steps=200)
class ArtiCloseDrawerEnv(ArtiOpenDrawerEnv):
    """
    **Task Description:**
    Close drawer ``drawer_index`` (0 = top), which starts pulled out by ``initial_open_fraction``
    of its travel, by grasping its handle and pushing it home.

    **Randomizations:**
    As ``ArtiOpenDrawer-v1`` (cabinet position and yaw, arm joint noise); the arm starts from the
    "retracted" pose so that the open drawer does not touch it.

    **Success Conditions:**
    The versioned predicate ``predicate`` (default ``prismatic_closed@1``) holds on the target
    drawer's joint.
    """

    def __init__(self, *args, initial_open_fraction: float = 0.6, predicate: str = "prismatic_closed@1",
                 robot_init: str = "retracted", cabinet_x: float = 1.0, **kwargs):
        # 5 cm further than the open task: a drawer that starts open puts its handle that much
        # nearer the base, where a low (bottom-drawer) horizontal approach is cramped
        super().__init__(*args, initial_open_fraction=initial_open_fraction, predicate=predicate,
                         robot_init=robot_init, cabinet_x=cabinet_x, **kwargs)
