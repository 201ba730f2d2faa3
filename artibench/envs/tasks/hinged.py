"""ArtiCloseHinged-v1: push a hinged door or lid of a procedural object shut with a Panda arm."""

from __future__ import annotations

import sapien
from mani_skill.utils.registration import register_env

from artibench.envs.assets.hinged import HingedSpec, build_hinged
from artibench.envs.tasks.drawer import ArtiOpenDrawerEnv


@register_env("ArtiCloseHinged-v1", max_episode_steps=200)
class ArtiCloseHingedEnv(ArtiOpenDrawerEnv):
    """
    **Task Description:**
    Close the door (side- or bottom-hinged) or lid (back-top hinged) of a procedural hinged object,
    which starts open by ``initial_open_fraction`` of its range, by pushing its outer face.

    **Randomizations:**
    As ``ArtiOpenDrawer-v1``: the object's position and yaw, the arm's joint noise, distractors.
    The arm starts from the "retracted" pose.

    **Success Conditions:**
    The versioned predicate ``predicate`` (default ``revolute_closed@1``) holds on the hinge.
    """

    def __init__(self, *args, hinged: dict | None = None, initial_open_fraction: float = 0.5,
                 predicate: str = "revolute_closed@1", robot_init: str = "retracted", cabinet_x: float = 1.0,
                 **kwargs):
        self.hinged_spec = HingedSpec(**{k: tuple(v) if isinstance(v, list) else v for k, v in (hinged or {}).items()})
        kwargs.pop("cabinet", None)
        kwargs.pop("drawer_index", None)
        super().__init__(*args, initial_open_fraction=initial_open_fraction, predicate=predicate,
                         robot_init=robot_init, cabinet_x=cabinet_x, **kwargs)

    def _build_object(self, pose: sapien.Pose):
        obj = build_hinged(self.scene, self.hinged_spec, name="hinged", initial_pose=pose)
        part = "lid" if self.hinged_spec.hinge == "back_top" else "door"
        return obj, part, f"{part}_joint"

    @property
    def joint_limit(self) -> float:
        return self.hinged_spec.limit

    def hinge_frame(self) -> sapien.Pose:
        """World pose of the hinge's joint frame at angle 0 (x = axis; +angle opens)."""
        return self.cabinet.pose.sp * self.hinged_spec.joint_pose()
