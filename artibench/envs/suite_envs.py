"""From a suite variation to a simulated scene: which env, which kwargs, which expert.

A registry keyed by (category asset, primitive) turns each supported variation into the same
``TaskSpec`` that pipelines run. A variation without a simulator yet is an explicit
``UnsupportedVariation`` naming what is missing, never a silent skip.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Callable

import numpy as np

from artibench.datasets.suite import Suite, Variation
from artibench.datasets.tasks import TaskSpec
from artibench.envs.assets.cabinet import CabinetSpec
from artibench.envs.assets.generators import expand
from artibench.envs.assets.hinged import HingedSpec
from artibench.envs.scenery import check_scenery


class UnsupportedVariation(ValueError):
    """The variation cannot be simulated yet; the message says why."""


SimBuilder = Callable[[Suite, Variation], TaskSpec]
#: the "primitive" key of a long-horizon task's simulator (a chain of primitives on one object)
CHAIN = "chain"
SIMULATORS: dict[tuple[str, str], SimBuilder] = {}


def register_simulator(asset: str, primitive: str) -> Callable[[SimBuilder], SimBuilder]:
    def wrap(fn: SimBuilder) -> SimBuilder:
        SIMULATORS[(asset, primitive)] = fn
        return fn

    return wrap


def task_spec_for(suite: Suite, variation: Variation) -> TaskSpec:
    """The runnable spec of ``variation``.

    Raises:
        UnsupportedVariation: no simulator for its asset/primitive, or a multi-step task.
    """
    task = suite.tasks[variation.task]
    builder, _ = builder_params(suite, variation.instance)
    key = (builder, task.steps[0].primitive if len(task.steps) == 1 else CHAIN)
    if key not in SIMULATORS:
        raise UnsupportedVariation(
            f"variation {variation.id!r}: no simulator yet for asset {builder!r} with primitive {key[1]!r} "
            f"(supported: {sorted(SIMULATORS)})"
        )
    spec = SIMULATORS[key](suite, variation)
    domain = suite.category_of(variation).domain
    if domain in suite.scenery:  # the room of the object's domain, where the suite gives one
        try:
            check_scenery(suite.scenery[domain], f"suite scenery for domain {domain!r}:")
        except ValueError as exc:
            raise UnsupportedVariation(f"variation {variation.id!r}: {exc}") from None
        spec = dataclasses.replace(spec, env_kwargs={**spec.env_kwargs, "scenery": suite.scenery[domain]})
    return spec


def builder_params(suite: Suite, instance: str) -> tuple[str, dict]:
    """The procedural builder of ``instance`` and its full parameters: its category's generator
    applied to the instance's parameters (``envs/assets/generators.py``).

    Raises:
        UnsupportedVariation: the generator refuses the parameters (the message names the instance).
    """
    inst = suite.instances[instance]
    try:
        return expand(suite.categories[inst.category].asset, inst.params)
    except ValueError as exc:
        raise UnsupportedVariation(f"instance {instance!r}: {exc}") from None


def supported(suite: Suite, variation: Variation) -> bool:
    try:
        task_spec_for(suite, variation)
    except UnsupportedVariation:
        return False
    return True


def _drawer_index(joint: str) -> int:
    m = re.fullmatch(r"drawer_(\d+)_joint", joint)
    if not m:
        raise UnsupportedVariation(f"drawer cabinet joint {joint!r} is not 'drawer_<k>_joint'")
    return int(m.group(1))


#: a drawer cabinet at least this wide (m) stands with its centre at ``WIDE_CABINET_X`` to be opened:
#: yawed, a long cabinet's front corner meets the open fingers of the arm's rest pose and throws
#: its bottom drawer out at the first step, which the physics gate refuses (docs/TUNING.md, "Scenes")
WIDE_CABINET, WIDE_CABINET_X = 0.7, 1.0
#: (category, placement) → where the category's drawer cabinets stand (centre x, m) to be opened,
#: each measured on 50 seeds (docs/TUNING.md, "Scenes"): the arm's rest pose touched them at reset
#: and moved a drawer at the first step, at 0.95 m; where they stand now, on none of the 50:
#: - a filing cabinet's bottom handle (0.265–0.28 m up, 0.42 m deep body) sits at the height of the
#:   rest pose's wrist camera (0.25 m up, 0.66 m out): 1–9 seeds per instance, up to 11 mm, and the
#:   physics gate refused the tall instance;
#: - yawed 20° (the ``novel`` placement), the long bars of the kitchen drawers and the tool chest
#:   (0.30 m) swing 5 cm toward the arm: 2 and 1 seeds, one drawer thrown 27 cm out. The tool chest
#:   stands at 0.975 m: at 1.0 its top drawer (0.68 m up) left the arm's reach on 3 seeds (47/50
#:   against 49/50). ArtiBench-S's cabinets there, with shorter bars, were touched on none: 0.95 m
CATEGORY_OPEN_X = {("filing_cabinet", "train"): 1.0, ("filing_cabinet", "novel"): 1.0,
                   ("kitchen_drawers", "novel"): 1.0, ("tool_chest", "novel"): 0.975}


def _drawer_spec(suite: Suite, v: Variation, env_id: str, expert: str, primitive: str) -> TaskSpec:
    inst = suite.instances[v.instance]
    _, params = builder_params(suite, v.instance)
    placement = suite.placements[v.placement]
    kwargs = {
        "cabinet": params,  # CabinetSpec fields, validated when the env is built
        "drawer_index": _drawer_index(inst.part(v.part).joint),
        "placement_xy": list(placement.xy),
        "placement_yaw": float(np.deg2rad(placement.yaw_deg)),
        "distractors": placement.distractors,
    }
    if primitive == "open" and env_id == "ArtiOpenDrawer-v1":
        if float(params.get("width", 0)) >= WIDE_CABINET:
            kwargs["cabinet_x"] = WIDE_CABINET_X
        elif (inst.category, v.placement) in CATEGORY_OPEN_X:
            kwargs["cabinet_x"] = CATEGORY_OPEN_X[inst.category, v.placement]
    return TaskSpec(task=v.task, variation=v.id, level=v.level, env_id=env_id, env_kwargs=kwargs,
                    instructions=v.instructions, expert=expert, primitive=primitive, articulation="prismatic",
                    instance=v.instance, part=v.part, category=inst.category)


@register_simulator("drawer_cabinet", "open")
def _open_drawer(suite: Suite, v: Variation) -> TaskSpec:
    # one wrist mode in every demo of a task (drawer_ik@1 split them in two: a policy averaged them)
    return _drawer_spec(suite, v, "ArtiOpenDrawer-v1", "drawer_ik@3", "open")


#: (category, primitive) → the expert version that replaces the one its joint and geometry choose,
#: each measured on 50 seeds of the category's variations (docs/TUNING.md, "Experts"):
#: - the dishwasher's door slipped out of ``hinge_pull@2``'s fingers as it fell open (26–47/50);
#:   ``hinge_pull@3`` approaches 45° down, not 30°, and holds it (49–50/50). Neutral on the oven's
#:   door (16/16 either way), which keeps @2 as ArtiBench-S has it;
#: - a wall cabinet's door hangs from 0.45 m up: ``hinge_push@3``'s press at 0.65 m left the arm's
#:   reach near the end of its arc (40–46/50); ``hinge_push@5`` presses at 0.55 m (49–50/50);
#: - a filing cabinet's bottom drawer slipped out of ``drawer_close_ik@3``'s fingers (46–48/50);
#:   ``drawer_close_ik@4``, approached 20°, held all its drawers (49–50/50)
CATEGORY_EXPERT = {("dishwasher", "open"): "hinge_pull@3", ("wall_cabinet", "close"): "hinge_push@5",
                   ("filing_cabinet", "close"): "drawer_close_ik@4"}
#: a drawer whose centre stands this high (m) or higher is pushed shut by ``drawer_close_ik@4``, its
#: hand approaching 20° downward instead of 35°: from a 4-drawer unit's top drawer (0.68 m), the
#: steeper hand's push left the arm's reach (docs/TUNING.md, "Experts"). ArtiBench-S's drawers are
#: all lower (0.55 m at most)
HIGH_DRAWER = 0.6


@register_simulator("drawer_cabinet", "close")
def _close_drawer(suite: Suite, v: Variation) -> TaskSpec:
    spec = _drawer_spec(suite, v, "ArtiCloseDrawer-v1", "drawer_close_ik@3", "close")
    expert = CATEGORY_EXPERT.get((suite.instances[v.instance].category, "close")) or (
        "drawer_close_ik@4" if _drawer_z(v, spec) >= HIGH_DRAWER else spec.expert)
    return dataclasses.replace(spec, expert=expert)


def _drawer_z(v: Variation, spec: TaskSpec) -> float:
    """The height of the centre of the variation's drawer (m)."""
    try:
        return CabinetSpec(**spec.env_kwargs["cabinet"]).drawer_center_z(spec.env_kwargs["drawer_index"])
    except (TypeError, ValueError) as exc:
        raise UnsupportedVariation(f"variation {v.id!r}: instance {v.instance!r} params: {exc}") from None


