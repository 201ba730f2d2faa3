"""A procedural cabinet with N drawers, built in code with ManiSkill's articulation builder.

Frame convention (the cabinet's own frame, before it is placed in a scene):
  * origin on the floor at the centre of the cabinet's footprint;
  * +x is the front normal: every drawer slides along +x (a prismatic joint moves along the
    x axis of its joint frame, so the joint frames are left unrotated on purpose);
  * +z is up; drawers are numbered from the top (index 0 = top drawer), the convention the
    suite uses for "top / middle / bottom".

Nothing is downloaded: every part is a box (collision and visual), so geometry, mass and
contacts are exactly what the parameters say.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import sapien

HANDLE_SHAPES = ("bar", "knob")


@dataclass(frozen=True)
class CabinetSpec:
    """Parameters of a drawer cabinet. All lengths in metres.

    Validated on construction: an invalid value raises ValueError naming the field.
    """

    # --- body
    n_drawers: int = 3
    width: float = 0.50  # along y
    depth: float = 0.40  # along x
    drawer_height: float = 0.13  # height of one drawer slot
    plinth_height: float = 0.22  # raises the drawers into the Panda's comfortable workspace
    wall_thickness: float = 0.015
    # --- drawers
    gap: float = 0.004  # clearance between a drawer and the body, on every side
    joint_limit: float = 0.30  # how far a drawer can slide out
    joint_friction: float = 0.05  # N: keeps a resting drawer still
    joint_damping: float = 5.0  # N s/m: a pulled drawer does not coast on
    # --- handle
    handle_shape: str = "bar"
    handle_length: float = 0.12  # along y for a bar; edge of the square knob otherwise
    handle_thickness: float = 0.016  # square cross-section of the bar
    handle_standoff: float = 0.045  # distance from the drawer front to the handle axis
    # --- appearance
    body_color: tuple[float, float, float, float] = (0.72, 0.62, 0.48, 1.0)
    drawer_color: tuple[float, float, float, float] = (0.85, 0.80, 0.70, 1.0)
    handle_color: tuple[float, float, float, float] = (0.15, 0.15, 0.17, 1.0)

    def __post_init__(self) -> None:
        if not isinstance(self.n_drawers, int) or self.n_drawers < 1:
            raise ValueError(f"CabinetSpec.n_drawers must be a positive integer, got {self.n_drawers!r}")
        for name in ("width", "depth", "drawer_height", "wall_thickness", "joint_limit",
                     "handle_length", "handle_thickness", "handle_standoff"):
            if not float(getattr(self, name)) > 0:
                raise ValueError(f"CabinetSpec.{name} must be > 0, got {getattr(self, name)!r}")
        for name in ("plinth_height", "gap", "joint_friction", "joint_damping"):
            if float(getattr(self, name)) < 0:
                raise ValueError(f"CabinetSpec.{name} must be >= 0, got {getattr(self, name)!r}")
        if self.handle_shape not in HANDLE_SHAPES:
            raise ValueError(
                f"CabinetSpec.handle_shape must be one of {HANDLE_SHAPES}, got {self.handle_shape!r}"
            )
        if self.joint_limit > self.depth - 2 * self.wall_thickness:
            raise ValueError(
                f"CabinetSpec.joint_limit ({self.joint_limit}) must not exceed the inner depth "
                f"({self.depth - 2 * self.wall_thickness:.3f}): the drawer would leave the body"
            )
        if self.handle_length > self.width - 4 * self.wall_thickness:
            raise ValueError(f"CabinetSpec.handle_length ({self.handle_length}) is wider than a drawer")
        if self.drawer_height <= 4 * self.wall_thickness + 2 * self.gap:
            raise ValueError(f"CabinetSpec.drawer_height ({self.drawer_height}) is too small")

    # ------------------------------------------------------------------ derived geometry
    @property
    def height(self) -> float:
        """Total height of the body."""
        return self.plinth_height + self.n_drawers * self.drawer_height + self.wall_thickness

    def drawer_center_z(self, index: int) -> float:
        """Height of the centre of drawer ``index`` (0 = top)."""
        if not 0 <= index < self.n_drawers:
            raise ValueError(f"drawer index {index} out of range for {self.n_drawers} drawers")
        slot_from_bottom = self.n_drawers - 1 - index
        return self.plinth_height + (slot_from_bottom + 0.5) * self.drawer_height

    def closed_drawer_origin(self, index: int) -> np.ndarray:
        """Origin of drawer ``index``'s link (its front face centre) when closed, cabinet frame."""
        return np.array([self.depth / 2, 0.0, self.drawer_center_z(index)])

    def handle_local_position(self) -> np.ndarray:
        """Grasp point of a handle in its drawer link's frame."""
        return np.array([self.handle_standoff, 0.0, 0.0])

    def to_dict(self) -> dict:
        """JSON-serialisable parameters (stored with every episode)."""
        return asdict(self)


