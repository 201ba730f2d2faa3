"""Articulated categories as generators: one per category, its instances as parameter sets.

A suite's category names its ``asset``. Three assets are the builders themselves
(``drawer_cabinet``, ``hinged_box``, ``rigid_item``: an instance gives every builder field it
changes). Every other asset is a category generator registered here. It takes the few parameters
that tell one instance of its category from another (a filing cabinet's drawer count and width, a
safe's size), and fixes what makes the category what it is: proportions, handle style, hinge side,
opening angle and colours. It returns the builder and the full builder parameters.

Every generator builds on the two procedural builders. So its instances have the joint types those
builders make: drawers (prismatic) and one hinged door or lid (side-, bottom- or top-back-hinged,
and a toilet's seat under its lid). Double doors, a dishwasher's rack and a roll-up door are not
built yet (docs/SUITE.md, "ArtiBench").

Sizes are held to what the part experts were tuned on (docs/TUNING.md, "Scenes"): a lid opened by
the pull expert no deeper than 0.4 m with its front edge no higher than 0.5 m, a drawer cabinet no
deeper than 0.42 m.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

#: the procedural builders (``envs/assets``) an instance's parameters finally go to
BUILDERS = ("drawer_cabinet", "hinged_box", "rigid_item")

Colour = tuple[float, float, float, float]


@dataclass(frozen=True)
class Generator:
    """A category generator: ``make(**instance params)`` gives the ``builder``'s parameters."""

    name: str
    builder: str
    domain: str
    make: Callable[..., dict]


GENERATORS: dict[str, Generator] = {}


def register_generator(name: str, builder: str, domain: str) -> Callable[[Callable[..., dict]], Callable[..., dict]]:
    if builder not in BUILDERS:
        raise ValueError(f"generator {name!r}: builder {builder!r} is not one of {BUILDERS}")

    def wrap(fn: Callable[..., dict]) -> Callable[..., dict]:
        if name in GENERATORS or name in BUILDERS:
            raise ValueError(f"generator {name!r} is registered twice")
        GENERATORS[name] = Generator(name, builder, domain, fn)
        return fn

    return wrap


def expand(asset: str, params: dict) -> tuple[str, dict]:
    """The builder and its parameters for an instance of ``asset`` with ``params``.

    Raises:
        ValueError: an unknown asset, or a parameter its generator does not take (named).
    """
    if asset in BUILDERS:
        return asset, dict(params)
    if asset not in GENERATORS:
        raise ValueError(f"asset {asset!r} is neither a builder {BUILDERS} nor a category generator "
                         f"({sorted(GENERATORS)})")
    gen = GENERATORS[asset]
    try:
        return gen.builder, gen.make(**params)
    except TypeError as exc:  # an unknown keyword: name it as the suite spells it
        raise ValueError(f"asset {asset!r}: {exc}".replace(f"{gen.make.__name__}() ", "")) from None


def _rgba(rgb: tuple[float, float, float]) -> list[float]:
    return [*map(float, rgb), 1.0]


# ------------------------------------------------------------------------------ drawer units
def _drawers(n: int, width: float, depth: float, drawer_height: float, handle: str, body: tuple, front: tuple,
             **extra) -> dict:
    handle_length = 0.04 if handle == "knob" else round(min(0.5 * width, width - 0.08), 3)
    return {"n_drawers": int(n), "width": width, "depth": depth, "drawer_height": drawer_height,
            "handle_shape": handle, "handle_length": handle_length, "body_color": _rgba(body),
            "drawer_color": _rgba(front), **extra}


@register_generator("filing_cabinet", "drawer_cabinet", "office")
def filing_cabinet(n_drawers: int = 3, width: float = 0.42, drawer_height: float = 0.15,
                   color: tuple = (0.55, 0.57, 0.60)) -> dict:
    """Tall letter drawers in a steel body, bar handles."""
    return _drawers(n_drawers, width, 0.42, drawer_height, "bar", color, (0.70, 0.72, 0.74), plinth_height=0.20)


@register_generator("desk_pedestal", "drawer_cabinet", "office")
def desk_pedestal(n_drawers: int = 3, width: float = 0.44, drawer_height: float = 0.13,
                  handle: str = "bar", color: tuple = (0.62, 0.45, 0.30)) -> dict:
    """The drawer stack under a desk top: wooden, shallow drawers."""
    return _drawers(n_drawers, width, 0.40, drawer_height, handle, color, (0.70, 0.53, 0.37))


