import gymnasium as gym
import numpy as np
import pytest

import artibench.envs.registry  # noqa: F401
from artibench.envs.assets.cabinet import CabinetSpec

SPECS = [
    {},
    {"n_drawers": 4, "drawer_height": 0.11, "handle_shape": "knob"},
    {"n_drawers": 2, "width": 0.7, "joint_limit": 0.2, "joint_friction": 0.0, "joint_damping": 0.0},
]


@pytest.mark.parametrize("spec", SPECS, ids=["default", "4-knob", "2-wide-frictionless"])
def test_cabinet_is_at_rest_for_5_seconds(spec):
    env = gym.make("ArtiOpenDrawer-v1", obs_mode="state_dict", control_mode="pd_joint_pos",
                   cabinet=spec, drawer_index=0)
    env.reset(seed=3)
    u = env.unwrapped
    q0 = u.cabinet.get_qpos()[0].numpy().copy()
    hold = np.concatenate([u.agent.robot.get_qpos()[0, :7].numpy(), [1.0]])
    steps = int(5.0 * u.control_freq)
    worst = 0.0
    for _ in range(steps):
        env.step(hold)
        worst = max(worst, float(np.abs(u.cabinet.get_qpos()[0].numpy() - q0).max()))
    env.close()
    assert worst < 1e-3, f"a drawer drifted {worst * 1000:.2f} mm at rest"


def test_spec_validation_names_the_field():
    with pytest.raises(ValueError, match="n_drawers"):
        CabinetSpec(n_drawers=0)
    with pytest.raises(ValueError, match="handle_shape"):
        CabinetSpec(handle_shape="hook")
    with pytest.raises(ValueError, match="joint_limit"):
        CabinetSpec(joint_limit=0.9)


def test_drawer_geometry_is_from_the_top():
    s = CabinetSpec(n_drawers=3)
    zs = [s.drawer_center_z(k) for k in range(3)]
    assert zs[0] > zs[1] > zs[2] > s.plinth_height
    with pytest.raises(ValueError, match="out of range"):
        s.drawer_center_z(3)
