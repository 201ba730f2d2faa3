"""Domain scenery: each room builds as static furniture, stands clear of everything a task moves,
and is where the paper-scale suite puts its domains' scenes (ArtiBench-S keeps the bare floor)."""

import inspect
import math

import pytest

from artibench.datasets.suite import load_suite
from artibench.envs.factory import make_env
from artibench.envs.registry import ENVS
from artibench.envs.scenery import BACK_X, SCENERY, SIDE_Y, check_scenery
from artibench.envs.suite_envs import builder_params, task_spec_for

FULL, SMALL = load_suite("artibench"), load_suite("artibench-s")


def _default(cls, name):
    for klass in cls.__mro__:
        params = inspect.signature(klass.__init__).parameters if "__init__" in klass.__dict__ else {}
        if name in params and params[name].default is not inspect.Parameter.empty:
            return params[name].default
    raise KeyError(name)


def test_every_object_at_its_furthest_placement_stays_clear_of_the_furniture():
    backs, sides = [], []
    for v in FULL.variations.values():
        spec = task_spec_for(FULL, v)
        x = spec.env_kwargs.get("cabinet_x", _default(ENVS[spec.env_id], "cabinet_x"))
        y = abs(spec.env_kwargs.get("cabinet_y", 0.0))
        builder, p = builder_params(FULL, v.instance)
        depth, width = (p["depth"], p["width"]) if builder == "drawer_cabinet" else p["size"][:2]
        reach = math.hypot(depth / 2, width / 2)  # the footprint's half-diagonal: any yaw
        noise = FULL.placements[v.placement].xy
        backs.append(x + noise[0] + reach)
        sides.append(y + noise[1] + reach)
    assert max(backs) < BACK_X and max(sides) < SIDE_Y
    # the sixth distractor's furthest spot: 0.60 + 2 × 0.2 m beside an object 0.08 m off centre, 5 cm wide
    assert 0.60 + 0.4 + 0.08 + 0.05 < SIDE_Y


def test_the_paper_scale_suite_builds_each_domain_in_its_room_and_artibench_s_on_the_floor():
    assert FULL.scenery == {"kitchen": "kitchen", "storage": "storage", "office": "office", "tool": "tool"}
    assert SMALL.scenery == {}
    v = FULL.variations["open_dishwasher/dishwasher/door"]
    assert task_spec_for(FULL, v).env_kwargs["scenery"] == "kitchen"
    assert all("scenery" not in task_spec_for(SMALL, v).env_kwargs for v in SMALL.variations.values())


def test_an_unknown_scenery_is_named():
    with pytest.raises(ValueError, match="scenery 'garage' is not one of"):
        check_scenery("garage")


@pytest.mark.parametrize("name", sorted(SCENERY))
def test_each_room_builds_static_and_the_scene_rests(name):
    vid = {"kitchen": "open_bread_box/bread_box/lid", "storage": "open_chest/chest/lid",
           "office": "open_printer/printer/lid", "tool": "open_tool_chest/tool_chest/top"}[name]
    spec = task_spec_for(FULL, FULL.variations[vid])
    assert spec.env_kwargs["scenery"] == name
    env = make_env(spec, obs_mode="state_dict")
    try:
        env.reset(seed=2**30 + 1)
        u = env.unwrapped
        assert len(u.scenery) == len(SCENERY[name]()) > 5
        names = {a.name for a in u.scenery}
        assert all(n.startswith(f"scenery_{name}_") for n in names)
        # nothing touches the room: no contact of a scenery piece with anything that moves
        env.step(None)
        for contact in u.scene.sub_scenes[0].get_contacts():
            pair = {contact.bodies[0].entity.name, contact.bodies[1].entity.name}
            assert not (pair & names), pair
    finally:
        env.close()
