"""Part-aware transfer between real simulated cabinets, and the verifier on a deliberately failed step."""

import numpy as np
import pytest

from artibench.agent.reasoner import PlanStep
from artibench.agent.transfer import TransferConfig, transfer_affordance
from artibench.agent.verifier import Verifier, VerifierError
from artibench.datasets.suite import load_suite
from artibench.datasets.tasks import get_task
from artibench.envs.factory import make_env
from artibench.envs.part_view import capture_part
from artibench.envs.registry import EXPERTS
from artibench.envs.suite_envs import task_spec_for

SUITE = load_suite("artibench-s")


def part_and_contact(vid: str, seed: int):
    """The target part's first-frame cloud and the expert's contact point (from simulator state)."""
    spec = task_spec_for(SUITE, SUITE.variations[vid])
    env = make_env(spec)
    try:
        obs, _ = env.reset(seed=seed)
        cloud = capture_part(obs, env.unwrapped)["cloud"]
        expert = EXPERTS[spec.expert]()
        expert.reset(env.unwrapped)
        aff = expert.summary()["affordance"]
    finally:
        env.close()
    return cloud, np.asarray(aff["contact_point"]), np.asarray(aff["trajectory"])


@pytest.fixture(scope="module")
def source():
    return part_and_contact("open_drawer/drawer/top", 3)


@pytest.mark.parametrize("vid, seed, tolerance", [
    ("open_drawer/drawer/top@L0", 11, 0.01),  # the same drawer, a novel placement (measured 0.2 cm)
    ("open_drawer2/drawer2/top", 4, 0.02),  # the other cabinet: wider, longer handle (measured 1.0 cm)
    ("open_drawer/drawer/middle", 7, 0.01),  # another part of the same cabinet (measured 0.1 cm)
])
def test_contact_point_transfers_between_cabinets_within_the_stated_error(source, vid, seed, tolerance):
    target = part_and_contact(vid, seed)
    res = transfer_affordance(*source, target[0])
    assert np.linalg.norm(res.contact_point - target[1]) < tolerance
    assert res.fitness > 0.9 and res.trajectory.shape == source[2].shape
    assert np.allclose(res.trajectory[0], res.contact_point)  # the trajectory starts at the transferred contact
    # pulling out: the transferred trajectory moves the way the target's expert pulls (cosine > 0.9)
    a, b = res.trajectory[-1] - res.trajectory[0], target[2][-1] - target[2][0]
    assert a @ b / np.linalg.norm(a) / np.linalg.norm(b) > 0.9
    log = res.log()
    assert {"fitness", "inlier_rmse", "init", "contact_correction", "transform", "placed"} <= set(log)
    assert res.placed is None  # the contact lands on the target's handle: nothing to put back on the part


def test_a_contact_left_floating_off_the_target_is_put_back_on_its_handle():
    # the box lid is deeper than the trash can's: registered by the centroids, the box's handle
    # lands beyond the can's knob, in the air (measured 3.3 cm off; placed: 1.2 cm)
    box = part_and_contact("open_box/box/lid", 3)
    cloud, knob, _ = part_and_contact("open_trashcan/trashcan/lid", 9)
    floating = transfer_affordance(*box, cloud, TransferConfig(float_slack=None))
    placed = transfer_affordance(*box, cloud)
    assert floating.placed is None and np.linalg.norm(floating.contact_point - knob) > 0.025
    assert placed.placed is not None and np.linalg.norm(placed.contact_point - knob) < 0.015
    np.testing.assert_allclose(placed.trajectory[0], placed.contact_point)  # the trajectory moved with it
    np.testing.assert_allclose(placed.transform, floating.transform)  # the registration is the same
    with pytest.raises(ValueError, match="float_slack must be >= 0"):
        TransferConfig(float_slack=-0.01)


def test_transfer_is_reproducible_and_refuses_an_empty_part(source):
    target = part_and_contact("open_drawer2/drawer2/top", 4)
    a, b = (transfer_affordance(*source, target[0]) for _ in range(2))
    assert np.array_equal(a.contact_point, b.contact_point)
    with pytest.raises(ValueError, match="at least 8 distinct points"):
        transfer_affordance(*source, np.zeros((256, 3)))
    with pytest.raises(ValueError, match="voxel must be > 0"):
        TransferConfig(voxel=0)


def test_the_verifier_catches_a_deliberately_failed_step():
    spec = get_task("open_drawer")
    env = make_env(spec, obs_mode="state_dict")
    step = PlanStep("open", "drawer", "top", None, {"predicate": "part_open", "part": "top"})
    try:
        env.reset(seed=0)
        hold = env.unwrapped.agent.robot.get_qpos()[0, :8].cpu().numpy()
        for _ in range(10):  # the "attempt": hold still instead of pulling
            env.step(hold)
        v = Verifier()
        verdict = v.check(env.unwrapped, step, "drawer_0_joint", 10)
        assert not verdict.met and verdict.evidence["open_fraction"] < 0.05
        assert verdict.evidence["predicate_version"] == "prismatic_open@1"
        cab = env.unwrapped.cabinet  # now open the drawer in the simulator: the same check must pass
        q = cab.get_qpos()
        q[:, 0] = 0.25
        cab.set_qpos(q)
        assert v.check(env.unwrapped, step, "drawer_0_joint", 11).met
        assert not v.check(env.unwrapped, step, "drawer_1_joint", 11).met  # another part: still shut
        assert [h["met"] for h in v.history] == [False, True, False]
        with pytest.raises(VerifierError, match="no joint 'lid_joint'"):
            v.check(env.unwrapped, step, "lid_joint", 12)
        with pytest.raises(VerifierError, match="the scene has no rigid item"):
            v.check(env.unwrapped, PlanStep("pick", "pen", None, None, {"predicate": "item_grasped"}), None, 12)
    finally:
        env.close()


def test_a_pose_moves_with_the_registration_and_the_contact_correction():
    from scipy.spatial.transform import Rotation

    from artibench.agent.transfer import TransferResult, transfer_pose

    turn = Rotation.from_euler("z", 30, degrees=True)
    transform = np.eye(4)
    transform[:3, :3], transform[:3, 3] = turn.as_matrix(), [0.1, -0.2, 0.05]
    result = TransferResult(np.zeros(3), np.zeros((2, 3)), transform, 1.0, 0.0, "ransac",
                            np.array([0.0, 0.01, 0.0]), 0.0)
    hand = Rotation.from_euler("xy", [90, 20], degrees=True)
    x, y, z, w = hand.as_quat()
    p, q = transfer_pose(np.array([0.5, 0.0, 0.3, w, x, y, z]), result)
    np.testing.assert_allclose(p, turn.apply([0.5, 0.0, 0.3]) + [0.1, -0.19, 0.05], atol=1e-12)
    got = Rotation.from_quat([*q[1:], q[0]])
    assert (got * (turn * hand).inv()).magnitude() < 1e-9
