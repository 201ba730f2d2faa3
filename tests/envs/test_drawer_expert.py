import gymnasium as gym
import numpy as np
import pytest

import artibench.envs.registry  # noqa: F401
from artibench.envs.experts import runner
from artibench.envs.experts.base import ExpertFailure
from artibench.envs.experts.drawer_expert import DrawerExpert
from artibench.envs.registry import EXPERTS


def run_expert(seed: int, env_id: str = "ArtiOpenDrawer-v1", expert=None, **env_kwargs):
    env = gym.make(env_id, obs_mode="state_dict", control_mode="pd_joint_pos", **env_kwargs)
    expert = expert or DrawerExpert()
    run = runner.run_expert(env, expert, seed)
    env.close()
    return run.success


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_expert_opens_the_top_drawer(seed):
    assert run_expert(seed)
    assert run_expert(seed, expert=EXPERTS["drawer_ik@2"]())  # the quickstart task's expert


def test_fixed_finger_axis_keeps_one_wrist_mode():
    """drawer_ik@1 splits demos between the two wrist modes; @2 keeps joint 5 on one side."""
    env = gym.make("ArtiOpenDrawer-v1", obs_mode="state_dict", control_mode="pd_joint_pos")
    signs = {}
    for key in ("drawer_ik@1", "drawer_ik@2"):
        expert = EXPERTS[key]()
        signs[key] = set()
        for seed in range(6):
            env.reset(seed=seed)
            expert.reset(env.unwrapped)
            signs[key].add(bool(expert.current_plan.actions[expert.phases["grasp"], 4] > 0))
    env.close()
    assert signs["drawer_ik@1"] == {True, False}
    assert signs["drawer_ik@2"] == {True}


def test_expert_opens_other_drawers():
    assert run_expert(4, drawer_index=1)


def test_unreachable_keyframe_is_a_named_failure():
    env = gym.make("ArtiOpenDrawer-v1", obs_mode="state_dict", control_mode="pd_joint_pos", cabinet_x=2.5)
    env.reset(seed=0)
    with pytest.raises(ExpertFailure) as err:
        DrawerExpert().reset(env.unwrapped)
    env.close()
    assert err.value.reason.startswith("ik_unreachable:")


def test_plan_summary_holds_the_affordance():
    env = gym.make("ArtiOpenDrawer-v1", obs_mode="state_dict", control_mode="pd_joint_pos")
    env.reset(seed=1)
    expert = DrawerExpert()
    expert.reset(env.unwrapped)
    handle = env.unwrapped.handle_pose().p
    env.close()
    s = expert.summary()
    assert np.allclose(s["affordance"]["contact_point"], handle, atol=1e-5)
    traj = np.array(s["affordance"]["trajectory"])
    assert traj.shape[1] == 3 and np.linalg.norm(traj[-1] - traj[0]) > 0.2
    assert list(s["plan"]["phases"]) == ["retract", "pre_grasp", "grasp", "close", "pull", "settle"]


@pytest.mark.slow
def test_expert_success_rate_over_50_seeds():
    # the quickstart task's expert (bench/expert_success.py: @2 49/50, @1 50/50 on the top drawer)
    wins = sum(run_expert(seed, expert=EXPERTS["drawer_ik@2"]()) for seed in range(50))
    print(f"drawer expert: {wins}/50 = {2 * wins} %")
    assert wins >= 48  # >= 95 %


@pytest.mark.parametrize("seed", [0, 1])
def test_close_expert_shuts_an_open_drawer(seed):
    env = gym.make("ArtiCloseDrawer-v1", obs_mode="state_dict", control_mode="pd_joint_pos")
    env.reset(seed=seed)
    assert float(env.unwrapped.cabinet.get_qpos()[0, 0]) > 0.15  # it starts open
    expert = EXPERTS["drawer_close_ik@1"]()
    run = runner.run_expert(env, expert, seed)
    env.close()
    assert run.success and "push" in expert.phases


@pytest.mark.parametrize("hinge", ["left", "right"])
def test_push_expert_shuts_a_side_hinged_door(hinge):
    env = gym.make("ArtiCloseHinged-v1", obs_mode="state_dict", control_mode="pd_joint_pos",
                   hinged={"size": [0.38, 0.5, 0.3], "hinge": hinge, "limit_deg": 100}, initial_open_fraction=0.4)
    env.reset(seed=3)
    assert float(env.unwrapped.cabinet.get_qpos()[0, 0]) > 0.5  # starts open (rad)
    expert = EXPERTS["hinge_push@1"]()
    run = runner.run_expert(env, expert, 3)
    env.close()
    assert run.success and list(expert.phases)[:3] == ["pre_push", "approach", "push"]