@register_generator("organizer", "drawer_cabinet", "office")
def organizer(n_drawers: int = 3, width: float = 0.34, color: tuple = (0.85, 0.85, 0.80)) -> dict:
    """A desk organiser on a stand: small drawers with knobs."""
    return _drawers(n_drawers, width, 0.30, 0.13, "knob", color, (0.95, 0.95, 0.92), joint_limit=0.22)


@register_generator("tool_chest", "drawer_cabinet", "tool")
def tool_chest(n_drawers: int = 4, width: float = 0.60, color: tuple = (0.70, 0.10, 0.10)) -> dict:
    """A roller tool chest: many shallow, wide drawers with long bars."""
    return _drawers(n_drawers, width, 0.40, 0.13, "bar", color, (0.78, 0.15, 0.12), plinth_height=0.22,
                    handle_color=[0.75, 0.75, 0.78, 1.0])


@register_generator("parts_cabinet", "drawer_cabinet", "tool")
def parts_cabinet(n_drawers: int = 3, width: float = 0.36, color: tuple = (0.20, 0.35, 0.60)) -> dict:
    """A workbench parts cabinet: small drawers with knobs."""
    return _drawers(n_drawers, width, 0.32, 0.13, "knob", color, (0.85, 0.75, 0.20), joint_limit=0.22)


@register_generator("kitchen_drawers", "drawer_cabinet", "kitchen")
def kitchen_drawers(n_drawers: int = 3, width: float = 0.60, drawer_height: float = 0.13,
                    color: tuple = (0.92, 0.92, 0.90)) -> dict:
    """A kitchen base unit of pan drawers, long bar handles."""
    return _drawers(n_drawers, width, 0.40, drawer_height, "bar", color, (0.95, 0.95, 0.93))


@register_generator("dresser", "drawer_cabinet", "storage")
def dresser(n_drawers: int = 3, width: float = 0.64, drawer_height: float = 0.14,
            color: tuple = (0.50, 0.33, 0.20)) -> dict:
    """A chest of drawers for clothes: wide, deep drawers."""
    return _drawers(n_drawers, width, 0.40, drawer_height, "bar", color, (0.58, 0.40, 0.25))


# ------------------------------------------------------------------------------ hinged objects
def _hinged(size: tuple, hinge: str, limit_deg: float, handle: str, body: tuple, door: tuple, **extra) -> dict:
    return {"size": [float(s) for s in size], "hinge": hinge, "limit_deg": float(limit_deg), "handle_shape": handle,
            "body_color": _rgba(body), "door_color": _rgba(door), **extra}


@register_generator("dishwasher", "hinged_box", "kitchen")
def dishwasher(width: float = 0.58, height: float = 0.50, color: tuple = (0.85, 0.86, 0.88)) -> dict:
    """A front door hinged at its bottom edge that falls open to level, a bar along its top."""
    return _hinged((0.50, width, height), "bottom", 90, "bar", color, (0.75, 0.76, 0.78), handle_length=0.30)


@register_generator("toaster_oven", "hinged_box", "kitchen")
def toaster_oven(width: float = 0.46, height: float = 0.26, color: tuple = (0.20, 0.20, 0.22)) -> dict:
    """A small oven on the counter: a glass-front door hinged at its bottom."""
    return _hinged((0.36, width, height), "bottom", 90, "bar", color, (0.35, 0.30, 0.28), plinth_height=0.40)


@register_generator("washing_machine", "hinged_box", "kitchen")
def washing_machine(width: float = 0.56, height: float = 0.56, hinge: str = "left",
                    color: tuple = (0.95, 0.95, 0.96)) -> dict:
    """A front loader: a square door on a side hinge, a knob handle."""
    return _hinged((0.52, width, height), hinge, 110, "knob", color, (0.70, 0.75, 0.80))


@register_generator("wall_cabinet", "hinged_box", "kitchen")
def wall_cabinet(width: float = 0.45, height: float = 0.50, hinge: str = "right",
                 color: tuple = (0.93, 0.90, 0.82)) -> dict:
    """A cupboard hung above the counter: shallow, one side door, a bar handle."""
    return _hinged((0.34, width, height), hinge, 110, "bar", color, (0.88, 0.84, 0.74), plinth_height=0.45)