#: where the object's front face stands (world x, m) by hinge. Side doors keep the body centre at
#: 1.0 m; an opening oven door swings 0.4 m toward the arm; a lid is grasped (open) or pressed
#: (close) near its front edge, which must be near enough for the Panda to follow its arc
#: (docs/TUNING.md, "Scenes")
FRONT_X = {"bottom": 0.725, "back_top": 0.475}
#: a side-hinged object in a chain: its body centre (world x, m; the close tasks' default) and its
#: offset toward its hinge's side (world y, m): the door swung open then stands further from the
#: line along which the arm reaches into the opening, so the forearm misses the open door's edge
#: putting the item in (docs/TUNING.md, "Scenes")
SIDE_DOOR_X, SIDE_DOOR_Y = 1.0, 0.15
#: a lidded body at least this tall (m) stands on the floor, as trash cans, bins and toilets do;
#: smaller ones (box, laptop, toolbox) stand on a block at the height of a low table; a tall one
#: on a block puts its lid beyond the pull expert's arc (docs/TUNING.md, "Scenes")
LID_FLOOR_HEIGHT = 0.35
#: lids whose front edge stands higher than this (m) or that are deeper are beyond the pull expert's arc
#: (docs/TUNING.md, "Scenes")
LID_OPEN_MAX_HEIGHT, LID_OPEN_MAX_DEPTH = 0.5, 0.4
#: a lid (or seat) whose front edge starts higher than this (m) is pressed shut with the hand tilted
#: (``hinge_push_tilted@1``): a straight-down hand does not reach it, and a tilted hand's fingertips
#: slide off a thin lid lower down (docs/TUNING.md, "Scenes")
LID_PRESS_MAX_HEIGHT = 0.55
#: a lid (not a seat) whose front edge starts higher than this (m) is pressed shut with the hand
#: tilted, near its front edge (``hinge_push_tilted@2``): the bread box's small lid, its edge at
#: 0.55 m, pressed straight down: 33/50 (the pre-push pose out of reach); tilted, 16/16. The laptop's
#: lid (0.44 m) is pressed straight down (docs/TUNING.md, "Experts")
LID_TILT_HEIGHT = 0.5


