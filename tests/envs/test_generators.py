"""Category generators: each makes valid builder parameters, refuses what it does not take, and
builds in ManiSkill with the parts its category has."""

import pytest

from artibench.datasets.suite import load_suite
from artibench.envs.assets.cabinet import CabinetSpec
from artibench.envs.assets.generators import BUILDERS, GENERATORS, expand
from artibench.envs.assets.hinged import HingedSpec
from artibench.envs.factory import make_env
from artibench.envs.suite_envs import UnsupportedVariation, builder_params, task_spec_for

SPECS = {"drawer_cabinet": CabinetSpec, "hinged_box": HingedSpec}
ARTIBENCH = load_suite("artibench")


@pytest.mark.parametrize("name", sorted(GENERATORS))
def test_every_generator_makes_a_valid_spec_of_its_builder(name):
    builder, params = expand(name, {})
    assert builder == GENERATORS[name].builder
    spec = SPECS[builder](**{k: tuple(v) if isinstance(v, list) else v for k, v in params.items()})
    assert spec.to_dict()  # the builder accepted every field


def test_the_builders_pass_their_parameters_through():
    params = {"n_drawers": 2, "width": 0.5}
    assert expand("drawer_cabinet", params) == ("drawer_cabinet", params)
    assert set(BUILDERS) == {"drawer_cabinet", "hinged_box", "rigid_item"}


def test_an_unknown_parameter_or_asset_is_named():
    with pytest.raises(ValueError, match=r"asset 'safe': got an unexpected keyword argument 'sise'"):
        expand("safe", {"sise": 0.3})
    with pytest.raises(ValueError, match="asset 'sofa' is neither a builder"):
        expand("sofa", {})


def test_an_instance_with_bad_parameters_is_an_unsupported_variation_naming_it():
    v = ARTIBENCH.variations["open_tool_chest/tool_chest/top"]
    inst = ARTIBENCH.instances[v.instance]
    broken = {**ARTIBENCH.instances, v.instance: type(inst)(inst.id, inst.category, {"drawers": 9}, inst.parts)}
    suite = type(ARTIBENCH)(**{**ARTIBENCH.__dict__, "instances": broken})
    with pytest.raises(UnsupportedVariation, match=r"instance 'tool_chest': asset 'tool_chest'.*'drawers'"):
        task_spec_for(suite, v)


def test_a_generated_instance_differs_from_its_category_default_only_where_it_says():
    wide = builder_params(ARTIBENCH, "tool_chest_wide")[1]
    default = builder_params(ARTIBENCH, "tool_chest")[1]
    assert {k for k in wide if wide[k] != default[k]} == {"width", "handle_length"}


@pytest.mark.parametrize("vid, links", [
    ("open_tool_chest/tool_chest/top", {"body", "drawer_0", "drawer_1", "drawer_2", "drawer_3"}),
    ("open_cooler/cooler_blue/lid", {"body", "lid"}),
    ("close_safe/safe_black/door", {"body", "door"}),
])
def test_a_generated_scene_builds_with_its_parts(vid, links):
    env = make_env(task_spec_for(ARTIBENCH, ARTIBENCH.variations[vid]), obs_mode="state_dict")
    env.reset(seed=2**30 + 3)
    try:
        assert {link.name for link in env.unwrapped.cabinet.links} == links
    finally:
        env.close()
