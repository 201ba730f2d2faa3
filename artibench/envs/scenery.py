"""Domain scenery: the room around the articulated object, so that a domain is more than a label.

A suite may map each domain to a scenery (``scenery:`` in the suite file; ArtiBench-S has none and
its scenes are the bare floor). Each scenery builds static furniture with its own supporting
surfaces: a kitchen's counter and wall cupboards, a storage room's shelving, an office's desk and a
workshop's bench with its pegboard. Each also builds the domain's own clutter on those surfaces: jars
on the counter, boxes on the shelves, a monitor and books on the desk, tools on the bench.

Everything stands where no task reaches. Behind the object there is only the wall, at ``BACK_X``,
past every object's back at its furthest placement and yaw (1.49 m over ArtiBench's 480
variations, checked by tests/envs/test_scenery.py). The furniture stands beside, from ``SIDE_Y``
outward, past every object's side (0.55 m) and the sixth distractor's furthest spot (1.13 m). So
the arm, the object, the distractors and a chain's item never meet the scenery. It is static: it
fills the cameras' background, and the physics gate's rest check sees nothing move.
"""

from __future__ import annotations

from collections.abc import Callable

import sapien

#: world x of the back wall's front face, and |y| where the side furniture begins (m)
BACK_X, SIDE_Y = 1.95, 1.2
WALL_THICKNESS, WALL_HEIGHT, WALL_WIDTH = 0.05, 1.6, 4.0

Box = tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float, float]]
SCENERY: dict[str, Callable[[], list[Box]]] = {}


def register_scenery(name: str) -> Callable[[Callable[[], list[Box]]], Callable[[], list[Box]]]:
    def wrap(fn: Callable[[], list[Box]]) -> Callable[[], list[Box]]:
        SCENERY[name] = fn
        return fn

    return wrap


def check_scenery(name: str | None, field: str = "scenery") -> str | None:
    """``name`` if it is a registered scenery (or None for the bare floor); else ValueError naming ``field``."""
    if name is not None and name not in SCENERY:
        raise ValueError(f"{field} {name!r} is not one of {sorted(SCENERY)}")
    return name


def build_scenery(scene, name: str | None) -> list:
    """Build scenery ``name`` into a ManiSkill scene as static actors; none for ``None``."""
    actors = []
    for k, (center, half, color) in enumerate(SCENERY[check_scenery(name)]() if name else []):
        b = scene.create_actor_builder()
        b.add_box_collision(half_size=list(half))
        b.add_box_visual(half_size=list(half), material=sapien.render.RenderMaterial(base_color=list(color)))
        b.initial_pose = sapien.Pose(list(center))
        actors.append(b.build_static(name=f"scenery_{name}_{k}"))
    return actors


# ------------------------------------------------------------------------------ pieces
def _wall(color) -> Box:
    return ((BACK_X + WALL_THICKNESS / 2, 0.0, WALL_HEIGHT / 2), (WALL_THICKNESS / 2, WALL_WIDTH / 2,
                                                                   WALL_HEIGHT / 2), color)


def _slab(x: float, y: float, z_top: float, depth: float, width: float, thick: float, color) -> Box:
    """A horizontal board whose top is at ``z_top``."""
    return ((x, y, z_top - thick / 2), (depth / 2, width / 2, thick / 2), color)


def _block(x: float, y: float, z_bottom: float, size: tuple[float, float, float], color) -> Box:
    """A block standing on a surface at ``z_bottom``."""
    return ((x, y, z_bottom + size[2] / 2), tuple(s / 2 for s in size), color)


def _table(x: float, y: float, depth: float, width: float, height: float, top, legs) -> list[Box]:
    """A top on four legs."""
    out = [_slab(x, y, height, depth, width, 0.04, top)]
    for sx in (-1, 1):
        for sy in (-1, 1):
            out.append(_block(x + sx * (depth / 2 - 0.04), y + sy * (width / 2 - 0.04), 0.0,
                              (0.05, 0.05, height - 0.04), legs))
    return out


def _side(y_sign: float, y_extent: float) -> float:
    """The centre y of a piece ``y_extent`` wide that starts at ``SIDE_Y`` on side ``y_sign``."""
    return y_sign * (SIDE_Y + y_extent / 2)


