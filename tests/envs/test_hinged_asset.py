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


TOILET = {"size": [0.55, 0.40, 0.42], "hinge": "back_top", "limit_deg": 100, "seat": True, "plinth_height": 0.0}


def test_a_toilet_has_a_seat_under_its_lid_in_front_of_the_cistern():
    spec = HingedSpec(**{k: tuple(v) if isinstance(v, list) else v for k, v in TOILET.items()})
    assert spec.parts == ("seat", "lid")
    x_seat, depth_seat, bottom_seat, t_seat = spec.panel("seat")
    x_lid, depth_lid, bottom_lid, _ = spec.panel("lid")
    assert x_seat == pytest.approx(-0.55 / 2 + spec.tank_depth)  # in front of the cistern
    assert x_lid == pytest.approx(x_seat - t_seat)  # a raised seat's back edge clears the lid
    assert depth_lid == pytest.approx(0.55 / 2 - x_lid) and bottom_lid == pytest.approx(bottom_seat + t_seat)
    with pytest.raises(ValueError, match="no hinged part 'door'"):
        spec.panel("door")


@pytest.mark.parametrize("part", ["seat", "lid"])
def test_the_toilet_task_moves_its_own_part_and_the_other_stays(part):
    """The seat's task starts with the lid standing open at its limit; the lid's with the seat down.
    Both rest (the lid leans back against nothing: the cistern stands clear of it)."""
    env = gym.make("ArtiCloseHinged-v1", obs_mode="state_dict", control_mode="pd_joint_pos", hinged=TOILET,
                   part=part, initial_open_fraction=0.4, cabinet_x=0.75)
    env.reset(seed=0)
    u = env.unwrapped
    names = [j.name for j in u.cabinet.active_joints]
    assert names[u.target_qidx] == f"{part}_joint" and u.target_link.name.endswith(part)
    q0 = u.cabinet.get_qpos()[0].numpy().copy()
    other = names.index("lid_joint" if part == "seat" else "seat_joint")
    assert q0[u.target_qidx] == pytest.approx(0.4 * u.joint_limit, abs=1e-5)
    assert q0[other] == pytest.approx(u.joint_limit if part == "seat" else 0.0, abs=1e-5)
    hold = np.concatenate([u.agent.robot.get_qpos()[0, :7].numpy(), [1.0]])
    for _ in range(40):
        env.step(hold)
    drift = np.abs(u.cabinet.get_qpos()[0].numpy() - q0).max()
    env.close()
    assert drift < 1e-3


def test_a_seat_needs_a_lid_and_a_hinged_env_names_a_missing_part():
    with pytest.raises(ValueError, match="seat needs a back_top hinge"):
        HingedSpec(hinge="left", seat=True)
    with pytest.raises(ValueError, match="tank_depth"):
        HingedSpec(size=(0.3, 0.3, 0.3), hinge="back_top", seat=True, tank_depth=0.2)
    with pytest.raises(ValueError, match="no part 'seat'"):
        gym.make("ArtiCloseHinged-v1", obs_mode="state_dict", hinged={"hinge": "back_top"}, part="seat")
