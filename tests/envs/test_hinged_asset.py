import gymnasium as gym
import numpy as np
import pytest
import sapien

import artibench.envs.registry  # noqa: F401
from artibench.envs.assets.hinged import HingedSpec


@pytest.mark.parametrize("hinge", ["left", "right", "bottom"])
def test_a_closed_door_rests(hinge):
    env = gym.make("ArtiCloseHinged-v1", obs_mode="state_dict", control_mode="pd_joint_pos",
                   hinged={"size": [0.4, 0.5, 0.4], "hinge": hinge}, initial_open_fraction=0.0)
    env.reset(seed=0)
    u = env.unwrapped
    hold = np.concatenate([u.agent.robot.get_qpos()[0, :7].numpy(), [1.0]])
    for _ in range(60):
        env.step(hold)
    q = float(u.cabinet.get_qpos()[0, 0])
    env.close()
    assert abs(q) < 1e-3


def test_positive_angles_open_the_door_outward():
    """A side door's free edge moves toward the robot (−x in the world: the object faces it)."""
    env = gym.make("ArtiCloseHinged-v1", obs_mode="state_dict", control_mode="pd_joint_pos",
                   hinged={"size": [0.4, 0.5, 0.4], "hinge": "left"}, initial_open_fraction=0.0, placement_yaw=0.0)
    env.reset(seed=0)
    u = env.unwrapped
    panel = sapien.Pose(HingedSpec(size=(0.4, 0.5, 0.4)).door_box()[0])  # the panel's centre, door frame
    closed = u.target_link.pose.sp * panel
    u.cabinet.set_qpos(u.cabinet.get_qpos() + 0.8)
    opened = u.target_link.pose.sp * panel
    env.close()
    assert opened.p[0] < closed.p[0] - 0.05


@pytest.mark.parametrize("holds", [True, False])
def test_an_open_lid_holds_its_angle_only_with_a_holding_hinge(holds):
    """PhysX joint friction does not hold a lid against gravity; ``holds_angle`` (the default) does."""
    env = gym.make("ArtiCloseHinged-v1", obs_mode="state_dict", control_mode="pd_joint_pos", cabinet_x=0.65,
                   hinged={"size": [0.24, 0.34, 0.02], "hinge": "back_top", "limit_deg": 120, "holds_angle": holds},
                   initial_open_fraction=0.5)
    env.reset(seed=0)
    u = env.unwrapped
    q0 = float(u.cabinet.get_qpos()[0, 0])
    hold = np.concatenate([u.agent.robot.get_qpos()[0, :7].numpy(), [1.0]])
    for _ in range(40):
        env.step(hold)
    q = float(u.cabinet.get_qpos()[0, 0])
    env.close()
    if holds:
        assert abs(q - q0) < 1e-3
    else:
        assert q < q0 - 0.2  # it falls shut


def test_spec_validation_names_the_field():
    with pytest.raises(ValueError, match="hinge"):
        HingedSpec(hinge="top")
    with pytest.raises(ValueError, match="limit_deg"):
        HingedSpec(limit_deg=200)
