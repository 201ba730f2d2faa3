"""Opening hinged parts: the revolute_open predicate, the pull expert on the suite's oven and box."""

import dataclasses

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from artibench.datasets.suite import load_suite
from artibench.envs.experts import runner
from artibench.envs.experts.base import ExpertFailure
from artibench.envs.experts.hinge_pull import HingePullConfig, across_bar
from artibench.envs.factory import make_env
from artibench.envs.predicates import get_predicate
from artibench.envs.registry import EXPERTS
from artibench.envs.suite_envs import task_spec_for

SUITE = load_suite("artibench-s")


def test_revolute_open_needs_half_the_range():
    out = get_predicate("revolute_open@1")(torch.tensor([0.0, 0.49, 0.5, 1.2]), torch.full((4,), 1.0))
    assert out["success"].tolist() == [False, False, True, True]
    assert out["open_fraction"].tolist() == pytest.approx([0.0, 0.49, 0.5, 1.0])


def test_fingers_close_across_the_bar():
    bar, approach = np.array([0.0, 1.0, 0.0]), np.array([1.0, 0.0, -1.0]) / np.sqrt(2)
    m = across_bar(approach, bar, Rotation.identity()).as_matrix()
    assert m[:, 2] @ approach == pytest.approx(1.0)  # TCP z along the approach
    assert abs(m[:, 1] @ bar) < 1e-9  # finger axis across the bar
    assert np.linalg.det(m) == pytest.approx(1.0)


def test_config_is_validated():
    with pytest.raises(ValueError, match="min_fraction"):
        HingePullConfig(min_fraction=0.8, target_fraction=0.7)
    with pytest.raises(ValueError, match=r"closing=True\) needs -0.1 <= target_fraction < min_fraction"):
        HingePullConfig(closing=True, target_fraction=0.7)


def test_the_closing_pull_swings_an_open_lid_shut():
    spec = task_spec_for(SUITE, SUITE.variations["open_box/box/lid"])
    env = make_env(spec, obs_mode="state_dict", initial_open_fraction=0.6, predicate="revolute_closed@1")
    run = runner.run_expert(env, EXPERTS["hinge_close_pull@1"](), seed=3)
    q = float(env.unwrapped.cabinet.get_qpos()[0, env.unwrapped.target_qidx])
    env.close()
    assert run.success and q < 0.08 * env.unwrapped.joint_limit, (run, q)


@pytest.mark.parametrize("vid", ["open_oven/oven3/door", "open_box/box/lid", "open_trashcan/trashcan/lid",
                                 "open_toilet/toilet/lid"])
def test_pull_expert_opens_the_suite_part(vid):
    spec = task_spec_for(SUITE, SUITE.variations[vid])
    assert spec.env_id == "ArtiOpenHinged-v1" and spec.expert == "hinge_pull@2"
    env = make_env(spec, obs_mode="state_dict")
    expert = EXPERTS[spec.expert]()
    for seed in (5, 6):
        run = runner.run_expert(env, expert, seed)
        assert run.success, (vid, seed, run)
        assert list(expert.phases) == ["retract", "pre_grasp", "grasp", "close", "pull", "hold", "release",
                                       "retreat", "settle"]
        # the fingers let go: the part stays open by its hinge alone
        assert float(env.unwrapped.agent.robot.get_qpos()[0, 7]) > 0.03
        summary = expert.summary()["affordance"]
        traj = np.array(summary["trajectory"])
        assert traj.shape[1] == 3 and len(traj) > 10
        assert np.allclose(traj[0], summary["contact_point"], atol=1e-5)
    env.close()


