"""Long-horizon chains (L4): open an articulated part, pick a rigid item, place it inside, maybe close.

``ArtiChainDrawer-v1`` chains on a drawer cabinet (the item goes into the opened drawer's tray),
``ArtiChainHinged-v1`` on a hinged object with a lid (the item goes into the body's cavity). Both
are the short-horizon scene of the same object plus one procedural item on the floor in front of
the robot, and judge every step with its own versioned predicate:

* ``open`` / ``close``: the part's joint predicate (``prismatic_open@1``, ``revolute_closed@1``, …);
* ``pick``: ``item_lifted@1`` (held 3 cm above where it rested);
* ``place``: ``item_in_part@1`` (centre inside the receptacle's box, released).

The whole task succeeds when, at the end, the item is in the receptacle and the part is in the
state the chain's last articulated step asked for (open for open-pick-place, shut when the chain
ends with ``close``). That pair of predicates and their versions is the chain's predicate key,
stored with every episode.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sapien
import torch
from mani_skill.utils.registration import register_env
from mani_skill.utils.structs.pose import Pose

from artibench.envs.assets.items import ItemSpec, build_item
from artibench.envs.predicates import get_predicate
from artibench.envs.tasks.drawer import ArtiOpenDrawerEnv
from artibench.envs.tasks.hinged import ArtiOpenHingedEnv

PRIMITIVES = ("open", "pick", "place", "close")
ITEM_PREDICATES = {"pick": "item_lifted@1", "place": "item_in_part@1"}
#: the item when none is given: ArtiBench-S's toy block
DEFAULT_ITEMS = ({"id": "toy_block", "shape": "box", "size": [0.05, 0.05, 0.05]},)
#: the lidded object when none is given: ArtiBench-S's box, its front 0.475 m from the base
DEFAULT_LIDDED = {"size": [0.35, 0.45, 0.22], "hinge": "back_top", "limit_deg": 110, "handle_shape": "knob"}


def check_chain(steps) -> tuple[str, ...]:
    """Validate a chain: it opens first, picks then places, and may close last."""
    steps = tuple(str(s) for s in steps)
    if steps not in (("open", "pick", "place"), ("open", "pick", "place", "close")):
        raise ValueError(f"chain_steps must be open, pick, place[, close]; got {list(steps)}")
    return steps


@dataclass(frozen=True)
class ChainPredicate:
    """The whole chain's success: ``final`` (the part's state) and ``item_in_part@1`` at the end.

    Calling it on a joint state applies the part's predicate (what the verifier and the recorder's
    ``open_fraction`` read); ``key`` names every step's predicate with its version.
    """

    steps: dict
    final: str

    @property
    def key(self) -> str:
        return "chain@1(" + ",".join(f"{k}={v}" for k, v in self.steps.items()) + f";final={self.final})"

    def __call__(self, qpos: torch.Tensor, q_max: torch.Tensor) -> dict[str, torch.Tensor]:
        return get_predicate(self.final)(qpos, q_max)


class ChainMixin:
    """Adds the item, the per-step predicates and the chain's evaluation to an articulated scene.

    Args (on top of the scene's):
        items: one item, ``{"id": str, "shape": ..., "size": [...]}`` (``ItemSpec`` fields).
        chain_steps: ``open, pick, place`` or ``open, pick, place, close``.
        item_xy: where the item rests (world x, y, m; default the scene's ``ITEM_XY``),
            ``item_xy_noise`` the uniform spread about it,
            ``item_yaw`` the spread of its yaw (rad, ±).
    """

    OPEN_KEY = CLOSE_KEY = ""
    ITEM_XY = (0.36, -0.30)  # where the item rests by default (world x, y)

    def __init__(self, *args, items: list | None = None, chain_steps=("open", "pick", "place"),
                 item_xy=None, item_xy_noise=(0.04, 0.05), item_yaw: float = np.pi / 2, **kwargs):
        items = list(DEFAULT_ITEMS) if items is None else items
        if not items or len(items) != 1:
            raise ValueError(f"items: a chain moves exactly one item, got {items!r}")
        item = dict(items[0])
        self.item_id = str(item.pop("id", "item"))
        self.item_spec = ItemSpec(**{k: tuple(v) if isinstance(v, list) else v for k, v in item.items()})
        self.chain_steps = check_chain(chain_steps)
        self.item_xy = tuple(float(v) for v in (self.ITEM_XY if item_xy is None else item_xy))
        self.item_xy_noise = tuple(float(v) for v in item_xy_noise)
        self.item_yaw = float(item_yaw)
        self.step_keys = {"open": self.OPEN_KEY, **ITEM_PREDICATES}
        if self.chain_steps[-1] == "close":
            self.step_keys["close"] = self.CLOSE_KEY
        self.part_predicates = {k: get_predicate(self.step_keys[k]) for k in ("open", "close") if k in self.step_keys}
        self.item_predicates = {k: get_predicate(v) for k, v in ITEM_PREDICATES.items()}
        final = self.step_keys[self.chain_steps[-1] if self.chain_steps[-1] == "close" else "open"]
        kwargs.pop("predicate", None)
        super().__init__(*args, predicate=self.OPEN_KEY, initial_open_fraction=0.0, **kwargs)
        self.predicate = ChainPredicate(dict(self.step_keys), final)

    # ------------------------------------------------------------------ scene
    def _load_scene(self, options: dict):
        super()._load_scene(options)
        self.item = build_item(self.scene, self.item_spec, name=f"item_{self.item_id}",
                               initial_pose=sapien.Pose([self.item_xy[0], self.item_xy[1], self.item_spec.half_height]))

    def _initialize_episode(self, env_idx: torch.Tensor, options: dict):
        super()._initialize_episode(env_idx, options)
        b = len(env_idx)
        rng = self._batched_episode_rng[env_idx]
        x = self.item_xy[0] + rng.uniform(-self.item_xy_noise[0], self.item_xy_noise[0])
        y = self.item_xy[1] + rng.uniform(-self.item_xy_noise[1], self.item_xy_noise[1])
        yaw = rng.uniform(-self.item_yaw, self.item_yaw)
        p = np.stack([x, y, np.full(b, self.item_spec.half_height)], axis=-1)
        q = np.stack([np.cos(yaw / 2), np.zeros(b), np.zeros(b), np.sin(yaw / 2)], axis=-1)
        self.item.set_pose(Pose.create_from_pq(p=torch.tensor(p, dtype=torch.float32),
                                               q=torch.tensor(q, dtype=torch.float32)))
        self.item.set_linear_velocity(torch.zeros((b, 3)))
        self.item.set_angular_velocity(torch.zeros((b, 3)))
        self.item_rest_z = torch.full((b,), self.item_spec.half_height)

    # ------------------------------------------------------------------ receptacle (per object kind)
    def receptacle_pose(self) -> Pose:
        """Batched world pose of the frame the receptacle box is given in."""
        raise NotImplementedError

    def receptacle_box(self) -> tuple[np.ndarray, np.ndarray]:
        """(low, high) corners of the receptacle, in ``receptacle_pose``'s frame."""
        raise NotImplementedError

    def place_target(self) -> np.ndarray:
        """World point (3,) where the item's centre should come to rest: on the receptacle's floor."""
        raise NotImplementedError

    def item_in_receptacle_frame(self) -> torch.Tensor:
        """(B, 3) the item centre in the receptacle's frame."""
        return (self.receptacle_pose().inv() * self.item.pose).p

    # ------------------------------------------------------------------ evaluation
    def evaluate(self) -> dict[str, torch.Tensor]:
        q = self.cabinet.get_qpos()[:, self.target_qidx]
        q_max = torch.full_like(q, self.joint_limit)
        part = {k: p(q, q_max) for k, p in self.part_predicates.items()}
        grasped = self.agent.is_grasping(self.item)
        lifted = self.item_predicates["pick"](self.item.pose.p[:, 2] - self.item_rest_z, grasped)["success"]
        low, high = (torch.tensor(v, dtype=torch.float32) for v in self.receptacle_box())
        placed = self.item_predicates["place"](self.item_in_receptacle_frame(), low, high, grasped)["success"]
        final = part["close"] if "close" in part else part["open"]
        ok_release = part["open"]["success"] | (part["close"]["success"] if "close" in part else False)
        return {
            "success": placed & final["success"], "open_fraction": part["open"]["open_fraction"],
            "step_open": part["open"]["success"], "step_pick": lifted, "step_place": placed,
            "step_close": part["close"]["success"] if "close" in part else torch.zeros_like(placed),
            # the recorder's slip rule: letting go of the part once it is where a step wanted it is no slip
            "release_ok": ok_release, "drawer_qpos": q,
        }


@register_env("ArtiChainDrawer-v1", max_episode_steps=800)
class ArtiChainDrawerEnv(ChainMixin, ArtiOpenDrawerEnv):
    """
    **Task Description:**
    Open drawer ``drawer_index`` of a procedural cabinet, pick the item lying on the floor in front
    of the robot, put it into the opened drawer, and (``chain_steps`` ending in ``close``) push the
    drawer shut.

    **Randomizations:**
    As ``ArtiOpenDrawer-v1`` (cabinet position and yaw, arm joint noise, distractors), plus the
    item's position (``item_xy ± item_xy_noise``) and yaw (``± item_yaw``).

    **Success Conditions:**
    ``item_in_part@1`` on the drawer's tray and the drawer open (``prismatic_open@1``) or, for a
    chain that closes, shut (``prismatic_closed@1``), at the end.
    """

    OPEN_KEY, CLOSE_KEY = "prismatic_open@1", "prismatic_closed@1"

    def _tray(self) -> tuple[float, float, float, float]:
        s = self.cabinet_spec
        t = s.wall_thickness
        return (t, (s.width - 2 * t - 2 * s.gap) / 2, s.drawer_height - t / 2 - 2 * s.gap, s.depth - 2 * t - s.gap)

    def receptacle_pose(self) -> Pose:
        return self.target_link.pose

    def receptacle_box(self) -> tuple[np.ndarray, np.ndarray]:
        t, half_w, inner_h, tray_d = self._tray()
        return (np.array([-tray_d + t, -(half_w - t), -inner_h / 2 + t]), np.array([-t, half_w - t, inner_h / 2]))

    def place_target(self) -> np.ndarray:
        """The middle of the drawer's pulled-out part of the tray, on its floor."""
        t, _, inner_h, _ = self._tray()
        q = float(self.cabinet.get_qpos()[0, self.target_qidx])
        local = sapien.Pose([-t - max(q - 2 * t, 0.0) / 2, 0.0, -inner_h / 2 + t])
        return (self.target_link.pose.sp * local).p


@register_env("ArtiChainHinged-v1", max_episode_steps=800)
class ArtiChainHingedEnv(ChainMixin, ArtiOpenHingedEnv):
    """
    **Task Description:**
    Open the lid of a procedural box-like object (box, toolbox, bin) or the door of an oven, a
    microwave or a cabinet, pick the item lying on the floor, put it into the body's cavity
    (dropped in through the lid's opening, carried in through the door's), and (``chain_steps``
    ending in ``close``) shut the lid or door.

    **Randomizations:**
    As ``ArtiOpenHinged-v1``, plus the item's position and yaw.

    **Success Conditions:**
    ``item_in_part@1`` on the body's cavity and the part open (``revolute_open@1``) or, for a chain
    that closes, shut (``revolute_closed@1``), at the end.
    """

    OPEN_KEY, CLOSE_KEY = "revolute_open@1", "revolute_closed@1"
    # further aside than beside a drawer cabinet: a box's front corner stands at x ≈ 0.44 m,
    # y ≈ -0.3 m, where the hand and the wrist camera struck it picking the apple (measured)
    ITEM_XY = (0.34, -0.42)
    #: the hinges a chain can put an item in through: a lid's top opening, a door's front one
    OPENINGS = {"back_top": "top", "bottom": "front", "left": "front", "right": "front"}
    #: an item put in through a door comes to rest this far behind the door's plane (m): the middle
    #: of an oven's front half is beyond the arm's reach on some seeds (docs/TUNING.md, "Chains")
    INSIDE_DOOR = 0.08
    #: ... behind a side door's plane: the microwave's cavity is 0.27 m high at 0.81–1.19 m from the
    #: base, where a hand holding the item deeper in leaves the arm's reach; the item's centre must be
    #: 1.5 cm in, behind the front wall (docs/TUNING.md, "Chains")
    INSIDE_SIDE_DOOR = 0.035
    #: beside an oven, further aside and nearer the base: the open door reaches 0.5 m toward the
    #: arm, and the arm reaching down for an item nearer it presses the door or meets its edge with
    #: the forearm (docs/TUNING.md, "Chains")
    FRONT_ITEM_XY = (0.20, -0.58)
    #: beside a side door, on its free edge's side (y mirrored for a right hinge): the open door
    #: stands between its hinge side and the opening, so an item on the hinge side is carried round it
    SIDE_ITEM_XY = (0.34, 0.42)
    #: through a side door, the item goes in this far (m) off the opening's middle toward the free
    #: edge: the door, open 60 %, stands 7 cm beside the middle 25 cm in front of a microwave
    #: (docs/TUNING.md, "Chains")
    SIDE_SHIFT = 0.12

    def __init__(self, *args, hinged: dict | None = None, cabinet_x: float = 0.65, **kwargs):
        hinged = dict(DEFAULT_LIDDED) if hinged is None else hinged
        hinge = hinged.get("hinge", "left")
        if hinge not in self.OPENINGS:
            raise ValueError(f"hinged.hinge: a chain puts its item in through a lid or a door "
                             f"({sorted(self.OPENINGS)}), got {hinge!r}")
        self.opening = self.OPENINGS[hinge]
        # the free edge's side of a side door, body y (the body faces the robot: world y is mirrored)
        self._side = {"left": -1.0, "right": 1.0}.get(hinge, 0.0)
        if kwargs.get("item_xy") is None and self.opening == "front":
            x, y = self.SIDE_ITEM_XY if self._side else self.FRONT_ITEM_XY
            kwargs["item_xy"] = (x, -self._side * y) if self._side else (x, y)
        super().__init__(*args, hinged=hinged, cabinet_x=cabinet_x, **kwargs)

    def receptacle_pose(self) -> Pose:
        return self.cabinet.pose

    def receptacle_box(self) -> tuple[np.ndarray, np.ndarray]:
        """The cavity inside the walls, from its floor to the rim (a lid) or the ceiling (a door)."""
        s = self.hinged_spec
        (d, w, h), t, z0 = s.size, s.wall_thickness, s.plinth_height
        top = z0 + h if self.opening == "top" else z0 + h - t
        return np.array([-d / 2 + t, -w / 2 + t, z0 + t]), np.array([d / 2 - t, w / 2 - t, top])

    def place_target(self) -> np.ndarray:
        """The middle of the cavity's front half, on its floor: the open lid leans over the back
        half; through a door, the front half is the nearer."""
        s = self.hinged_spec
        inside = self.INSIDE_SIDE_DOOR if self._side else self.INSIDE_DOOR
        x = s.size[0] / 4 - s.wall_thickness / 2 if self.opening == "top" else s.size[0] / 2 - inside
        local = [x, self._side * self.SIDE_SHIFT, s.plinth_height + s.wall_thickness]
        return (self.cabinet.pose.sp * sapien.Pose(local)).p

    def mouth(self) -> tuple[np.ndarray, np.ndarray]:
        """World centre of the front opening (the door's plane, mid-height; off the middle toward a
        side door's free edge by ``SIDE_SHIFT``) and its outward normal."""
        s = self.hinged_spec
        (d, _, h), z0 = s.size, s.plinth_height
        pose = self.cabinet.pose.sp
        local = [d / 2, self._side * self.SIDE_SHIFT, z0 + h / 2]
        return (pose * sapien.Pose(local)).p, pose.to_transformation_matrix()[:3, 0]