#: the pull that opens a side door, by its hinge, both approached 45° about the bar: the Panda's
#: wrist flex (joint 6) has a one-sided range, so mirror-image doors need hands that are not mirror
#: images. The fingers toward the free edge (@4) suit a left hinge; turned away from it (@3), a right
#: one (each the other way round: 24–50/50 and 6–11/12; docs/TUNING.md, "Experts")
SIDE_DOOR_PULL = {"left": "hinge_pull_side@4", "right": "hinge_pull_side@3"}


def _hinged_params(v: Variation, params: dict) -> tuple[dict, HingedSpec]:
    """The instance's parameters as the builder takes them, and the spec they make (errors name
    the variation)."""
    params = dict(params)
    size = params.get("size", HingedSpec.size)
    if params.get("hinge") == "back_top" and "plinth_height" not in params and float(size[2]) >= LID_FLOOR_HEIGHT:
        params["plinth_height"] = 0.0
    try:
        spec = HingedSpec(**{k: tuple(x) if isinstance(x, list) else x for k, x in params.items()})
    except (TypeError, ValueError) as exc:
        raise UnsupportedVariation(f"variation {v.id!r}: instance {v.instance!r} params: {exc}") from None
    return params, spec


def _check_lid_reach(v: Variation, spec: HingedSpec, part: str) -> None:
    if spec.hinge != "back_top":
        return
    _, depth, bottom, _ = spec.panel(part)  # bottom: where the shut lid lies
    if bottom > LID_OPEN_MAX_HEIGHT or depth > LID_OPEN_MAX_DEPTH:
        raise UnsupportedVariation(
            f"variation {v.id!r}: opening a lid {depth:.2f} m deep at {bottom:.2f} m height is not scripted "
            f"yet (the pull expert reaches lids up to {LID_OPEN_MAX_DEPTH} m deep at {LID_OPEN_MAX_HEIGHT} m)")


