"""Hand-space actions: the dataset's joint targets ↔ target poses of the hand, by the Panda's kinematics.

With ``ArtiDiffusionConfig.action_space == "tcp"`` the policy predicts, for every step of a chunk, the
hand's (TCP's) target pose beside the arm's seven joint targets. One such action, (17,) float32::

    [0:3]    target position, metres: relative to the contact point for artidiffusion, world frame for dp
    [3:9]    target rotation, world frame: the first two columns of its rotation matrix (continuous,
             unlike a quaternion's sign or Euler angles; Zhou et al., "On the Continuity of Rotation
             Representations in Neural Networks", 2019)
    [9]      the gripper target, as stored
    [10:17]  the stored joint targets: the arm posture, which a hand pose leaves open

Training converts the stored joint targets by forward kinematics; inference solves inverse kinematics
for the predicted pose, seeded at the predicted joints, so the environment's ``pd_joint_pos``
controller and the stored action stream stay as they are. The pose gives the precision, the joints
the posture: the Panda has seven joints for a six-dimensional pose, and near joint 2 ≈ 0 (joints 1
and 3 in line) IK seeded at the arm's current joints was measured to wander 0.44 rad along that
redundancy within one chunk, while IK seeded at the demo's own targets lands on them.

Why a hand space: the suite policy in joint space fits its demos to 0.05 rad per joint and then stops
2–6 cm short of the handle it should grasp (docs/BENCHMARKS.md), because a few hundredths of a radian
at the shoulder move the hand by centimetres, and reaching a handle means learning the arm's inverse
kinematics. Relative to the contact point the grasp pose is nearly the same in every scene, and the
post-contact motion is the affordance trajectory the policy is conditioned on.

The robot's base pose is not part of the observation; it is recovered per frame from the state, as
``T_world_tcp(state) · FK(q)⁻¹`` (the state holds both the joints and the hand's world pose).
Kinematics are SAPIEN's pinocchio wrapper over ManiSkill's own Panda description (``panda_v2.urdf``),
built once per process from the file (no scene, no renderer).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.spatial.transform import Rotation

from artibench.datasets import features as F

#: width of one hand-space action
TCP_ACTION_DIM = 17
_Q = slice(0, 9)  # the 9 joint positions inside observation.state
_TCP = slice(len(F.PANDA_JOINTS), len(F.PANDA_JOINTS) + 7)  # tcp xyz + quaternion (w, x, y, z)
IK_ITERATIONS = 200


class PandaKinematics:
    """Forward and inverse kinematics of the Panda's TCP (``panda_hand_tcp``), in the robot's base frame."""

    def __init__(self):
        from xml.etree import ElementTree

        from mani_skill import PACKAGE_ASSET_DIR
        from sapien.wrapper.pinocchio_model import PinocchioModel

        urdf = open(f"{PACKAGE_ASSET_DIR}/robots/panda/panda_v2.urdf").read()
        # the kinematic tree alone, from the description itself: no scene, no renderer
        self._pm = PinocchioModel(urdf, [0.0, 0.0, -9.81])
        self._pm.set_joint_order(F.PANDA_JOINTS)  # observation.state's order, ManiSkill's
        self._pm.set_link_order(["panda_hand_tcp"])
        self._tcp = 0
        limits = {j.get("name"): j.find("limit") for j in ElementTree.fromstring(urdf).iter("joint")}
        self._limits = np.array([[float(limits[n].get("lower")), float(limits[n].get("upper"))]
                                 for n in F.PANDA_JOINTS])  # (9, 2)

    @property
    def limits(self) -> np.ndarray:
        """(9, 2) lower and upper position limits of the joints, observation.state's order (a copy)."""
        return self._limits.copy()

    def fk(self, q: np.ndarray) -> np.ndarray:
        """(N, 9) joint positions → (N, 4, 4) TCP poses in the base frame."""
        out = np.empty((len(q), 4, 4))
        for i, qi in enumerate(np.asarray(q, dtype=np.float64)):
            self._pm.compute_forward_kinematics(qi)
            out[i] = self._pm.get_link_pose(self._tcp).to_transformation_matrix()
        return out

    def ik(self, target: np.ndarray, seed: np.ndarray) -> np.ndarray:
        """(4, 4) base-frame TCP pose, (9,) seed → (9,) joints within the arm's limits.

        Pinocchio's CLIK ignores joint limits. Where its solution leaves them (the suite's demos hold
        joint 5 at its limit for whole approaches), the joints past a limit are clamped and held, and
        the others solved again: the hand gets the closest pose the limited arm has, instead of the
        clamped solution's (measured 0.3° off on the quickstart's demos). The solution is kept even
        where the iteration did not converge (an out-of-reach target): the closest pose it found is
        what the PD controller can follow.
        """
        import sapien

        pose = sapien.Pose(target.astype(np.float32))
        lo, hi = self._limits[:7, 0], self._limits[:7, 1]
        mask = np.r_[np.ones(7, dtype=int), 0, 0]
        q = np.asarray(seed, dtype=np.float64)
        for _ in range(2):
            q, _ok, _err = self._pm.compute_inverse_kinematics(
                self._tcp, pose, initial_qpos=q, active_qmask=mask.tolist(), max_iterations=IK_ITERATIONS)
            q = np.asarray(q, dtype=np.float64)
            out = (q[:7] < lo) | (q[:7] > hi)
            if not out.any():
                break
            q[:7] = np.clip(q[:7], lo, hi)
            mask[:7][out] = 0
        q[:7] = np.clip(q[:7], lo, hi)
        return q