def test_push_expert_v2_only_adds_ik_restarts_where_v1_fails():
    env = gym.make("ArtiCloseHinged-v1", obs_mode="state_dict", control_mode="pd_joint_pos",
                   hinged={"size": [0.38, 0.5, 0.3], "hinge": "left", "limit_deg": 100}, initial_open_fraction=0.4)
    env.reset(seed=3)
    v1, v2 = EXPERTS["hinge_push@1"](), EXPERTS["hinge_push@2"]()
    v1.reset(env.unwrapped)
    v2.reset(env.unwrapped)
    env.close()
    assert v2.hinge_config.ik_restarts == 12 and v1.hinge_config.ik_restarts == 0
    assert np.array_equal(v1.current_plan.actions, v2.current_plan.actions)  # a plan v1 finds is kept


def test_push_expert_v3_routes_round_a_door_that_the_direct_move_strikes():
    """close_cabinet2@L0's 10th manifest seed: v2's joint-space move to the pre-push pose sweeps the
    hand through the half-open door and swings it wide open; v3 goes round its free edge and shuts
    it. On the first seed the direct move is clear and v3's plan is v2's."""
    from artibench.datasets.splits import build_manifest
    from artibench.datasets.suite import load_suite
    from artibench.envs.factory import make_env
    from artibench.envs.suite_envs import task_spec_for

    suite = load_suite("artibench-s")
    vid = "close_cabinet2/cabinet2/door@L0"
    spec = task_spec_for(suite, suite.variations[vid])
    assert spec.expert == "hinge_push@3"
    seeds = [r.episode_seed for r in build_manifest(suite, 0, 50, 50).rows if r.variation == vid]
    env = make_env(spec, obs_mode="state_dict")
    v2, v3 = EXPERTS["hinge_push@2"](), EXPERTS["hinge_push@3"]()
    env.reset(seed=seeds[0])
    v2.reset(env.unwrapped)
    v3.reset(env.unwrapped)
    assert np.array_equal(v2.current_plan.actions, v3.current_plan.actions)
    struck, shut = runner.run_expert(env, v2, seeds[9]), runner.run_expert(env, v3, seeds[9])
    env.close()
    assert not struck.success and struck.open_fraction > 0.6  # started at 0.4, swung open
    assert shut.success, shut.failure_reason
    assert not np.array_equal(v2.current_plan.actions, v3.current_plan.actions)  # the via point's legs


def largest_mode_gap(grasps: np.ndarray) -> float:
    """The widest empty interval between the sorted values of any one joint over a set of plans:
    demos split between two wrist modes leave a wide gap (the policy would average across it)."""
    return float(max(np.diff(np.sort(grasps[:, j])).max() for j in range(grasps.shape[1])))


def grasp_poses(spec, expert_id: str, seeds) -> np.ndarray:
    from artibench.envs.factory import make_env

    env, expert, out = make_env(spec, obs_mode="state_dict"), EXPERTS[expert_id](), []
    for seed in seeds:
        env.reset(seed=seed)
        expert.reset(env.unwrapped)
        phase = "grasp" if "grasp" in expert.phases else "push"  # at the handle, or the first push
        out.append(expert.current_plan.actions[expert.phases[phase], :7])
    env.close()
    return np.array(out)


@pytest.mark.parametrize(("vid", "before", "now"), [
    ("open_drawer/drawer/top", "drawer_ik@1", "drawer_ik@3"),
    ("close_drawer/drawer/top", "drawer_close_ik@1", "drawer_close_ik@3"),
])
def test_suite_drawer_plans_hold_one_wrist_mode(vid, before, now):
    """The suite's drawer experts before (free finger-axis sign) alternate between wrist modes seed by
    seed; the current ones plan every seed in one posture. (Bottom handles keep a minority posture,
    joint 6 off its limit, on 3–5 of 15 seeds: docs/BENCHMARKS.md.)"""
    from artibench.datasets.suite import load_suite
    from artibench.envs.suite_envs import task_spec_for

    suite = load_suite("artibench-s")
    spec = task_spec_for(suite, suite.variations[vid])
    assert spec.expert == now
    assert largest_mode_gap(grasp_poses(spec, before, range(8))) > 1.5
    assert largest_mode_gap(grasp_poses(spec, now, range(8))) < 0.8