#: a lid to be closed starts open at least this fraction of its range (its closing must be a motion)
LID_MIN_OPEN_FRACTION = 0.2


def _lid_fraction(bottom: float, depth: float, limit: float, frac: float) -> float:
    """How far a lid to be pressed shut starts open: ``frac``, or less where ``frac`` would raise its
    front edge above the straight press's reach (``LID_PRESS_MAX_HEIGHT``), down to
    ``LID_MIN_OPEN_FRACTION``. The tilted press was tuned on the toilet's seat, a ring; at the
    seat's 60 % of the depth it failed on lids opened 40 % (0 of 4 on each lid of the generated
    categories), and the lids are pressed at 80 % (``hinge_push_tilted@2``) from this lower start."""
    reach = np.arcsin(np.clip((LID_PRESS_MAX_HEIGHT - bottom) / depth, 0.0, 1.0)) / limit
    return float(round(max(LID_MIN_OPEN_FRACTION, min(frac, reach)), 3))


def _hinged_spec(suite: Suite, v: Variation, primitive: str) -> TaskSpec:
    inst = suite.instances[v.instance]
    params, spec = _hinged_params(v, builder_params(suite, v.instance)[1])
    hinge, joint = spec.hinge, inst.part(v.part).joint
    joints = {f"{p}_joint": p for p in spec.parts}
    if joint not in joints:
        raise UnsupportedVariation(f"variation {v.id!r}: the hinged builder has no joint {joint!r} "
                                   f"(it builds {sorted(joints)} for a {hinge!r} hinge)")
    depth, width, height = spec.size
    if primitive == "close" and hinge == "bottom":
        raise UnsupportedVariation(f"variation {v.id!r}: closing a bottom-hinged door is not scripted yet")
    if primitive == "open":
        _check_lid_reach(v, spec, joints[joint])
    placement = suite.placements[v.placement]
    kwargs = {"hinged": params, "placement_xy": list(placement.xy),
              "placement_yaw": float(np.deg2rad(placement.yaw_deg)), "distractors": placement.distractors}
    if joints[joint] != spec.main_part:
        kwargs["part"] = joints[joint]
    if hinge in FRONT_X:
        kwargs["cabinet_x"] = FRONT_X[hinge] + depth / 2
    if primitive == "close":
        # a door 0.55 m or wider opened 40 % can start inside the arm's space (the fridge's does)
        kwargs["initial_open_fraction"] = frac = 0.4 if width < 0.55 else 0.25
        # a side door's pre-push move is routed round the door where the direct move strikes it
        # (side doors' closing plans already hold one wrist mode per task; a lid's needs its finger axis fixed)
        env_id, expert = "ArtiCloseHinged-v1", "hinge_push@3" if hinge in ("left", "right") else "hinge_push@4"
        expert = CATEGORY_EXPERT.get((inst.category, primitive), expert)
        if hinge == "back_top":
            _, lid_depth, bottom, _ = spec.panel(joints[joint])
            if joints[joint] == "lid" and bottom + lid_depth * np.sin(frac * spec.limit) > LID_PRESS_MAX_HEIGHT:
                kwargs["initial_open_fraction"] = frac = _lid_fraction(bottom, lid_depth, spec.limit, frac)
            edge = bottom + lid_depth * np.sin(frac * spec.limit)
            if joints[joint] == "lid" and edge > LID_TILT_HEIGHT:
                expert = "hinge_push_tilted@2"
            elif edge > LID_PRESS_MAX_HEIGHT:
                expert = "hinge_push_tilted@1"
    else:
        # one wrist mode per task, as drawer_ik@3; a side door's hand turns with it (the grasp holds)
        env_id = "ArtiOpenHinged-v1"
        expert = CATEGORY_EXPERT.get((inst.category, primitive)) or SIDE_DOOR_PULL.get(hinge, "hinge_pull@2")
    return TaskSpec(task=v.task, variation=v.id, level=v.level, env_id=env_id, env_kwargs=kwargs,
                    instructions=v.instructions, expert=expert, primitive=primitive, articulation="revolute",
                    instance=v.instance, part=v.part, category=inst.category)


