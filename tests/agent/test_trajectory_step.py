"""The trajectory motion's undoing of its own opening, on a real ManiSkill drawer."""

from types import SimpleNamespace

import gymnasium as gym
import numpy as np
from scipy.spatial.transform import Rotation

import artibench.envs.registry  # noqa: F401
from artibench.agent.artibrain import ArtiBrainConfig
from artibench.agent.reasoner import PlanStep
from artibench.agent.trajectory_step import Opening, TrajectoryStep
from artibench.agent.verifier import Verifier, part_state
from artibench.envs.registry import EXPERTS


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
    brain = SimpleNamespace(cfg=ArtiBrainConfig(), plan=[close], k=1, opened={"top": own}, phases={}, events=[],
                            budget=250, verifier=Verifier(), part_expert=lambda env, primitive: "drawer_ik@3")
    step = TrajectoryStep(brain, close, joint)
    step.env, step.attempt, step.start, step.hits = u, 0, 0, []
    step._transfer(0)
    (entry,) = step.log["approach"]
    assert entry["source"] == "this episode's opening" and "skipped" not in entry
    assert entry["trajectory"]["points"] == len(path) + 1 and step.replay
    assert "close top: undo the opening" in brain.phases
    t, obs = 0, None
    while (action := step.act(t, obs)) is not None:
        env.step(action)
        t += 1
    closed = part_state(u, joint, "close")["open_fraction"]
    env.close()
    assert closed < 0.1 < opened
    # judged once, after the queue (this scene's own predicate is the opening's: unmet, and no retry is left)
    assert [v["open_fraction"] for v in brain.verifier.history] == [closed]
