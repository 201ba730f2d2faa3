"""Pick-and-place keyframes around an open side door: round its free edge, back off its handle."""

import dataclasses

import numpy as np
import pytest

from artibench.datasets.splits import build_manifest
from artibench.datasets.suite import load_suite
from artibench.envs.experts.base import ExpertFailure
from artibench.envs.experts.hinge_pull import HingePullConfig
from artibench.envs.experts.pick_place import PickPlaceConfig, PickPlacePlanner, Segment
from artibench.envs.factory import make_env
from artibench.envs.registry import EXPERTS
from artibench.envs.suite_envs import task_spec_for

SUITE = load_suite("artibench-s")
CABINET, MICROWAVE = "cabinet_store_can/cabinet2/can", "microwave_heat_food/microwave/bread"


def _door(u) -> float:
    return float(u.cabinet.get_qpos()[0, u.target_qidx]) / u.joint_limit


def _opened(vid: str, seed: int):
    """The chain's scene with its side door pulled open by the chain's pull (hand released, backed off)."""
    env = make_env(task_spec_for(SUITE, SUITE.variations[vid]), obs_mode="state_dict")
    env.reset(seed=seed)
    u = env.unwrapped
    pull = EXPERTS["hinge_pull_side@2"]()
    pull.reset(u)
    for action in pull.current_plan.actions:
        env.step(action)
    return env, u


def _execute(env, seg: Segment) -> None:
    for row in seg.rows:
        env.step(row)


def _inner_side(u, p: np.ndarray) -> float:
    """Signed distance of ``p`` from the open door's outer face plane (negative: its inner side)."""
    out = np.asarray(u.pull_direction(), dtype=np.float64)
    out[2] = 0.0
    return float((p - u.handle_pose().p) @ (out / np.linalg.norm(out)))


def test_the_hand_goes_round_a_tall_side_doors_free_edge_to_its_inner_side():
    """The cabinet's 0.70 m door stands above the transit height: the hand leaves its outer face
    round the free edge (the pick's sweep across pushed it shut before), and the door stays open."""
    env, u = _opened(CABINET, 2**30 + 5)
    before = _door(u)
    assert before > 0.55 and _inner_side(u, u.agent.tcp.pose.sp.p) > 0  # outside, off the handle
    planner = PickPlacePlanner()
    planner.bind(u)
    seg = Segment()
    planner.round_door_edge(seg, u)
    assert seg.phases == {"round_edge": 0} and len(seg.rows) > 10
    _execute(env, seg)
    tcp = u.agent.tcp.pose.sp.p
    assert _inner_side(u, tcp) < -0.05
    assert _door(u) > before - 0.03
    env.close()


def test_rounding_out_of_reach_fails_past_a_tall_door_and_is_skipped_past_a_low_one():
    """Where the round is out of reach: past a door as tall as the transit height the step fails by
    name; a microwave's door is lower, the pick goes over it, and nothing is added."""
    far = PickPlaceConfig(side_round_edge=1.5)
    for vid, seed in ((CABINET, 2**30 + 5), (MICROWAVE, 2**30 + 5)):
        env, u = _opened(vid, seed)
        planner = PickPlacePlanner(far)
        planner.bind(u)
        seg = Segment()
        top = float(u.cabinet.pose.sp.p[2]) + u.hinged_spec.plinth_height + u.hinged_spec.size[2]
        if vid == CABINET:
            assert top > far.transit_max_z
            with pytest.raises(ExpertFailure, match="ik_unreachable:round_edge"):
                planner.round_door_edge(seg, u)
        else:
            assert top < far.transit_max_z
            planner.round_door_edge(seg, u)
        assert seg.rows == [] and seg.phases == {}
        env.close()


def test_a_pull_whose_straight_retreat_is_out_of_reach_backs_off_toward_the_base():
    """A cabinet standing far aside (a manifest seed of cabinet_store_can): backing off the
    released handle along the approach axis leaves the arm's reach (version 1 fails there);
    version 2 backs off turned toward the arm's base and the door stays open."""
    seed = 1158137996
    assert seed in [r.episode_seed for r in build_manifest(SUITE, 0, 50, 50).rows if r.variation == CABINET]
    env = make_env(task_spec_for(SUITE, SUITE.variations[CABINET]), obs_mode="state_dict")
    env.reset(seed=seed)
    u = env.unwrapped
    with pytest.raises(ExpertFailure, match="ik_unreachable:retreat"):
        EXPERTS["hinge_pull_side@1"]().reset(u)
    pull = EXPERTS["hinge_pull_side@2"]()
    pull.reset(u)
    plan = pull.current_plan
    start = plan.phases["retreat"]
    for action in plan.actions[:start]:
        env.step(action)
    at_release = u.agent.tcp.pose.sp.p.copy()
    for action in plan.actions[start:]:
        env.step(action)
    moved = u.agent.tcp.pose.sp.p - at_release
    home = (u.agent.robot.pose.sp.p - at_release)[:2]
    home /= np.linalg.norm(home)
    assert moved[:2] @ home > 0.02 and _door(u) > 0.55
    env.close()


@pytest.mark.parametrize("kwargs, match", [
    ({"arc_step_deg": 0.0}, "arc_step_deg must be > 0"),
    ({"retreat_home": (0.5, -1.0)}, "retreat_home weights must be > 0"),
])
def test_bad_pull_settings_name_the_field(kwargs, match):
    with pytest.raises(ValueError, match=match):
        HingePullConfig(**kwargs)


def test_bad_round_edge_settings_name_the_field():
    with pytest.raises(ValueError, match="side_round_out"):
        dataclasses.replace(PickPlaceConfig(), side_round_out=0.0)


def test_a_pick_from_a_folded_arm_goes_up_first():
    """A manifest seed of drawer_tidy_and_close where opening the bottom drawer leaves the arm
    folded near its elbow and wrist limits: the pick's turning sweep toward the item has no IK
    there (it failed as ``ik_unreachable:pick.pre_grasp``); it now goes straight up to the transit
    height first, and the chain completes."""
    from artibench.envs.experts.chain_expert import ChainExpert
    from artibench.envs.experts.runner import run_expert

    vid, seed = "drawer_tidy_and_close/drawer/bottom/eraser", 1854826358
    assert seed in [r.episode_seed for r in build_manifest(SUITE, 0, 50, 50).rows if r.variation == vid]
    env = make_env(task_spec_for(SUITE, SUITE.variations[vid]), obs_mode="state_dict")
    expert = ChainExpert()
    run = run_expert(env, expert, seed)
    env.close()
    assert run.success, run.failure_reason
    assert [s["verdict"] for s in expert.steps] == ["met"] * 4