@register_simulator("hinged_box", "close")
def _close_hinged(suite: Suite, v: Variation) -> TaskSpec:
    return _hinged_spec(suite, v, "close")


@register_simulator("hinged_box", "open")
def _open_hinged(suite: Suite, v: Variation) -> TaskSpec:
    return _hinged_spec(suite, v, "open")


# ---------------------------------------------------------------------------- long-horizon chains
def _chain_spec(suite: Suite, v: Variation, base: TaskSpec) -> TaskSpec:
    """The chain env over ``base`` (the object's short-horizon scene): its items and steps added."""
    steps = [st.primitive for st in suite.tasks[v.task].steps]
    if steps not in (["open", "pick", "place"], ["open", "pick", "place", "close"]):
        raise UnsupportedVariation(f"variation {v.id!r}: no chain expert for the steps {steps}")
    if len(v.items) != 1:
        raise UnsupportedVariation(f"variation {v.id!r}: a chain moves one item, the variation names {list(v.items)}")
    items = [{"id": i, **suite.instances[i].params} for i in v.items]
    env_id = "ArtiChainDrawer-v1" if base.articulation == "prismatic" else "ArtiChainHinged-v1"
    kwargs = {k: x for k, x in base.env_kwargs.items() if k not in ("initial_open_fraction",)}
    kwargs.update(items=items, chain_steps=steps)
    return TaskSpec(task=v.task, variation=v.id, level=v.level, env_id=env_id, env_kwargs=kwargs,
                    instructions=v.instructions, expert="chain@1", primitive="+".join(steps),
                    articulation=base.articulation, instance=v.instance, part=v.part, category=base.category)


@register_simulator("drawer_cabinet", CHAIN)
def _drawer_chain(suite: Suite, v: Variation) -> TaskSpec:
    spec = _chain_spec(suite, v, _drawer_spec(suite, v, "ArtiOpenDrawer-v1", "drawer_ik@1", "open"))
    # the placing hand leans further and lets go nearer the base to reach above it
    high = _drawer_z(v, spec) >= HIGH_DRAWER
    return dataclasses.replace(spec, expert="chain@3") if high else spec


@register_simulator("hinged_box", CHAIN)
def _hinged_chain(suite: Suite, v: Variation) -> TaskSpec:
    base = _hinged_spec(suite, v, "open")
    hinge = base.env_kwargs["hinged"].get("hinge", "left")
    if hinge in ("left", "right"):  # the chain env's default x is a lid's; a left hinge is at world -y
        base.env_kwargs.update(cabinet_x=SIDE_DOOR_X, cabinet_y=SIDE_DOOR_Y * (1.0 if hinge == "right" else -1.0))
    return _chain_spec(suite, v, base)
