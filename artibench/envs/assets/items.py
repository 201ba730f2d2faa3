"""Procedural rigid items for the long-horizon tasks: spheres, cylinders and boxes, built in code.

The suite names each item's shape and size (``rigid_item`` instances, ``params: {shape, size}``):
  * ``sphere``: ``size = [radius]``;
  * ``cylinder``: ``size = [radius, length]``, lying on its side (SAPIEN's cylinder axis is x);
  * ``box``: ``size = [length, width, height]`` (full extents, x y z).
Nothing is downloaded; the collision shape is exactly the visual one, so a grasp width computed
from the parameters is the width the fingers meet.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import sapien

SHAPES = {"sphere": 1, "cylinder": 2, "box": 3}  # shape → number of size values
#: SAPIEN's cylinder collision is a prism of this many faces about its axis (the rest motion of a
#: lying one, spun about its axis, is least every 360/32 degrees, offset by half a face; measured)
CYLINDER_FACETS = 32
#: the Panda's fingers open to 8 cm: an item must offer a narrower side to grasp
MAX_GRASP_WIDTH = 0.075


@dataclass(frozen=True)
class ItemSpec:
    """One rigid item (metres, kg/m³). Validated on construction; errors name the field."""

    shape: str = "box"
    size: tuple[float, ...] = (0.05, 0.05, 0.05)
    density: float = 400.0
    color: tuple[float, float, float, float] = (0.85, 0.45, 0.15, 1.0)

    def __post_init__(self) -> None:
        if self.shape not in SHAPES:
            raise ValueError(f"ItemSpec.shape must be one of {sorted(SHAPES)}, got {self.shape!r}")
        size = tuple(float(s) for s in self.size)
        if len(size) != SHAPES[self.shape] or min(size) <= 0:
            raise ValueError(f"ItemSpec.size for a {self.shape} must be {SHAPES[self.shape]} positive "
                             f"length(s), got {self.size!r}")
        object.__setattr__(self, "size", size)
        if self.grasp_width > MAX_GRASP_WIDTH:
            raise ValueError(f"ItemSpec.size {self.size!r}: the narrowest graspable side is "
                             f"{self.grasp_width:.3f} m, wider than the gripper's {MAX_GRASP_WIDTH} m")
        if self.density <= 0:
            raise ValueError(f"ItemSpec.density must be > 0, got {self.density}")

    @property
    def half_height(self) -> float:
        """Height of the item's centre above the floor when it rests in its default pose."""
        if self.shape == "box":
            return self.size[2] / 2
        return self.size[0]  # sphere radius; a lying cylinder's radius

    @property
    def grasp_width(self) -> float:
        """Distance between the fingers when a top-down grasp closes across the item's y axis."""
        if self.shape == "box":
            return self.size[1]
        return 2 * self.size[0]

    @property
    def length(self) -> float:
        """Extent along the item's x axis (the long axis the grasp closes across)."""
        return {"sphere": 2 * self.size[0], "cylinder": self.size[1], "box": self.size[0]}[self.shape]

    def to_dict(self) -> dict:
        return asdict(self)


def build_item(scene, spec: ItemSpec, name: str, initial_pose: sapien.Pose | None = None):
    """Build the item as a dynamic ManiSkill actor resting at ``initial_pose`` (default: the origin)."""
    b = scene.create_actor_builder()
    mat = sapien.render.RenderMaterial(base_color=list(spec.color))
    if spec.shape == "sphere":
        b.add_sphere_collision(radius=spec.size[0], density=spec.density)
        b.add_sphere_visual(radius=spec.size[0], material=mat)
    elif spec.shape == "cylinder":
        r, length = spec.size
        # a flat face of the collision prism down: lying on an edge, it tipped onto a face at reset
        # and rolled 1–1.6 mm, which the physics gate counts as not at rest
        half = np.pi / CYLINDER_FACETS / 2  # the quaternion's half angle: a turn by half a face
        b.add_cylinder_collision(pose=sapien.Pose(q=[np.cos(half), np.sin(half), 0.0, 0.0]),
                                 radius=r, half_length=length / 2, density=spec.density)
        b.add_cylinder_visual(radius=r, half_length=length / 2, material=mat)
    else:
        half = list(np.asarray(spec.size) / 2)
        b.add_box_collision(half_size=half, density=spec.density)
        b.add_box_visual(half_size=half, material=mat)
    b.initial_pose = initial_pose or sapien.Pose(p=[0, 0, spec.half_height])
    return b.build(name=name)