# ------------------------------------------------------------------------------ the domains
@register_scenery("kitchen")
def kitchen() -> list[Box]:
    """A tiled wall, a run of base units with a worktop on either side, wall cupboards, and jars, a
    bread board and a kettle-sized block on the worktops."""
    wood, top, tile = (0.85, 0.82, 0.74, 1), (0.35, 0.33, 0.32, 1), (0.88, 0.90, 0.92, 1)
    out = [_wall(tile)]
    for s in (-1, 1):
        y = _side(s, 1.2)
        out += [_block(1.55, y, 0.0, (0.6, 1.2, 0.86), wood), _slab(1.55, y, 0.90, 0.64, 1.24, 0.04, top),
                _block(1.75, y, 1.35, (0.34, 1.2, 0.2), wood)]
        out += [_block(1.60, s * (SIDE_Y + 0.25), 0.90, (0.10, 0.10, 0.16), (0.80, 0.40, 0.20, 1)),
                _block(1.62, s * (SIDE_Y + 0.55), 0.90, (0.30, 0.20, 0.02), (0.65, 0.45, 0.25, 1)),
                _block(1.60, s * (SIDE_Y + 0.95), 0.90, (0.16, 0.16, 0.22), (0.75, 0.75, 0.78, 1))]
    return out


@register_scenery("storage")
def storage() -> list[Box]:
    """A plain wall and steel shelving on either side, with cartons and crates on its shelves."""
    wall, steel = (0.80, 0.78, 0.74, 1), (0.45, 0.47, 0.50, 1)
    carton, crate = (0.70, 0.55, 0.35, 1), (0.30, 0.45, 0.65, 1)
    out = [_wall(wall)]
    for s in (-1, 1):
        y = _side(s, 1.0)
        for post_y in (y - 0.48, y + 0.48):
            for post_x in (1.35, 1.85):
                out.append(_block(post_x, post_y, 0.0, (0.04, 0.04, 1.5), steel))
        for z in (0.05, 0.55, 1.05, 1.5):
            out.append(_slab(1.6, y, z, 0.54, 1.0, 0.03, steel))
        out += [_block(1.6, y - 0.25, 0.05, (0.40, 0.35, 0.30), carton),
                _block(1.6, y + 0.22, 0.55, (0.40, 0.45, 0.25), crate),
                _block(1.6, y - 0.2, 1.05, (0.35, 0.30, 0.30), carton)]
    return out


@register_scenery("office")
def office() -> list[Box]:
    """A painted wall, a desk with a monitor, books and a lamp on one side, and a bookcase on the other."""
    wall, desk, dark = (0.86, 0.88, 0.84, 1), (0.60, 0.45, 0.30, 1), (0.12, 0.12, 0.13, 1)
    out = [_wall(wall), *_table(1.55, _side(1, 1.4), 0.7, 1.4, 0.74, desk, dark)]
    y = _side(1, 1.4)
    out += [_block(1.70, y, 0.74, (0.18, 0.22, 0.02), dark), _block(1.74, y, 0.76, (0.03, 0.55, 0.34), dark),
            _block(1.45, y - 0.45, 0.74, (0.22, 0.16, 0.08), (0.20, 0.35, 0.60, 1)),
            _block(1.50, y + 0.50, 0.74, (0.12, 0.12, 0.40), (0.90, 0.85, 0.60, 1))]
    yb = _side(-1, 1.0)
    out += [_block(1.7, yb, 0.0, (0.4, 1.0, 1.4), desk)]
    out += [_block(1.48, yb - 0.3 + 0.3 * k, 0.45 * (k + 1), (0.04, 0.25, 0.28), c)
            for k, c in enumerate([(0.70, 0.20, 0.20, 1), (0.20, 0.50, 0.30, 1), (0.25, 0.30, 0.60, 1)])]
    return out


@register_scenery("tool")
def workshop() -> list[Box]:
    """A concrete wall with a pegboard, a heavy workbench with a vice and tools on one side, and a
    stack of tool cases on the other."""
    wall, bench, steel = (0.62, 0.62, 0.60, 1), (0.55, 0.40, 0.25, 1), (0.35, 0.36, 0.38, 1)
    y = _side(1, 1.6)
    out = [_wall(wall), _block(BACK_X - 0.01, y, 0.95, (0.02, 1.4, 0.6), (0.75, 0.62, 0.45, 1))]
    out += _table(1.55, y, 0.7, 1.6, 0.88, bench, steel)
    out += [_block(1.45, y - 0.55, 0.88, (0.14, 0.10, 0.10), steel),
            _block(1.50, y - 0.1, 0.88, (0.25, 0.03, 0.02), (0.75, 0.10, 0.10, 1)),
            _block(1.52, y + 0.3, 0.88, (0.20, 0.04, 0.03), (0.80, 0.65, 0.10, 1)),
            _block(1.55, y + 0.6, 0.88, (0.30, 0.18, 0.12), (0.20, 0.35, 0.60, 1))]
    yc = _side(-1, 0.6)
    out += [_block(1.6, yc, 0.0, (0.5, 0.6, 0.35), (0.75, 0.12, 0.10, 1)),
            _block(1.6, yc, 0.35, (0.45, 0.55, 0.3), (0.15, 0.15, 0.16, 1))]
    return out