@register_generator("bread_box", "hinged_box", "kitchen")
def bread_box(width: float = 0.40, height: float = 0.18, color: tuple = (0.70, 0.50, 0.30)) -> dict:
    """A bread bin on the counter: a lid hinged at the back, a knob at its front."""
    return _hinged((0.26, width, height), "back_top", 110, "knob", color, (0.62, 0.44, 0.26))


@register_generator("kettle", "hinged_box", "kitchen")
def kettle(width: float = 0.20, height: float = 0.22, color: tuple = (0.80, 0.80, 0.82)) -> dict:
    """A kettle's flip lid on its square body (the lid is the part; the spout is not modelled)."""
    return _hinged((0.20, width, height), "back_top", 100, "knob", color, (0.25, 0.25, 0.27))


@register_generator("wardrobe", "hinged_box", "storage")
def wardrobe(width: float = 0.60, height: float = 1.10, hinge: str = "left",
             color: tuple = (0.60, 0.42, 0.28)) -> dict:
    """A tall clothes cupboard: one full-height side door, a bar handle (double doors are not built)."""
    return _hinged((0.50, width, height), hinge, 110, "bar", color, (0.66, 0.47, 0.31), plinth_height=0.05,
                   handle_length=0.20)


@register_generator("safe", "hinged_box", "storage")
def safe(size: float = 0.36, hinge: str = "right", color: tuple = (0.25, 0.27, 0.30)) -> dict:
    """A cube with thick walls and a heavy side door, a knob handle."""
    return _hinged((size, 1.2 * size, size), hinge, 100, "knob", color, (0.30, 0.32, 0.35), wall_thickness=0.03,
                   door_thickness=0.04)


@register_generator("storage_bench", "hinged_box", "storage")
def storage_bench(width: float = 0.70, height: float = 0.40, color: tuple = (0.55, 0.60, 0.50)) -> dict:
    """A long bench whose seat is a lid hinged at the back."""
    return _hinged((0.34, width, height), "back_top", 100, "bar", color, (0.60, 0.66, 0.55), handle_length=0.20)


@register_generator("chest", "hinged_box", "storage")
def chest(width: float = 0.56, height: float = 0.22, color: tuple = (0.45, 0.28, 0.15)) -> dict:
    """A wooden chest on a low stand: a lid hinged at the back, a bar at its front."""
    return _hinged((0.30, width, height), "back_top", 110, "bar", color, (0.52, 0.33, 0.18))


@register_generator("suitcase", "hinged_box", "storage")
def suitcase(width: float = 0.50, height: float = 0.14, color: tuple = (0.15, 0.25, 0.45)) -> dict:
    """A suitcase lying flat: a shallow shell and a lid hinged along its back."""
    return _hinged((0.34, width, height), "back_top", 110, "knob", color, (0.18, 0.30, 0.52))


@register_generator("cooler", "hinged_box", "storage")
def cooler(width: float = 0.46, height: float = 0.38, color: tuple = (0.20, 0.45, 0.75)) -> dict:
    """A cool box on the floor: a thick insulated lid hinged at the back."""
    return _hinged((0.32, width, height), "back_top", 100, "knob", color, (0.95, 0.95, 0.95), door_thickness=0.03)


@register_generator("mailbox", "hinged_box", "storage")
def mailbox(width: float = 0.36, height: float = 0.28, color: tuple = (0.15, 0.35, 0.20)) -> dict:
    """A letter box on a post: a front flap hinged at its bottom."""
    return _hinged((0.34, width, height), "bottom", 90, "bar", color, (0.18, 0.40, 0.24), plinth_height=0.40)


@register_generator("printer", "hinged_box", "office")
def printer(width: float = 0.42, height: float = 0.18, color: tuple = (0.90, 0.90, 0.90)) -> dict:
    """A printer's scanner lid, hinged at the back, thin (the paper tray is not built)."""
    return _hinged((0.34, width, height), "back_top", 100, "knob", color, (0.30, 0.30, 0.32), lid_thickness=0.015)


@register_generator("tool_cabinet", "hinged_box", "tool")
def tool_cabinet(width: float = 0.50, height: float = 0.80, hinge: str = "left",
                 color: tuple = (0.30, 0.30, 0.33)) -> dict:
    """A steel cabinet for tools: one side door, a bar handle."""
    return _hinged((0.40, width, height), hinge, 110, "bar", color, (0.45, 0.45, 0.48), plinth_height=0.10)