def test_a_fixed_finger_axis_points_the_fingers_up_or_down():
    bar, approach = np.array([0.0, 1.0, 0.0]), np.array([1.0, 0.0, -1.0]) / np.sqrt(2)
    for sign in (1.0, -1.0):
        m = across_bar(approach, bar, Rotation.identity(), finger_axis=sign).as_matrix()
        assert np.sign(m[2, 1]) == sign and m[:, 2] @ approach == pytest.approx(1.0)
    # an approach along the world vertical leaves the finger axis level: no "up" to choose
    with pytest.raises(ExpertFailure, match="finger_axis_ambiguous"):
        across_bar(np.array([0.0, 0.0, -1.0]), bar, Rotation.identity(), finger_axis=1.0)
    with pytest.raises(ValueError, match="finger_axis must be -1, 0 or \\+1"):
        HingePullConfig(finger_axis=2.0)


def test_a_side_doors_fixed_finger_axis_is_read_toward_its_free_edge():
    """A vertical bar leaves the finger axis level: the sign is read along ``ref`` (the expert
    passes the direction from the hinge to the handle), and level to ``ref`` it is ambiguous."""
    bar, approach, ref = np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.7, 0.0])
    for sign in (1.0, -1.0):
        m = across_bar(approach, bar, Rotation.identity(), finger_axis=sign, ref=ref).as_matrix()
        assert np.sign(m[:, 1] @ ref) == sign and m[:, 2] @ approach == pytest.approx(1.0)
    with pytest.raises(ExpertFailure, match="finger_axis_ambiguous"):
        across_bar(approach, bar, Rotation.identity(), finger_axis=1.0, ref=np.array([1.0, 0.0, 0.0]))


def test_a_side_door_is_pulled_open_with_the_fingers_toward_its_free_edge():
    """The side-door pull of a left hinge (``hinge_pull_side@4``) and of the chains (@2) on the door
    cabinet of close_cabinet2, shut: opened past half its range on two seeds without losing its
    grasp, the hand's finger axis (TCP y) at the grasp pointing from the hinge toward the handle."""
    suite = dataclasses.replace(SUITE, tasks={**SUITE.tasks, "close_cabinet2": dataclasses.replace(
        SUITE.tasks["close_cabinet2"], steps=(dataclasses.replace(SUITE.tasks["close_cabinet2"].steps[0],
                                                                  primitive="open"),))})
    spec = task_spec_for(suite, suite.variations["close_cabinet2/cabinet2/door"])
    assert spec.env_id == "ArtiOpenHinged-v1" and spec.expert == "hinge_pull_side@4"  # a left hinge
    env = make_env(spec, obs_mode="state_dict")
    for seed, name in ((11, spec.expert), (12, spec.expert), (11, "hinge_pull_side@2"), (12, "hinge_pull_side@2")):
        expert = EXPERTS[name]()
        run = runner.run_expert(env, expert, seed)
        assert run.success and run.open_fraction > 0.5, run.failure_reason
        assert finger_axis_along_free_edge(env, expert, seed) > 0.2
    env.close()


def finger_axis_along_free_edge(env, expert, seed: int) -> float:
    """The finger axis (TCP y) of ``expert``'s last plan at its grasp, projected on the unit vector from
    the hinge to the handle of the part as ``seed`` resets it (+1: toward the free edge)."""
    u = env.unwrapped
    env.reset(seed=seed)
    free_edge = u.handle_pose().p - u.hinge_frame().p
    grasp = expert.current_plan.keyframes["grasp"]
    finger_axis = Rotation.from_quat([*grasp[4:], grasp[3]]).as_matrix()[:, 1]
    return float(finger_axis @ free_edge / np.linalg.norm(free_edge))


@pytest.mark.parametrize("vid", ["open_oven/oven3/door", "open_box/box/lid"])
def test_suite_pull_plans_hold_one_wrist_mode(vid):
    """hinge_pull@1 alternates the finger-axis sign seed by seed (joint 7 ≈ π apart: two wrist modes);
    the suite's hinge_pull@2 plans every seed in one."""
    from tests.envs.test_drawer_expert import grasp_poses, largest_mode_gap

    spec = task_spec_for(SUITE, SUITE.variations[vid])
    assert largest_mode_gap(grasp_poses(spec, "hinge_pull@1", range(8))) > 1.2
    assert largest_mode_gap(grasp_poses(spec, "hinge_pull@2", range(8))) < 0.8