def _box(builder, half_size, pose: sapien.Pose, color, density: float = 500.0) -> None:
    builder.add_box_collision(pose=pose, half_size=half_size, density=density)
    builder.add_box_visual(
        pose=pose, half_size=half_size, material=sapien.render.RenderMaterial(base_color=color)
    )


def _build_body(link, spec: CabinetSpec) -> None:
    t, w, d, h = spec.wall_thickness, spec.width, spec.depth, spec.height
    c = spec.body_color
    # side walls, back, top, and the plinth (a solid block under the lowest drawer)
    for side in (-1, 1):
        _box(link, [d / 2, t / 2, h / 2], sapien.Pose([0, side * (w / 2 - t / 2), h / 2]), c)
    _box(link, [t / 2, w / 2, h / 2], sapien.Pose([-d / 2 + t / 2, 0, h / 2]), c)
    _box(link, [d / 2, w / 2, t / 2], sapien.Pose([0, 0, h - t / 2]), c)
    if spec.plinth_height > 0:
        _box(link, [d / 2, w / 2, spec.plinth_height / 2], sapien.Pose([0, 0, spec.plinth_height / 2]), c)
    # thin dividers between drawer slots
    for k in range(1, spec.n_drawers):
        z = spec.plinth_height + k * spec.drawer_height
        _box(link, [d / 2 - t, w / 2 - t, t / 4], sapien.Pose([0, 0, z]), c)


def _build_drawer(link, spec: CabinetSpec) -> None:
    """A tray whose front face centre is the link origin; the tray extends to -x."""
    t, g = spec.wall_thickness, spec.gap
    inner_w = spec.width - 2 * t - 2 * g
    inner_h = spec.drawer_height - t / 2 - 2 * g
    tray_d = spec.depth - 2 * t - g  # stops short of the back wall
    c = spec.drawer_color
    # front panel, flush with the body's front face
    _box(link, [t / 2, inner_w / 2, inner_h / 2], sapien.Pose([-t / 2, 0, 0]), c)
    # bottom, sides, back of the tray (lower than the front so a hand can look in)
    wall_h = inner_h * 0.7
    z_bottom = -inner_h / 2 + t / 2
    _box(link, [tray_d / 2, inner_w / 2, t / 2], sapien.Pose([-tray_d / 2, 0, z_bottom]), c)
    for side in (-1, 1):
        _box(link, [tray_d / 2, t / 2, wall_h / 2],
             sapien.Pose([-tray_d / 2, side * (inner_w / 2 - t / 2), -inner_h / 2 + wall_h / 2]), c)
    _box(link, [t / 2, inner_w / 2, wall_h / 2], sapien.Pose([-tray_d + t / 2, 0, -inner_h / 2 + wall_h / 2]), c)
    # handle
    hc, ht, hs = spec.handle_color, spec.handle_thickness, spec.handle_standoff
    if spec.handle_shape == "bar":
        hl = spec.handle_length
        _box(link, [ht / 2, hl / 2, ht / 2], sapien.Pose([hs, 0, 0]), hc)
        for side in (-1, 1):  # two posts holding the bar off the front
            _box(link, [hs / 2, ht / 3, ht / 3], sapien.Pose([hs / 2, side * (hl / 2 - ht / 3), 0]), hc)
    else:  # knob: a square block on a short stem
        k = spec.handle_length / 2
        _box(link, [ht / 2, k / 2, k / 2], sapien.Pose([hs, 0, 0]), hc)
        _box(link, [hs / 2, ht / 3, ht / 3], sapien.Pose([hs / 2, 0, 0]), hc)


def build_cabinet(scene, spec: CabinetSpec, name: str = "cabinet", initial_pose: sapien.Pose | None = None):
    """Build the cabinet into a ManiSkill scene and return the articulation.

    Link names: ``body`` and ``drawer_<k>``; joint names ``drawer_<k>_joint`` (k = 0 is the top).
    The root is fixed to the world.

    Args:
        scene: a ``mani_skill.envs.scene.ManiSkillScene``.
        spec: the validated cabinet parameters.
        name: unique articulation name in the scene.
        initial_pose: pose of the cabinet frame in the world.

    Returns:
        The ManiSkill ``Articulation``.
    """
    builder = scene.create_articulation_builder()
    builder.initial_pose = initial_pose or sapien.Pose()
    body = builder.create_link_builder()
    body.set_name("body")
    _build_body(body, spec)
    for k in range(spec.n_drawers):
        drawer = builder.create_link_builder(body)
        drawer.set_name(f"drawer_{k}")
        drawer.set_joint_name(f"drawer_{k}_joint")
        drawer.set_joint_properties(
            "prismatic",
            limits=[[0.0, spec.joint_limit]],
            pose_in_parent=sapien.Pose(spec.closed_drawer_origin(k)),
            pose_in_child=sapien.Pose(),
            friction=spec.joint_friction,
            damping=spec.joint_damping,
        )
        _build_drawer(drawer, spec)
    return builder.build(name=name, fix_root_link=True)
