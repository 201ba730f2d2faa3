"""Hinged-part tasks with a Panda arm: ArtiCloseHinged-v1 (push shut) and ArtiOpenHinged-v1 (pull open)."""

from __future__ import annotations

import numpy as np
import sapien
import torch
from mani_skill.utils.registration import register_env

from artibench.envs.assets.hinged import HingedSpec, build_hinged
from artibench.envs.tasks.articulated import ArticulatedTaskEnv


@register_env("ArtiCloseHinged-v1", max_episode_steps=200)
class ArtiCloseHingedEnv(ArticulatedTaskEnv):
    """
    **Task Description:**
    Close the door (side- or bottom-hinged) or lid (back-top hinged) of a procedural hinged object,
    which starts open by ``initial_open_fraction`` of its range, by pushing its outer face.

    **Randomizations:**
    As ``ArticulatedTaskEnv``: the object's position and yaw, the arm's joint noise, distractors.
    The arm starts from the "retracted" pose.

    **Success Conditions:**
    The versioned predicate ``predicate`` (default ``revolute_closed@1``) holds on the hinge.
    """

    def __init__(self, *args, hinged: dict | None = None, initial_open_fraction: float = 0.5,
                 predicate: str = "revolute_closed@1", robot_init: str = "retracted", cabinet_x: float = 1.0,
                 part: str | None = None, **kwargs):
        self.hinged_spec = HingedSpec(**{k: tuple(v) if isinstance(v, list) else v for k, v in (hinged or {}).items()})
        self.part = part or self.hinged_spec.main_part
        if self.part not in self.hinged_spec.parts:
            raise ValueError(f"part: the hinged object has no part {self.part!r} "
                             f"(it has {list(self.hinged_spec.parts)})")
        super().__init__(*args, initial_open_fraction=initial_open_fraction, predicate=predicate,
                         robot_init=robot_init, cabinet_x=cabinet_x, **kwargs)

    def _build_object(self, pose: sapien.Pose):
        obj = build_hinged(self.scene, self.hinged_spec, name="hinged", initial_pose=pose)
        return obj, self.part, f"{self.part}_joint"

    def _initial_cabinet_qpos(self, b: int) -> torch.Tensor:
        """The seat moves only under a lid that stands open: its task starts with the lid at its limit."""
        q = super()._initial_cabinet_qpos(b)
        if self.part == "seat":
            names = [j.name for j in self.cabinet.active_joints]
            q[:, names.index("lid_joint")] = self.joint_limit
        return q

    @property
    def joint_limit(self) -> float:
        return self.hinged_spec.limit

    def hinge_frame(self) -> sapien.Pose:
        """World pose of the hinge's joint frame at angle 0 (x = axis; +angle opens)."""
        return self.cabinet.pose.sp * self.hinged_spec.joint_pose(self.part)

    # ------------------------------------------------------------------ privileged geometry
    def _part_rotation(self) -> np.ndarray:
        """(3, 3) rotation from the object's body frame to the world, carried by the part's angle."""
        link = self.target_link.pose.sp.to_transformation_matrix()[:3, :3]  # the part's (joint) frame
        return link @ self.hinged_spec.joint_pose(self.part).inv().to_transformation_matrix()[:3, :3]

    def handle_pose(self) -> sapien.Pose:
        """World pose of the handle's grasp point at the part's current angle (part orientation)."""
        spec = self.hinged_spec
        local = spec.joint_pose(self.part).inv() * sapien.Pose(spec.handle_in_body(self.part))
        return self.target_link.pose.sp * local

    def pull_direction(self) -> np.ndarray:
        """Unit vector, world frame: the part's outward face normal at its current angle (the way a
        hand backs off the handle)."""
        return self._part_rotation() @ np.array([1.0, 0.0, 0.0])

    def handle_axis(self) -> np.ndarray:
        """Unit vector, world frame, along the handle bar (vertical on side doors, across otherwise)."""
        body = [0.0, 0.0, 1.0] if self.hinged_spec.hinge in ("left", "right") else [0.0, 1.0, 0.0]
        return self._part_rotation() @ np.array(body)


@register_env("ArtiOpenHinged-v1", max_episode_steps=200)
class ArtiOpenHingedEnv(ArtiCloseHingedEnv):
    """
    **Task Description:**
    Open the door or lid of a procedural hinged object, which starts shut, by grasping its handle
    and swinging it along the hinge's arc.

    **Randomizations:**
    As ``ArtiCloseHinged-v1``.

    **Success Conditions:**
    The versioned predicate ``predicate`` (default ``revolute_open@1``) holds on the hinge.
    """

    def __init__(self, *args, initial_open_fraction: float = 0.0, predicate: str = "revolute_open@1", **kwargs):
        super().__init__(*args, initial_open_fraction=initial_open_fraction, predicate=predicate, **kwargs)