@lru_cache(maxsize=1)
def kinematics() -> PandaKinematics:
    """The process's one kinematics model, built on first use (it imports ManiSkill for its asset path)."""
    return PandaKinematics()


# ---------------------------------------------------------------- rotation and pose helpers
def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """(N, 4) quaternions (w, x, y, z, ManiSkill's order; normalised here) → (N, 3, 3), by scipy."""
    q = np.asarray(q, dtype=np.float64)
    return Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix()  # scipy's order is (x, y, z, w)


def rot6d(R: np.ndarray) -> np.ndarray:
    """(N, 3, 3) → (N, 6): the first two columns, column-major."""
    return np.concatenate([R[:, :, 0], R[:, :, 1]], axis=-1)


def from_rot6d(x: np.ndarray) -> np.ndarray:
    """(N, 6) → (N, 3, 3) by Gram–Schmidt (any two non-parallel vectors give a rotation)."""
    a, b = np.asarray(x[:, :3], dtype=np.float64), np.asarray(x[:, 3:6], dtype=np.float64)
    c1 = a / np.linalg.norm(a, axis=-1, keepdims=True)
    b = b - (c1 * b).sum(-1, keepdims=True) * c1
    c2 = b / np.linalg.norm(b, axis=-1, keepdims=True)
    return np.stack([c1, c2, np.cross(c1, c2)], axis=-1)


def world_tcp(state: np.ndarray) -> np.ndarray:
    """(N, 16) observation.state → (N, 4, 4) the hand's world pose."""
    s = np.asarray(state, dtype=np.float64)
    T = np.tile(np.eye(4), (len(s), 1, 1))
    T[:, :3, :3] = quat_to_matrix(s[:, _TCP][:, 3:])
    T[:, :3, 3] = s[:, _TCP][:, :3]
    return T


def base_poses(state: np.ndarray, kin: PandaKinematics) -> np.ndarray:
    """(N, 16) observation.state → (N, 4, 4) the robot base's world pose, ``T_world_tcp · FK(q)⁻¹``."""
    return world_tcp(state) @ np.linalg.inv(kin.fk(np.asarray(state)[:, _Q]))


# ---------------------------------------------------------------- the two conversions
def joint_to_tcp(state: np.ndarray, action: np.ndarray, contact: np.ndarray,
                 kin: PandaKinematics | None = None) -> np.ndarray:
    """Stored actions → hand-space actions, frame by frame.

    Args:
        state: (N, 16) observation.state of the frames the actions were taken in.
        action: (N, 8) their joint targets + gripper.
        contact: (N, 3) the contact point each position is taken relative to (zeros: world frame).
    Returns:
        (N, 17) float32 (layout in the module docstring).
    """
    kin = kin or kinematics()
    state, action = np.asarray(state, dtype=np.float64), np.asarray(action, dtype=np.float64)
    q = np.concatenate([action[:, :7], state[:, 7:9]], axis=1)  # fingers do not move the TCP
    target = base_poses(state, kin) @ kin.fk(q)
    pos = target[:, :3, 3] - np.asarray(contact, dtype=np.float64)
    return np.concatenate([pos, rot6d(target[:, :3, :3]), action[:, 7:8], action[:, :7]], axis=1).astype(np.float32)


def tcp_to_joint(chunk: np.ndarray, state: np.ndarray, contact: np.ndarray,
                 kin: PandaKinematics | None = None) -> np.ndarray:
    """Hand-space actions of one chunk → joint targets + gripper, (n, 17) → (n, 8) float32.

    Args:
        chunk: (n, 17) predicted actions; each step's IK is seeded at its own predicted joints.
        state: (16,) the current observation.state (the base pose comes from it; its fingers are
            carried through the IK untouched).
        contact: (3,) the contact point the positions are relative to (zeros for dp).
    """
    kin = kin or kinematics()
    state = np.asarray(state, dtype=np.float64).reshape(1, -1)
    base_inv = np.linalg.inv(base_poses(state, kin)[0])
    chunk = np.asarray(chunk, dtype=np.float64)
    R = from_rot6d(chunk[:, 3:9])
    out = np.empty((len(chunk), 8), dtype=np.float32)
    for i, a in enumerate(chunk):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R[i], a[:3] + np.asarray(contact, dtype=np.float64)
        q = kin.ik(base_inv @ T, np.r_[a[10:17], state[0, 7:9]])
        out[i, :7], out[i, 7] = q[:7], a[9]
    return out
