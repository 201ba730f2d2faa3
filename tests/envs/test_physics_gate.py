"""Every simulated variation of ArtiBench-S passes the physics gate; a broken scene does not."""

import dataclasses

import pytest

from artibench.datasets.suite import load_suite
from artibench.envs.physics_gate import PhysicsGateError, physics_gate, require_gate
from artibench.envs.suite_envs import UnsupportedVariation, supported, task_spec_for

SUITE = load_suite("artibench-s")
SIMULATED = [v.id for v in SUITE.variations.values() if supported(SUITE, v)]


def test_the_simulated_variations():
    assets = [SUITE.category_of(SUITE.variations[v]).asset for v in SIMULATED]
    # 6 train, 6 L0 test (with distractors), 3 L1, 2 L2, and 4 L4 chains (three store, one tidies and closes)
    assert assets.count("drawer_cabinet") == 21
    # closing side-hinged doors (3 train, 3 L0, 2 L2) and the laptop lid (train, L0); opening the
    # oven door and the box lid (train, L0 each); the trash can and toilet lids and the toilet seat
    # (L3); the toolbox, box, bin, oven, microwave and cabinet chains (L4)
    assert assets.count("hinged_box") == 27
    assert sum(SUITE.variations[v].level == "L4" for v in SIMULATED) == 14
    assert sum(SUITE.variations[v].level == "L3" for v in SIMULATED) == 3


@pytest.mark.parametrize("vid", SIMULATED)
def test_gate_passes(vid):
    v = SUITE.variations[vid]
    report = physics_gate(task_spec_for(SUITE, v), seed=11 if v.split == "train" else 2**30 + 11)
    assert report.passed, report.problems
    assert report.rest_drift_m < 1e-3 and report.max_penetration_m < 2e-3 and report.reachable


FULL = load_suite("artibench")
#: one variation of each category the paper-scale suite adds (the whole suite's gate:
#: ``python bench/suite_experts.py --suite artibench --gate``)
GENERATED = sorted({FULL.instances[v.instance].category: v.id for v in FULL.variations.values()
                    if FULL.categories[FULL.instances[v.instance].category].asset not in ("drawer_cabinet",
                                                                                           "hinged_box")}.values())


def test_the_sample_covers_every_generated_category():
    assert len(GENERATED) == 22


@pytest.mark.parametrize("vid", GENERATED)
def test_gate_passes_on_a_generated_category(vid):
    report = physics_gate(task_spec_for(FULL, FULL.variations[vid]), seed=2**30 + 11)
    assert report.passed, report.problems


def test_gate_fails_a_scene_that_intersects_the_robot():
    spec = task_spec_for(SUITE, SUITE.variations["open_drawer/drawer/top"])
    broken = dataclasses.replace(spec, env_kwargs={**spec.env_kwargs, "cabinet_x": 0.45})
    with pytest.raises(PhysicsGateError, match="interpenetrate"):
        require_gate(broken)


def test_gate_fails_an_unreachable_part():
    spec = task_spec_for(SUITE, SUITE.variations["open_drawer/drawer/top"])
    far = dataclasses.replace(spec, env_kwargs={**spec.env_kwargs, "cabinet_x": 2.5})
    report = physics_gate(far)
    assert not report.reachable and any("ik_unreachable" in p for p in report.problems)


def _with_params(vid: str, **params):
    """SUITE with ``vid``'s instance given extra parameters."""
    inst = SUITE.instances[SUITE.variations[vid].instance]
    changed = dataclasses.replace(inst, params={**inst.params, **params})
    return dataclasses.replace(SUITE, instances={**SUITE.instances, inst.id: changed})


def test_tall_lidded_bodies_stand_on_the_floor_and_small_ones_on_a_block():
    trashcan = task_spec_for(SUITE, SUITE.variations["open_trashcan/trashcan/lid"])
    assert trashcan.env_kwargs["hinged"]["plinth_height"] == 0.0
    box = task_spec_for(SUITE, SUITE.variations["open_box/box/lid"])
    assert "plinth_height" not in box.env_kwargs["hinged"]  # the builder's 0.25 m block
    seat = task_spec_for(SUITE, SUITE.variations["close_toilet/toilet/seat"])
    assert seat.env_kwargs["part"] == "seat" and seat.expert == "hinge_push_tilted@1"
    lid = task_spec_for(SUITE, SUITE.variations["open_toilet/toilet/lid"])
    assert "part" not in lid.env_kwargs and lid.expert == "hinge_pull@2"
    assert task_spec_for(SUITE, SUITE.variations["close_laptop/laptop/lid"]).expert == "hinge_push@4"


