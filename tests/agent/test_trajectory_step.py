"""The trajectory motion on real ManiSkill drawers: a first-step push, and the undoing of its own opening."""

import shutil

import gymnasium as gym
import numpy as np
from scipy.spatial.transform import Rotation

import artibench.envs.registry  # noqa: F401
from artibench.agent.artibrain import ArtiBrainConfig
from artibench.agent.reasoner import PlanStep
from artibench.agent.step_context import StepContext
from artibench.agent.trajectory_step import Opening, TrajectoryStep
from artibench.agent.verifier import Verifier, part_state
from artibench.datasets.root import DataRoot
from artibench.datasets.sidecar import read_sidecar
from artibench.envs.registry import EXPERTS
from artibench.pipelines.evaluate import EvalConfig, evaluate
from artibench.pipelines.generate import GenerateConfig, generate


def test_a_first_step_push_follows_the_transferred_push_from_its_pre_push_pose(trained, tmp_path):
    # a private copy of the trained root, plus one closing demonstration of the microwave (its
    # hinge expert pushes the door shut: the plan's keyframe is a pre-push pose, no grasp)
    home = tmp_path / "home"
    shutil.copytree(trained.parent.parent, home, symlinks=True)
    generate(GenerateConfig(suite="artibench-s", split="train", only=("close_microwave/microwave/door",),
                            episodes_per_variation=1, home=home, n_points=256, progress=False))
    evaluate(EvalConfig(agent=ArtiBrainConfig(checkpoint=home / "runs" / trained.name, motion="trajectory"),
                        levels=("L0",), only=("close_microwave/microwave/door@L0",), seeds=1, episodes=1, max_steps=200,
                        run_id="push", home=home, wandb_mode="disabled", progress=False))
    with DataRoot(home).catalog(read_only=True) as c:
        (rec,) = c.episodes("eval/push")
    plan = read_sidecar(home / rec.sidecar_path).plan
    (step,) = plan["steps"]
    first = step["approach"][0]
    # the first step goes to the closing's pre-push pose and follows its push: the policy never acts
    assert first["to"] == "pre_push" and "skipped" not in first and first["frames"] > 10
    assert first["trajectory"]["points"] > 5 and first["trajectory"]["reached"] > 0.5
    assert plan["phases"]["close door: trajectory 1"] == first["frames"]
    assert not any(": policy" in name for name in plan["phases"]) and plan["timing"]["policy_ms"] == 0.0
    assert rec.success, rec.failure_reason
    assert plan["verifier"][0]["met"] and plan["verifier"][0]["open_fraction"] < 0.1
    assert step["retrieval"][0]["task"] == "close_microwave"


def test_a_close_after_a_trajectory_opening_takes_the_handle_again_and_undoes_the_opening():
    env = gym.make("ArtiOpenDrawer-v1", obs_mode="state_dict", control_mode="pd_joint_pos")
    env.reset(seed=0)
    u = env.unwrapped
    joint = u.target_joint.name
    expert = EXPERTS["drawer_ik@3"]()
    expert.reset(u)
    plan = expert.current_plan
    # the opening as a trajectory step makes it: the expert's approach and grasp, then its own
    # trajectory followed by ``follow``, the fingers opened and the hand 8 cm back along its axis
    grasped = plan.actions[: plan.phases["pull"]]
    q_grasp = np.concatenate([grasped[-1, :7], [0.04, 0.04]]).astype(np.float64)
    rotation = np.asarray(plan.keyframes["grasp"][3:], dtype=np.float64)
    path = expert.follow(plan.trajectory[1:], rotation, q_grasp)
    axis = Rotation.from_quat([*rotation[1:], rotation[0]]).as_matrix()[:, 2]  # the hand's approach axis
    back = expert.follow(expert.tcp_position(path[-1])[None] - axis[None] * 0.08, rotation, path[-1])
    for a in grasped:
        env.step(a)
    for q, g in [(q, -1.0) for q in path] + [(path[-1], -1.0)] * 5 + [(path[-1], 1.0)] * 8 + [(q, 1.0) for q in back]:
        env.step(np.concatenate([q[:7], [g]]).astype(np.float32))
    opened = part_state(u, joint, "open")["open_fraction"]
    assert opened >= 0.5
    own = Opening(rotation, expert.tcp_position(q_grasp), expert.tcp_position(path[-1]), [q_grasp, *path])

    close = PlanStep("close", "drawer", "top", None, {"predicate": "part_closed", "part": "top"})
    verifier = Verifier()
    ctx = StepContext(cfg=ArtiBrainConfig(), plan=(close,), index=0, joints={"top": joint}, budget=250,
                      verifier=verifier, part_expert=lambda env, primitive: "drawer_ik@3", opened={"top": own})
    step = TrajectoryStep(ctx, close, joint)
    step.env, step.attempt, step.start, step.hits = u, 0, 0, []
    step._transfer(0)
    (entry,) = step.log["approach"]
    assert entry["source"] == "this episode's opening" and "skipped" not in entry
    assert entry["trajectory"]["points"] == len(path) + 1 and step.replay
    assert "close top: undo the opening" in step.report.phases
    t, obs = 0, None
    while (action := step.act(t, obs)) is not None:
        env.step(action)
        t += 1
    closed = part_state(u, joint, "close")["open_fraction"]
    env.close()
    assert closed < 0.1 < opened
    # judged once, after the queue (this scene's own predicate is the opening's: unmet, and no retry is left)
    assert [v["open_fraction"] for v in verifier.history] == [closed]
    assert step.report.opening is None and not step.met  # a close records no opening