def test_the_suite_lid_push_plans_hold_one_wrist_mode():
    """hinge_push@2 takes the finger-axis sign nearest the random initial hand (joint 7 ≈ π apart
    seed by seed); hinge_push@4, the suite's lid closing, fixes it."""
    from artibench.datasets.suite import load_suite
    from artibench.envs.experts.hinge_expert import HingeExpertConfig
    from artibench.envs.suite_envs import task_spec_for

    suite = load_suite("artibench-s")
    spec = task_spec_for(suite, suite.variations["close_laptop/laptop/lid"])
    assert spec.expert == "hinge_push@4"
    assert largest_mode_gap(grasp_poses(spec, "hinge_push@2", range(8))) > 1.5
    assert largest_mode_gap(grasp_poses(spec, "hinge_push@4", range(8))) < 0.8
    with pytest.raises(ValueError, match="finger_axis must be -1, 0 or \\+1"):
        HingeExpertConfig(finger_axis=0.5)


def test_posture_config_is_validated():
    from artibench.envs.experts.drawer_expert import DrawerExpertConfig

    with pytest.raises(ValueError, match="finger_axis must be -1, 0 or \\+1, got 0.5"):
        DrawerExpertConfig(finger_axis=0.5)
    with pytest.raises(ValueError, match="posture must hold 7 arm joints, got 2"):
        DrawerExpertConfig(posture=(0.0, 1.0))
    with pytest.raises(ValueError, match="posture_restarts must be >= 0"):
        DrawerExpertConfig(posture_restarts=-1)


def test_closing_lets_go_of_the_shut_drawer_which_then_stays_shut():
    """A manifest seed of close_drawer/drawer/bottom@L0 where version 2's closed fingers levered the
    shut drawer back open (it ends 6–7 % open, the predicate asks for under 5 %); version 3 opens
    the fingers once the push is over and the drawer stays shut."""
    from artibench.datasets.splits import build_manifest
    from artibench.datasets.suite import load_suite
    from artibench.envs.factory import make_env
    from artibench.envs.suite_envs import task_spec_for

    suite = load_suite("artibench-s")
    vid, seed = "close_drawer/drawer/bottom@L0", 1105921695
    assert seed in [r.episode_seed for r in build_manifest(suite, 0, 50, 50).rows if r.variation == vid]
    spec = task_spec_for(suite, suite.variations[vid])
    env = make_env(spec, obs_mode="state_dict")
    before = runner.run_expert(env, EXPERTS["drawer_close_ik@2"](), seed)
    expert = EXPERTS["drawer_close_ik@3"]()
    now = runner.run_expert(env, expert, seed)
    env.close()
    assert not before.success and before.open_fraction > 0.05
    assert now.success and now.open_fraction < 0.05, now.failure_reason
    plan = expert.current_plan
    assert np.all(plan.actions[plan.phases["settle"]:, 7] > 0) and np.all(plan.actions[plan.phases["push"], 7] < 0)


def _planned(vid: str):
    """Variation ``vid``'s scene on seed 3 and its expert, planned: (env, expert, plan)."""
    from artibench.datasets.suite import load_suite
    from artibench.envs.factory import make_env
    from artibench.envs.suite_envs import task_spec_for

    suite = load_suite("artibench-s")
    spec = task_spec_for(suite, suite.variations[vid])
    env, expert = make_env(spec, obs_mode="state_dict"), EXPERTS[spec.expert]()
    env.reset(seed=3)
    expert.reset(env.unwrapped)
    return env, expert, expert.current_plan


@pytest.mark.parametrize(("vid", "retract"), [("open_drawer/drawer/top", "retract_distance"),
                                             ("open_oven/oven3/door", None)])
