"""Versioned success predicates.

A predicate is named ``<name>@<version>``; the pair is stored with every episode, so a change of
threshold is a new version and old episodes keep the meaning they were judged with.
Predicates are pure functions of joint state (batched torch tensors), so they can be re-evaluated
on stored data.
"""

from __future__ import annotations

from collections.abc import Callable

import torch

Predicate = Callable[[torch.Tensor, torch.Tensor], dict[str, torch.Tensor]]
PREDICATES: dict[str, Predicate] = {}


def register_predicate(key: str) -> Callable[[Predicate], Predicate]:
    """Register a predicate under ``name@version``."""
    if "@" not in key:
        raise ValueError(f"predicate key must be 'name@version', got {key!r}")

    def wrap(fn: Predicate) -> Predicate:
        if key in PREDICATES:
            raise ValueError(f"predicate {key!r} is already registered")
        fn.key = key  # type: ignore[attr-defined]
        PREDICATES[key] = fn
        return fn

    return wrap


def get_predicate(key: str) -> Predicate:
    """Look up a registered predicate, with a message listing the known ones."""
    try:
        return PREDICATES[key]
    except KeyError:
        raise ValueError(f"unknown success predicate {key!r}; known: {sorted(PREDICATES)}") from None


#: fraction of the joint range a prismatic part must travel to count as open (version 1)
PRISMATIC_OPEN_FRACTION = 0.5


@register_predicate("prismatic_open@1")
def prismatic_open_v1(qpos: torch.Tensor, q_max: torch.Tensor) -> dict[str, torch.Tensor]:
    """A drawer is open when it has slid out by at least half of its travel.

    Args:
        qpos: (B,) joint displacement in metres (0 = closed).
        q_max: (B,) the joint's upper limit in metres.

    Returns:
        ``success`` (B,) bool and ``open_fraction`` (B,) float in [0, 1].
    """
    frac = torch.clamp(qpos / q_max, 0.0, 1.0)
    return {"success": frac >= PRISMATIC_OPEN_FRACTION, "open_fraction": frac}


#: fraction of the joint range under which a prismatic part counts as closed (version 1)
PRISMATIC_CLOSED_FRACTION = 0.05


@register_predicate("prismatic_closed@1")
def prismatic_closed_v1(qpos: torch.Tensor, q_max: torch.Tensor) -> dict[str, torch.Tensor]:
    """A drawer is closed when it is within 5 % of its travel from home (1.5 cm for 0.3 m).

    Args and returns as ``prismatic_open_v1``.
    """
    frac = torch.clamp(qpos / q_max, 0.0, 1.0)
    return {"success": frac <= PRISMATIC_CLOSED_FRACTION, "open_fraction": frac}


#: fraction of the joint range under which a revolute part counts as closed (version 1)
REVOLUTE_CLOSED_FRACTION = 0.08


@register_predicate("revolute_closed@1")
def revolute_closed_v1(qpos: torch.Tensor, q_max: torch.Tensor) -> dict[str, torch.Tensor]:
    """A door or lid is closed when within 8 % of its range from shut (8° for a 100° door).

    Args and returns as ``prismatic_open_v1`` (angles in radians).
    """
    frac = torch.clamp(qpos / q_max, 0.0, 1.0)
    return {"success": frac <= REVOLUTE_CLOSED_FRACTION, "open_fraction": frac}


#: fraction of the joint range a revolute part must swing to count as open (version 1; the same
#: share as a drawer's ``prismatic_open@1``)
REVOLUTE_OPEN_FRACTION = 0.5


@register_predicate("revolute_open@1")
def revolute_open_v1(qpos: torch.Tensor, q_max: torch.Tensor) -> dict[str, torch.Tensor]:
    """A door or lid is open when it has swung through at least half its range (45° of a 90° oven door).

    Args and returns as ``prismatic_open_v1`` (angles in radians).
    """
    frac = torch.clamp(qpos / q_max, 0.0, 1.0)
    return {"success": frac >= REVOLUTE_OPEN_FRACTION, "open_fraction": frac}


# ---------------------------------------------------------------------------- rigid items
# The long-horizon chains judge an item by its pose, not a joint: these take the item's state.

#: metres an item must rise above where it rested, held in the gripper, to count as picked (version 1)
ITEM_LIFT_M = 0.03


@register_predicate("item_lifted@1")
def item_lifted_v1(height_gain: torch.Tensor, grasped: torch.Tensor) -> dict[str, torch.Tensor]:
    """An item is picked when the gripper holds it (ManiSkill's ``is_grasping``) 3 cm or more above
    where it rested.

    Args:
        height_gain: (B,) the item centre's height above its resting height (m).
        grasped: (B,) bool.
    """
    return {"success": grasped & (height_gain >= ITEM_LIFT_M)}


@register_predicate("item_in_part@1")
def item_in_part_v1(local: torch.Tensor, low: torch.Tensor, high: torch.Tensor,
                    grasped: torch.Tensor) -> dict[str, torch.Tensor]:
    """An item is placed when its centre lies inside the receptacle's box (a drawer's tray, a box's
    cavity) and the gripper has let go of it.

    Args:
        local: (B, 3) the item centre in the receptacle's frame (m).
        low, high: (3,) the receptacle box's corners in that frame.
        grasped: (B,) bool.
    """
    inside = torch.all((local >= low) & (local <= high), dim=-1)
    return {"success": inside & ~grasped}