def test_unsupported_variations_say_why():
    raised = _with_params("open_trashcan/trashcan/lid", plinth_height=0.25)
    with pytest.raises(UnsupportedVariation, match="opening a lid 0.30 m deep at 0.70 m height"):
        task_spec_for(raised, raised.variations["open_trashcan/trashcan/lid"])
    no_seat = _with_params("close_toilet/toilet/seat", seat=False)
    with pytest.raises(UnsupportedVariation, match=r"no joint 'seat_joint' \(it builds \['lid_joint'\]"):
        task_spec_for(no_seat, no_seat.variations["close_toilet/toilet/seat"])
    bad = _with_params("close_toilet/toilet/seat", tank_depth=0.5)
    with pytest.raises(UnsupportedVariation, match="instance 'toilet' params: HingedSpec.tank_depth"):
        task_spec_for(bad, bad.variations["close_toilet/toilet/seat"])
    chain = SUITE.variations["microwave_heat_food/microwave/bread"]
    two = dataclasses.replace(SUITE, variations={**SUITE.variations,
                                                 chain.id: dataclasses.replace(chain, items=("bread", "apple"))})
    with pytest.raises(UnsupportedVariation, match=r"a chain moves one item, the variation names \['bread', 'apple'\]"):
        task_spec_for(two, two.variations[chain.id])


def test_drawer_parts_map_to_their_joint():
    spec = task_spec_for(SUITE, SUITE.variations["close_drawer/drawer/middle"])
    assert spec.env_id == "ArtiCloseDrawer-v1" and spec.env_kwargs["drawer_index"] == 1
    assert spec.level == "L1" and spec.expert == "drawer_close_ik@3"
    l0 = task_spec_for(SUITE, SUITE.variations["open_drawer/drawer/top@L0"])
    assert l0.env_kwargs["distractors"] == 2 and l0.env_kwargs["placement_yaw"] > spec.env_kwargs["placement_yaw"]
    # the 0.80 m cabinet stands further back (yawed, its corner met the rest pose's fingers)
    assert task_spec_for(SUITE, SUITE.variations["open_drawer_long/drawer_long/top"]).env_kwargs["cabinet_x"] == 1.0
    assert "cabinet_x" not in l0.env_kwargs


def test_the_long_cabinet_passes_the_gate_on_its_first_evaluation_seed():
    """Seed 1118889921 (the first evaluation seed of split seed 0): at the default 0.95 m the
    cabinet's corner threw its bottom drawer 11 cm out at the first step."""
    spec = task_spec_for(SUITE, SUITE.variations["open_drawer_long/drawer_long/top"])
    assert physics_gate(spec, seed=1118889921).passed
    near = dataclasses.replace(spec, env_kwargs={**spec.env_kwargs, "cabinet_x": 0.95})
    assert any("drifts" in p for p in physics_gate(near, seed=1118889921).problems)


def test_gate_fails_an_item_that_does_not_rest():
    spec = task_spec_for(SUITE, SUITE.variations["box_store_toy/box/apple"])
    assert physics_gate(spec, seed=2**30 + 1).passed  # on the floor beside the box the apple rests
    # half a centimetre into the box's front face: the solver pushes it out and the apple rolls away
    buried = dataclasses.replace(spec, env_kwargs={**spec.env_kwargs, "placement_xy": [0, 0], "placement_yaw": 0.0,
                                                   "item_xy": [0.475 - 0.03, 0.0], "item_xy_noise": [0, 0]})
    report = physics_gate(buried)
    assert any("the item 'item_apple' moves" in p for p in report.problems), report.problems


def test_a_lying_cylinder_rests_on_a_face_of_its_prism():
    """Spawned on an edge of its 32-face collision prism, a lying screwdriver (and pen) tipped onto a
    face at reset and rolled 1.0–1.6 mm, failing the gate on these test seeds; a face down, it rests."""
    for vid, seed in (("tool_chest_store_tools_and_close/tool_chest_black/bottom/screwdriver", 1151167146),
                      ("drawer_store_stationery/drawer/top/pen", 1246500085)):
        report = physics_gate(task_spec_for(FULL, FULL.variations[vid]), seed=seed)
        assert report.passed, (vid, report.problems)
