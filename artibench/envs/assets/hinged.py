"""A procedural hinged object: a box body with one revolute door or lid, built in code.

One builder covers the suite's hinged categories by where the hinge lies on the opening:
  * ``left`` / ``right``: a vertical axis on a front edge (microwave, fridge, door cabinet);
  * ``bottom``: a horizontal axis on the front's lower edge (oven: the door falls outward);
  * ``back_top``: a horizontal axis on the top's back edge (box, laptop, trash can, toilet, toolbox,
    bin: the lid's front rises).

Frame convention (as the drawer cabinet): origin on the floor under the body's centre, +x the
front normal, +z up; "left" is +y. SAPIEN revolute joints turn about the x axis of their joint
frame, so each hinge's joint frame is rotated to put x along the hinge, with the sign chosen so
that a positive angle opens the part.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import sapien
from scipy.spatial.transform import Rotation

HINGES = ("left", "right", "bottom", "back_top")


@dataclass(frozen=True)
class HingedSpec:
    """Parameters of a hinged object (metres, degrees). Validated on construction."""

    size: tuple[float, float, float] = (0.40, 0.50, 0.40)  # body depth (x), width (y), height (z)
    hinge: str = "left"
    limit_deg: float = 100.0
    plinth_height: float = 0.25  # stand the body on a block so the Panda reaches it
    wall_thickness: float = 0.015
    door_thickness: float = 0.02
    handle_shape: str = "bar"
    handle_length: float = 0.10
    handle_thickness: float = 0.016
    handle_standoff: float = 0.04
    joint_friction: float = 0.6  # PhysX's joint friction coefficient (not a holding torque: lids still fall)
    joint_damping: float = 0.5
    # a horizontal hinge (oven door, lids) holds the part at any angle, as a laptop's friction
    # hinge, an oven door's counterbalance spring or a soft-close toilet hinge do: the part is
    # gravity-compensated: PhysX joint friction alone lets an open lid fall shut (the physics
    # gate's rest check fails), and a compensated one stays where it was left. Side doors
    # keep their weight: gravity has no torque about a vertical axis, and their joint's load (on
    # which PhysX's joint friction depends) stays as it was measured.
    holds_angle: bool = True
    lid_thickness: float | None = None  # laptop: a thin lid (overrides door_thickness)
    # toilet: a second hinged part, the seat (a ring), under the lid; both hinge in front of a
    # cistern that takes the back ``tank_depth`` of the body, so lid and seat cover the bowl only
    seat: bool = False
    tank_depth: float = 0.18
    tank_height: float = 0.22
    seat_thickness: float = 0.025
    seat_ring: float = 0.06  # width of the seat's rim
    body_color: tuple[float, float, float, float] = (0.80, 0.80, 0.82, 1.0)
    door_color: tuple[float, float, float, float] = (0.55, 0.58, 0.62, 1.0)
    handle_color: tuple[float, float, float, float] = (0.15, 0.15, 0.17, 1.0)

    def __post_init__(self) -> None:
        if len(self.size) != 3 or min(self.size) <= 0:
            raise ValueError(f"HingedSpec.size must be three positive lengths, got {self.size!r}")
        if self.hinge not in HINGES:
            raise ValueError(f"HingedSpec.hinge must be one of {HINGES}, got {self.hinge!r}")
        if not 10 <= self.limit_deg <= 170:
            raise ValueError(f"HingedSpec.limit_deg must be in [10, 170], got {self.limit_deg}")
        if self.handle_shape not in ("bar", "knob"):
            raise ValueError(f"HingedSpec.handle_shape must be bar or knob, got {self.handle_shape!r}")
        if self.seat and self.hinge != "back_top":
            raise ValueError(f"HingedSpec.seat needs a back_top hinge (a lid over the seat), got {self.hinge!r}")
        if self.seat and not 0 < self.tank_depth < self.size[0] / 2:
            raise ValueError(f"HingedSpec.tank_depth must be in (0, depth/2 = {self.size[0] / 2}), "
                             f"got {self.tank_depth}")

    @property
    def thickness(self) -> float:
        return self.lid_thickness if self.lid_thickness is not None else self.door_thickness

    @property
    def limit(self) -> float:
        return float(np.deg2rad(self.limit_deg))

    @property
    def main_part(self) -> str:
        """The part every hinged object has: ``lid`` (back_top hinge) or ``door``."""
        return "lid" if self.hinge == "back_top" else "door"

    @property
    def parts(self) -> tuple[str, ...]:
        """Hinged parts in build order (the seat, when there is one, under the lid)."""
        return ("seat", "lid") if self.seat else (self.main_part,)

    def _part(self, part: str | None) -> str:
        part = part or self.main_part
        if part not in self.parts:
            raise ValueError(f"HingedSpec has no hinged part {part!r} (it has {list(self.parts)})")
        return part

    def panel(self, part: str | None = None) -> tuple[float, float, float, float]:
        """(hinge x, depth, bottom z, thickness) of a back_top part when shut, body frame."""
        part = self._part(part)
        d, _, h = self.size
        top = self.plinth_height + h
        if not self.seat:
            return -d / 2, d, top, self.thickness
        x0 = -d / 2 + self.tank_depth
        if part == "seat":
            return x0, d / 2 - x0, top, self.seat_thickness
        # the lid's hinge a seat's thickness further back: a raised seat's back edge swings behind
        # its hinge line, where it would meet the lid's (the solver resolves the overlap by throwing
        # both down)
        x1 = x0 - self.seat_thickness
        return x1, d / 2 - x1, top + self.seat_thickness, self.thickness

    def to_dict(self) -> dict:
        return asdict(self)

    # ------------------------------------------------------------------ geometry
    def joint_pose(self, part: str | None = None) -> sapien.Pose:
        """The hinge's joint frame of ``part`` (default: the main part) in the body frame (x along
        the axis, +angle opens)."""
        d, w, h = self.size
        z0, z1 = self.plinth_height, self.plinth_height + h
        if self.hinge == "left":  # axis +z... turned so a positive angle swings the free edge out
            p, rot = [d / 2, w / 2, (z0 + z1) / 2], Rotation.from_euler("y", -90, degrees=True)
        elif self.hinge == "right":
            p, rot = [d / 2, -w / 2, (z0 + z1) / 2], Rotation.from_euler("y", 90, degrees=True)
        elif self.hinge == "bottom":
            p, rot = [d / 2, 0.0, z0], Rotation.from_euler("z", 90, degrees=True)
        else:  # back_top
            x0, _, bottom, _ = self.panel(part)
            p, rot = [x0, 0.0, bottom], Rotation.from_euler("z", -90, degrees=True)
        x, y, z, wq = rot.as_quat()
        return sapien.Pose(p, [wq, x, y, z])

    def door_box(self, part: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Centre (in the joint frame) and half size of the closed door/lid panel (the seat's
        outline)."""
        world_center, half = self._closed_door_in_body(part)
        jp = self.joint_pose(part)
        center = (jp.inv() * sapien.Pose(world_center)).p
        rot = jp.to_transformation_matrix()[:3, :3]
        half_local = np.abs(rot.T @ half)
        return np.asarray(center), half_local

    def _closed_door_in_body(self, part: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        d, w, h = self.size
        t, z0 = self.thickness, self.plinth_height
        if self.hinge in ("left", "right", "bottom"):
            return np.array([d / 2 + t / 2, 0.0, z0 + h / 2]), np.array([t / 2, w / 2, h / 2])
        x0, depth, bottom, t = self.panel(part)
        return np.array([x0 + depth / 2, 0.0, bottom + t / 2]), np.array([depth / 2, w / 2, t / 2])

    def handle_in_body(self, part: str | None = None) -> np.ndarray:
        """Grasp point of the closed part's handle, body frame: near the free edge, off the face
        (the seat has no handle: the middle of its front edge)."""
        d, w, h = self.size
        t, z0, s = self.thickness, self.plinth_height, self.handle_standoff
        if self.hinge == "left":
            return np.array([d / 2 + t + s, -w / 2 + 0.06, z0 + h / 2])
        if self.hinge == "right":
            return np.array([d / 2 + t + s, w / 2 - 0.06, z0 + h / 2])
        if self.hinge == "bottom":
            return np.array([d / 2 + t + s, 0.0, z0 + h - 0.05])
        _, _, bottom, t = self.panel(part)
        if self._part(part) == "seat":
            return np.array([d / 2, 0.0, bottom + t / 2])
        return np.array([d / 2 + s, 0.0, bottom + t / 2])  # lid: a tab off the front edge


def _box(builder, half, pose: sapien.Pose, color, density: float = 400.0) -> None:
    builder.add_box_collision(pose=pose, half_size=list(half), density=density)
    builder.add_box_visual(pose=pose, half_size=list(half), material=sapien.render.RenderMaterial(base_color=color))


def build_hinged(scene, spec: HingedSpec, name: str = "hinged", initial_pose: sapien.Pose | None = None):
    """Build the object; links ``body`` and ``door`` (joint ``door_joint``), or ``lid`` (``lid_joint``)
    for lids, and with ``spec.seat`` also ``seat`` (``seat_joint``) under the lid.

    The root is fixed. Returns the ManiSkill ``Articulation``.
    """
    d, w, h = spec.size
    t, z0 = spec.wall_thickness, spec.plinth_height
    builder = scene.create_articulation_builder()
    builder.initial_pose = initial_pose or sapien.Pose()
    body = builder.create_link_builder()
    body.set_name("body")
    c = spec.body_color
    if z0 > 0:
        _box(body, [d / 2, w / 2, z0 / 2], sapien.Pose([0, 0, z0 / 2]), c)
    _box(body, [d / 2, w / 2, t / 2], sapien.Pose([0, 0, z0 + t / 2]), c)  # floor of the cavity
    _box(body, [t / 2, w / 2, h / 2], sapien.Pose([-d / 2 + t / 2, 0, z0 + h / 2]), c)  # back
    for side in (-1, 1):
        _box(body, [d / 2, t / 2, h / 2], sapien.Pose([0, side * (w / 2 - t / 2), z0 + h / 2]), c)
    if spec.hinge != "back_top":  # a lid is the top; a door leaves the top to the body
        _box(body, [d / 2, w / 2, t / 2], sapien.Pose([0, 0, z0 + h - t / 2]), c)
    else:
        _box(body, [t / 2, w / 2, h / 2], sapien.Pose([d / 2 - t / 2, 0, z0 + h / 2]), c)  # front wall
    if spec.seat:
        _build_cistern(body, spec)
    for part in spec.parts:
        _build_part(builder, body, spec, part)
    obj = builder.build(name=name, fix_root_link=True)
    if spec.holds_angle and spec.hinge in ("bottom", "back_top"):
        for part in spec.parts:
            obj.links_map[part].disable_gravity = True
    return obj


def _build_cistern(body, spec: HingedSpec) -> None:
    """A toilet's deck behind the hinge and its cistern, set back from the hinge so that the lid
    standing at its limit (leaning back) clears it."""
    d, w, h = spec.size
    top, x0 = spec.plinth_height + h, -d / 2 + spec.tank_depth
    t, c = spec.wall_thickness, spec.body_color
    _box(body, [spec.tank_depth / 2, w / 2, t / 2], sapien.Pose([-d / 2 + spec.tank_depth / 2, 0, top - t / 2]), c)
    lean = np.tan(np.deg2rad(max(spec.limit_deg - 90.0, 0.0)))
    clearance = spec.tank_height * lean + spec.thickness + spec.seat_thickness + 0.02
    depth = x0 - clearance - (-d / 2)
    if depth < 0.03:
        raise ValueError(f"HingedSpec.tank_depth {spec.tank_depth} leaves no room for a cistern behind a lid "
                         f"opening to {spec.limit_deg}°")
    _box(body, [depth / 2, w / 2, spec.tank_height / 2],
         sapien.Pose([-d / 2 + depth / 2, 0, top + spec.tank_height / 2]), c)


def _build_part(builder, body, spec: HingedSpec, part: str) -> None:
    """One hinged link: its panel (a ring for the seat) and, but for the seat, its handle."""
    link = builder.create_link_builder(body)
    link.set_name(part)
    link.set_joint_name(f"{part}_joint")
    jp = spec.joint_pose(part)
    link.set_joint_properties("revolute", limits=[[0.0, spec.limit]], pose_in_parent=jp, pose_in_child=sapien.Pose(),
                              friction=spec.joint_friction, damping=spec.joint_damping)
    center, half = spec.door_box(part)
    if part == "seat":  # a rim of width ``seat_ring`` round the bowl's opening
        r = spec.seat_ring / 2
        rims = [(center + [half[0] - r, 0, 0], [r, half[1], half[2]]),
                (center - [half[0] - r, 0, 0], [r, half[1], half[2]])]
        rims += [(center + [0, s * (half[1] - r), 0], [half[0] - 2 * r, r, half[2]]) for s in (-1, 1)]
        for c_, h_ in rims:
            _box(link, np.abs(h_), sapien.Pose(c_), spec.door_color, density=300.0)
        return
    _box(link, half, sapien.Pose(center), spec.door_color, density=300.0)
    # the handle, defined in the body frame then moved into the part's (joint) frame: a bar runs
    # along the free edge (vertical on side-hinged doors, across on ovens and lids); a stem joins
    # it to the panel along the front normal
    rot = jp.inv().to_transformation_matrix()[:3, :3]
    hs, s_off = spec.handle_thickness / 2, spec.handle_standoff
    length = spec.handle_length / 2 if spec.handle_shape == "bar" else spec.handle_length / 4
    bar_half = np.array([hs, hs, length]) if spec.hinge in ("left", "right") else np.array([hs, length, hs])
    grip = spec.handle_in_body(part)
    stem_center, stem_half = grip - np.array([s_off / 2, 0, 0]), np.array([s_off / 2, hs * 0.6, hs * 0.6])
    for center_b, half_b in ((grip, bar_half), (stem_center, stem_half)):
        _box(link, np.abs(rot) @ half_b, sapien.Pose((jp.inv() * sapien.Pose(center_b)).p), spec.handle_color)
