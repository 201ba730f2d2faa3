"""The suite's choice of expert per variation (``envs/suite_envs.py``): where a category or a part's
geometry needs another version than its hinge's, and on seeds where the default failed, that the
chosen one succeeds. ArtiBench-S keeps its experts."""

import numpy as np
from scipy.spatial.transform import Rotation

from artibench.datasets.suite import load_suite
from artibench.envs.experts import runner
from artibench.envs.factory import make_env
from artibench.envs.registry import EXPERTS
from artibench.envs.suite_envs import HIGH_DRAWER, supported, task_spec_for


def test_a_high_drawer_is_pushed_shut_by_the_shallower_hand():
    """A deep unit's top drawer (0.68 m high) gets ``drawer_close_ik@4`` (20° approach), its lower drawers
    and every ArtiBench-S drawer @3; on a test seed where @3's push left the arm's reach, @4 shuts it."""
    full = load_suite("artibench")
    top = task_spec_for(full, full.variations["close_organizer/organizer_tall/top"])
    lower = task_spec_for(full, full.variations["close_organizer/organizer_tall/lower_middle"])
    assert (top.expert, lower.expert) == ("drawer_close_ik@4", "drawer_close_ik@3") and HIGH_DRAWER == 0.6
    small = load_suite("artibench-s")
    assert "drawer_close_ik@4" not in {task_spec_for(small, v).expert for v in small.variations.values()
                                       if supported(small, v)}
    env = make_env(top, obs_mode="state_dict")
    assert runner.run_expert(env, EXPERTS["drawer_close_ik@3"](), 1180844148).failure_reason == "ik_unreachable:push"
    run = runner.run_expert(env, EXPERTS[top.expert](), 1180844148)
    env.close()
    assert run.success, run.failure_reason


def test_a_wall_cabinet_s_door_is_pressed_lower():
    """A wall cabinet's door (hung from 0.45 m) gets ``hinge_push@5``, pressed at 0.55 m; on two test
    seeds where @3's press at 0.65 m left the arm's reach, @5 shuts it. ArtiBench-S's doors keep @3."""
    full = load_suite("artibench")
    spec = task_spec_for(full, full.variations["close_wall_cabinet_wide/wall_cabinet_wide/door"])
    assert spec.expert == "hinge_push@5"
    assert task_spec_for(full, full.variations["close_cabinet2/cabinet2/door"]).expert == "hinge_push@3"
    env = make_env(spec, obs_mode="state_dict")
    for seed in (1106662833, 1217432798):
        assert runner.run_expert(env, EXPERTS["hinge_push@3"](), seed).failure_reason == "ik_unreachable:push"
        run = runner.run_expert(env, EXPERTS[spec.expert](), seed)
        assert run.success, run.failure_reason
    env.close()


def test_a_lid_on_a_block_is_pressed_near_its_front_edge():
    """The lids whose front edge starts above 0.5 m get ``hinge_push_tilted@2`` (pressed at 80 % of
    the depth); the laptop's lid keeps the straight press and the toilet's seat @1. On two test seeds
    where @1 left the small printer's lid short of shut, @2 shuts it."""
    full = load_suite("artibench")
    spec = task_spec_for(full, full.variations["close_printer_small/printer_small/lid"])
    small = task_spec_for(full, full.variations["close_bread_box_small/bread_box_small/lid"])
    assert spec.expert == small.expert == "hinge_push_tilted@2"
    assert task_spec_for(full, full.variations["close_laptop/laptop/lid"]).expert == "hinge_push@4"
    assert task_spec_for(full, full.variations["close_toilet/toilet/seat"]).expert == "hinge_push_tilted@1"
    env = make_env(spec, obs_mode="state_dict")
    for seed in (1090387623, 1108736215):
        assert runner.run_expert(env, EXPERTS["hinge_push_tilted@1"](), seed).failure_reason == "predicate_false_at_end"
        run = runner.run_expert(env, EXPERTS[spec.expert](), seed)
        assert run.success, run.failure_reason
    env.close()


