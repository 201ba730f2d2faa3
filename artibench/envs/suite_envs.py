"""From a suite variation to a simulated scene: which env, which kwargs, which expert.

A registry keyed by (category asset, primitive) turns each supported variation into the same
``TaskSpec`` that pipelines run. A variation without a simulator yet is an explicit
``UnsupportedVariation`` naming what is missing, never a silent skip.
"""

from __future__ import annotations

import re
from collections.abc import Callable

import numpy as np

from artibench.datasets.suite import Suite, Variation
from artibench.datasets.tasks import TaskSpec


class UnsupportedVariation(ValueError):
    """The variation cannot be simulated yet; the message says why."""


SimBuilder = Callable[[Suite, Variation], TaskSpec]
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
    asset = suite.category_of(variation).asset
    if len(task.steps) != 1:
        raise UnsupportedVariation(f"variation {variation.id!r}: long-horizon chains are not simulated yet")
    key = (asset, task.steps[0].primitive)
    if key not in SIMULATORS:
        raise UnsupportedVariation(
            f"variation {variation.id!r}: no simulator yet for asset {asset!r} with primitive {key[1]!r} "
            f"(supported: {sorted(SIMULATORS)})"
        )
    return SIMULATORS[key](suite, variation)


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


def _drawer_spec(suite: Suite, v: Variation, env_id: str, expert: str, primitive: str) -> TaskSpec:
    inst = suite.instances[v.instance]
    placement = suite.placements[v.placement]
    kwargs = {
        "cabinet": dict(inst.params),  # CabinetSpec fields, validated when the env is built
        "drawer_index": _drawer_index(inst.part(v.part).joint),
        "placement_xy": list(placement.xy),
        "placement_yaw": float(np.deg2rad(placement.yaw_deg)),
        "distractors": placement.distractors,
    }
    return TaskSpec(task=v.task, variation=v.id, level=v.level, env_id=env_id, env_kwargs=kwargs,
                    instructions=v.instructions, expert=expert, primitive=primitive, articulation="prismatic",
                    instance=v.instance, part=v.part, category=inst.category)


@register_simulator("drawer_cabinet", "open")
def _open_drawer(suite: Suite, v: Variation) -> TaskSpec:
    return _drawer_spec(suite, v, "ArtiOpenDrawer-v1", "drawer_ik@1", "open")


@register_simulator("drawer_cabinet", "close")
def _close_drawer(suite: Suite, v: Variation) -> TaskSpec:
    return _drawer_spec(suite, v, "ArtiCloseDrawer-v1", "drawer_close_ik@1", "close")


HINGED_JOINTS = {"left": "door_joint", "right": "door_joint", "bottom": "door_joint", "back_top": "lid_joint"}


@register_simulator("hinged_box", "close")
def _close_hinged(suite: Suite, v: Variation) -> TaskSpec:
    inst = suite.instances[v.instance]
    hinge = inst.params.get("hinge", "left")
    joint = inst.part(v.part).joint
    if joint != HINGED_JOINTS.get(hinge):
        raise UnsupportedVariation(f"variation {v.id!r}: the hinged builder has no joint {joint!r} "
                                   f"(it builds {HINGED_JOINTS.get(hinge)!r} for a {hinge!r} hinge)")
    if hinge == "bottom":
        raise UnsupportedVariation(f"variation {v.id!r}: closing a bottom-hinged door is not scripted yet")
    if hinge == "back_top":
        # measured: PhysX joint friction does not hold a lid against gravity, so an open lid falls
        # shut by itself (the physics gate's rest check fails); a holding hinge is still to build
        raise UnsupportedVariation(f"variation {v.id!r}: lids are not simulated yet (an open lid falls shut)")
    placement = suite.placements[v.placement]
    params = {k: x for k, x in inst.params.items() if k != "seat"}
    # a lid opened past ~45° turns its outer face away from the arm; doors start wider
    # a door 0.55 m or wider opened 40 % can start inside the arm's space (measured: the fridge)
    width = float(params.get("size", [0, 0.5, 0])[1])
    start = 0.4 if width < 0.55 else 0.25
    kwargs = {"hinged": params, "initial_open_fraction": start,
              "placement_xy": list(placement.xy),
              "placement_yaw": float(np.deg2rad(placement.yaw_deg)), "distractors": placement.distractors}
    return TaskSpec(task=v.task, variation=v.id, level=v.level, env_id="ArtiCloseHinged-v1", env_kwargs=kwargs,
                    instructions=v.instructions, expert="hinge_push@1", primitive="close", articulation="revolute",
                    instance=v.instance, part=v.part, category=inst.category)