def test_move_to_plans_the_experts_own_approach(vid, retract):
    """``move_to`` (the agent's keyframe approach) given the expert's own pre-grasp keyframe, pull
    direction and retreat gives exactly the joint targets of the expert's retract + pre_grasp phases."""
    import sapien

    env, expert, plan = _planned(vid)
    pre = plan.keyframes["pre_grasp"]
    dist = getattr(expert.config, retract) if retract else expert.pull_config.retract_distance
    pose, away = sapien.Pose(pre[:3], pre[3:]), env.unwrapped.pull_direction()
    rows = expert.move_to(pose, away, dist, "approach")
    on = expert.move_to(pose, away, dist, "approach", then=plan.keyframes["grasp"][:3])  # and in to the handle
    env.close()
    want = plan.actions[: plan.phases["grasp"], :7]
    assert len(rows) == len(want) > 10
    np.testing.assert_allclose(np.array(rows)[:, :7], want, atol=1e-5)
    # the line in: the same rows but where the keyframes' float32 rounding puts the 10 cm line a hair
    # over 10 waypoints (one more); it ends on the same joints
    want = plan.actions[: plan.phases["close"], :7]
    assert abs(len(on) - len(want)) <= 1 and len(on) > len(rows) + 5
    np.testing.assert_allclose(np.array(on)[: len(rows), :7], want[: len(rows)], atol=1e-5)
    np.testing.assert_allclose(on[-1][:7], want[-1], atol=1e-3)


def test_move_to_refuses_a_goal_out_of_reach():
    import sapien

    env = gym.make("ArtiOpenDrawer-v1", obs_mode="state_dict", control_mode="pd_joint_pos")
    env.reset(seed=0)
    expert = EXPERTS["drawer_ik@3"]()
    expert.bind(env.unwrapped)
    tcp = env.unwrapped.agent.tcp.pose.sp
    near = sapien.Pose(tcp.p + np.array([0.05, 0.0, 0.0]), tcp.q)
    assert len(expert.move_to(near, np.array([-1.0, 0, 0]), 0.05, "approach")) > 5
    with pytest.raises(ExpertFailure, match="ik_unreachable:approach.grasp"):
        expert.move_to(near, np.array([-1.0, 0, 0]), 0.05, "approach", then=tcp.p + np.array([2.0, 0.0, 0.0]))
    # a retreat out of reach is named as such; without one, the joint move starts where the hand is
    # (what the agent's approach falls back on)
    with pytest.raises(ExpertFailure, match="ik_unreachable:approach.retract"):
        expert.move_to(near, np.array([-1.0, 0, 0]), 2.0, "approach")
    direct = expert.move_to(near, np.array([-1.0, 0, 0]), 0.0, "approach")
    assert 1 <= len(direct) and np.linalg.norm(expert.tcp_position(direct[-1]) - near.p) < 0.01
    env.close()


@pytest.mark.parametrize("vid", ["open_drawer/drawer/top", "open_oven/oven3/door"])
def test_follow_retraces_the_experts_own_pull_and_opens_the_part(vid):
    """``follow`` (the agent's trajectory motion) along the expert's own post-contact trajectory, the
    grasp's rotation kept, gives joint targets whose hand lies on that trajectory; sent after the
    expert's approach and grasp, they open the part as the expert's pull does. A goal out of reach
    ends the path where the arm can still follow."""
    env, expert, plan = _planned(vid)
    grasped = plan.actions[: plan.phases["pull"]]  # the approach, the grasp and the fingers closed
    q_grasp = np.concatenate([grasped[-1, :7], [0.04, 0.04]]).astype(np.float64)
    rotation = plan.keyframes["grasp"][3:]
    path = expert.follow(plan.trajectory[1:], rotation, q_grasp)
    assert len(path) >= len(plan.trajectory) - 1
    hands = np.array([expert.tcp_position(q) for q in path])
    assert np.linalg.norm(hands[-1] - plan.trajectory[-1]) < 0.005
    assert np.linalg.norm(hands[:, None] - plan.trajectory[None], axis=2).min(axis=1).max() < 0.01  # on the line/arc
    for a in grasped:
        env.step(a)
    for q in path + [path[-1]] * 5:  # the arm lags its targets under load: a few frames to catch up
        info = env.step(np.concatenate([q[:7], [-1.0]]).astype(np.float32))[4]
    opened = float(info["open_fraction"][0])
    far = expert.follow(hands[-1:] + np.array([[0.0, 0.0, 2.0]]), rotation, path[-1])
    env.close()
    assert opened >= 0.5, opened
    assert len(far) < 200  # 2 m up in 1 cm steps: the arm stops well short