def test_the_suite_s_side_door_pull_opens_a_right_hinged_door_with_the_fingers_away_from_its_free_edge():
    """``hinge_pull_side@3`` on the right-hinged washing machine, on two seeds where @2's first arc
    step was out of reach (its grasp put joint 6 at its limit): opened past half its range, the finger
    axis at the grasp pointing from the handle back toward the hinge, and joint 6 off its limit."""
    full = load_suite("artibench")
    spec = task_spec_for(full, full.variations["open_washing_machine_right/washing_machine_right/door"])
    assert spec.expert == "hinge_pull_side@3"
    env = make_env(spec, obs_mode="state_dict")
    for seed in (1086474953, 1107489411):  # two of its test seeds
        before = runner.run_expert(env, EXPERTS["hinge_pull_side@2"](), seed)
        assert before.failure_reason == "ik_unreachable:pull"
        expert = EXPERTS[spec.expert]()
        run = runner.run_expert(env, expert, seed)
        assert run.success and run.open_fraction > 0.5, run.failure_reason
        u = env.unwrapped
        env.reset(seed=seed)
        free_edge = u.handle_pose().p - u.hinge_frame().p
        grasp = expert.current_plan.keyframes["grasp"]
        finger_axis = Rotation.from_quat([*grasp[4:], grasp[3]]).as_matrix()[:, 1]
        assert finger_axis @ free_edge < -0.2 * np.linalg.norm(free_edge)
        pull = expert.current_plan.actions[expert.current_plan.phases["pull"]]
        assert pull[5] < 3.7
    env.close()


def test_the_dishwasher_s_door_is_pulled_with_the_steeper_hand():
    """The dishwasher gets ``hinge_pull@3`` (45° approach); on two test seeds where @2's grasp was
    lost as the door fell open, @3 holds it and opens it; the oven keeps @2."""
    full = load_suite("artibench")
    spec = task_spec_for(full, full.variations["open_dishwasher/dishwasher/door@L0"])
    assert spec.expert == "hinge_pull@3"
    assert task_spec_for(full, full.variations["open_oven/oven3/door"]).expert == "hinge_pull@2"
    env = make_env(spec, obs_mode="state_dict")
    for seed in (1147357950, 1155733236):
        assert runner.run_expert(env, EXPERTS["hinge_pull@2"](), seed).failure_reason == "grasp_lost"
        run = runner.run_expert(env, EXPERTS[spec.expert](), seed)
        assert run.success and run.open_fraction > 0.5, run.failure_reason
    env.close()


def test_artibench_s_keeps_its_experts():
    """The per-category and per-height choices reach none of ArtiBench-S's variations."""
    small = load_suite("artibench-s")
    chosen = {task_spec_for(small, v).expert for v in small.variations.values() if supported(small, v)}
    assert chosen == {"chain@1", "drawer_close_ik@3", "drawer_ik@3", "hinge_pull@2", "hinge_push@3",
                      "hinge_push@4", "hinge_push_tilted@1"}


def test_a_chain_into_a_high_drawer_leans_the_placing_hand_further():
    """A chain into a 4-drawer desk pedestal's top drawer (0.68 m) gets ``chain@2`` (placing hand leaning
    45°), one into a 3-drawer one's @1; on two test seeds where @1's carry left the arm's reach, @2 places."""
    full = load_suite("artibench")
    spec = task_spec_for(full, full.variations["desk_pedestal_store_stationery/desk_pedestal_four/top/eraser"])
    assert spec.expert == "chain@2"
    low = full.variations["desk_pedestal_store_stationery/desk_pedestal_oak/top/eraser"]
    assert task_spec_for(full, low).expert == "chain@1"
    env = make_env(spec, obs_mode="state_dict")
    for seed in (1084798487, 1111952229):
        assert runner.run_expert(env, EXPERTS["chain@1"](), seed).failure_reason == "ik_unreachable:place.carry"
        run = runner.run_expert(env, EXPERTS[spec.expert](), seed)
        assert run.success, run.failure_reason
    env.close()
