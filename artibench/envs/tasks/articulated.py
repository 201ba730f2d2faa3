"""The articulated-task base: a Panda arm, one procedural articulated object and its target part.

Every part task (``drawer.py``, ``hinged.py``) and every chain (``chain.py``) is one of these. The
base owns what they share: the cameras, the object's placement and the arm's start (drawn from the
episode seed), distractors, the versioned success predicate on the target joint, and the
observation. A task builds its object (``_build_object``) and states its part's privileged
geometry (``joint_limit``, ``handle_pose``, ``pull_direction``), which the experts and the physics
gate read.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import sapien
import torch
from mani_skill.agents.robots import PandaWristCam
from mani_skill.envs.sapien_env import BaseEnv
from mani_skill.sensors.camera import CameraConfig
from mani_skill.utils import sapien_utils
from mani_skill.utils.building.ground import build_ground
from mani_skill.utils.structs.pose import Pose
from mani_skill.utils.structs.types import SimConfig

from artibench.envs.lean_visuals import MOUNT_TRIANGLES, lighten_link
from artibench.envs.predicates import get_predicate
from artibench.envs.scenery import build_scenery, check_scenery

#: Sensor uid in ManiSkill → camera key in ArtiBench datasets (``observation.images.<key>``).
CAMERAS = {"front": "front_camera", "wrist": "hand_camera"}
CAMERA_SIZE = 128
CONTROL_FREQ = 20  # Hz: one stored frame per control step

#: named initial arm poses (7 joints + 2 fingers). "rest" is ManiSkill's Panda keyframe, its TCP
#: low and 0.62 m forward; "retracted" (solved with SAPIEN's IK for a TCP at (0.30, 0, 0.55),
#: gripper down) keeps the arm clear of parts that start open toward it.
ROBOT_POSES = {
    "retracted": [-0.0046, -0.7632, -0.0031, -2.1806, 0.0113, 1.4364, 0.7796, 0.04, 0.04],
}


class ArticulatedTaskEnv(BaseEnv):
    """
    A Panda arm before one articulated object whose target part is to be moved (not registered
    itself: each task subclasses it).

    **Randomizations:**
    - the object's position on the floor: x in ``cabinet_x ± placement_xy[0]``, y in
      ``cabinet_y ± placement_xy[1]`` (metres);
    - the object's yaw about +z: ``π ± placement_yaw`` (it faces the robot);
    - the robot's initial joint positions: the ``robot_init`` pose plus uniform noise of
      ``robot_init_qpos_noise`` rad on each arm joint;
    - ``distractors`` procedural boxes (size and colour fixed per index) on the floor beside
      the object, each at a random spot 0.35–0.60 m to its left or right.
    ``scenery`` names the domain's static room (``artibench.envs.scenery``); ``None``: the bare floor.
    All randomness is drawn from the episode seed given to ``reset(seed=...)``.

    **Success Conditions:**
    The versioned predicate ``predicate`` holds on the target part's joint: see
    ``artibench.envs.predicates``.
    """

    SUPPORTED_ROBOTS = ["panda_wristcam", "panda"]
    agent: PandaWristCam

    def __init__(
        self,
        *args,
        cabinet_x: float,
        predicate: str,
        cabinet_y: float = 0.0,
        placement_xy: tuple[float, float] = (0.04, 0.08),
        placement_yaw: float = np.deg2rad(10.0),
        robot_init_qpos_noise: float = 0.02,
        initial_open_fraction: float = 0.0,
        robot_init: str = "rest",
        distractors: int = 0,
        scenery: str | None = None,
        robot_uids: str = "panda_wristcam",
        lean_visuals: bool = True,
        **kwargs,
    ):
        self.lean_visuals = bool(lean_visuals)
        self.cabinet_x, self.cabinet_y = float(cabinet_x), float(cabinet_y)
        self.placement_xy = tuple(float(v) for v in placement_xy)
        self.placement_yaw = float(placement_yaw)
        self.robot_init_qpos_noise = float(robot_init_qpos_noise)
        self.predicate = get_predicate(predicate)
        if not 0.0 <= initial_open_fraction <= 1.0:
            raise ValueError(f"initial_open_fraction must be in [0, 1], got {initial_open_fraction}")
        self.initial_open_fraction = float(initial_open_fraction)
        if robot_init != "rest" and robot_init not in ROBOT_POSES:
            raise ValueError(f"robot_init must be 'rest' or one of {sorted(ROBOT_POSES)}, got {robot_init!r}")
        self.robot_init = robot_init
        if not 0 <= int(distractors) <= 6:
            raise ValueError(f"distractors must be in 0..6, got {distractors}")
        self.n_distractors = int(distractors)
        self.scenery_name = check_scenery(scenery)
        super().__init__(*args, robot_uids=robot_uids, **kwargs)

    # ------------------------------------------------------------------ configuration
    @property
    def _default_sim_config(self):
        return SimConfig(sim_freq=100, control_freq=CONTROL_FREQ)

    @property
    def _default_sensor_configs(self):
        # Looks over the robot's right shoulder at the cabinet front.
        pose = sapien_utils.look_at(eye=[0.05, -0.55, 0.95], target=[0.62, 0.0, 0.42])
        return [CameraConfig(CAMERAS["front"], pose=pose, width=CAMERA_SIZE, height=CAMERA_SIZE,
                             fov=1.1, near=0.01, far=5.0)]

    @property
    def _default_human_render_camera_configs(self):
        pose = sapien_utils.look_at([-0.3, -1.0, 1.1], [0.6, 0.0, 0.4])
        return CameraConfig("render_camera", pose=pose, width=512, height=512, fov=1.0)

    # ------------------------------------------------------------------ hooks
    def _load_agent(self, options: dict):
        super()._load_agent(options, sapien.Pose(p=[0, 0, 0]))
        if self.lean_visuals:
            self._drop_unseen_visuals()

    def _drop_unseen_visuals(self) -> None:
        """Draw the wrist camera mount (425 k of the scene's 581 k triangles) from a decimated copy
        (``envs/lean_visuals.py``): an expert episode records at ≈ 94 instead of ≈ 157 ms per frame;
        over it 59 of 119 front frames differ in at most 12 of 49 152 values, the wrist frames not
        at all (``python bench/render_lean.py``); tests/envs/test_render_cost.py checks that the
        pictures at rest are identical."""
        lighten_link(self.agent.robot.links_map.get("camera_link"), MOUNT_TRIANGLES)

    # ------------------------------------------------------------------ the task's object
    def _build_object(self, pose: sapien.Pose):
        """Build the articulated object; return it with its target link and joint names."""
        raise NotImplementedError

    @property
    def joint_limit(self) -> float:
        """Upper limit of the target joint (m or rad)."""
        raise NotImplementedError

    def handle_pose(self) -> sapien.Pose:
        """World pose of the target part's grasp point."""
        raise NotImplementedError

    def pull_direction(self) -> np.ndarray:
        """Unit vector, world frame: the way the target part opens (or a hand backs off its handle)."""
        raise NotImplementedError

    def _load_scene(self, options: dict):
        self.ground = build_ground(self.scene)
        self.scenery = build_scenery(self.scene, self.scenery_name)
        # ``cabinet`` is the articulated object of the task, whatever its kind
        self.cabinet, link, joint = self._build_object(sapien.Pose(p=[self.cabinet_x, 0, 0], q=[0, 0, 0, 1]))
        self.target_link = self.cabinet.links_map[link]
        self.target_joint = self.cabinet.joints_map[joint]
        self.target_qidx = [j.name for j in self.cabinet.active_joints].index(
            self.target_joint.name
        )
        self.distractors = []
        for i in range(self.n_distractors):
            half = [0.03 + 0.01 * (i % 3), 0.03 + 0.015 * ((i + 1) % 3), 0.04 + 0.02 * (i % 2)]
            color = [(0.8, 0.2, 0.2, 1), (0.2, 0.6, 0.3, 1), (0.2, 0.3, 0.8, 1)][i % 3]
            b = self.scene.create_actor_builder()
            b.add_box_collision(half_size=half, density=300)
            b.add_box_visual(half_size=half, material=sapien.render.RenderMaterial(base_color=color))
            b.initial_pose = sapien.Pose([0.5, 1.0 + 0.3 * i, half[2]])
            self.distractors.append((b.build(name=f"distractor_{i}"), half))

    def _initialize_episode(self, env_idx: torch.Tensor, options: dict):
        b = len(env_idx)
        rng = self._batched_episode_rng[env_idx]
        dx = rng.uniform(-self.placement_xy[0], self.placement_xy[0])
        dy = rng.uniform(-self.placement_xy[1], self.placement_xy[1])
        dyaw = rng.uniform(-self.placement_yaw, self.placement_yaw)
        p = np.stack([self.cabinet_x + dx, self.cabinet_y + dy, np.zeros(b)], axis=-1)
        yaw = np.pi + dyaw
        q = np.stack([np.cos(yaw / 2), np.zeros(b), np.zeros(b), np.sin(yaw / 2)], axis=-1)
        self.cabinet.set_pose(Pose.create_from_pq(p=torch.tensor(p, dtype=torch.float32),
                                                  q=torch.tensor(q, dtype=torch.float32)))
        self.cabinet.set_qpos(self._initial_cabinet_qpos(b))
        self.cabinet.set_qvel(torch.zeros((b, self.cabinet.max_dof)))

        for i, (actor, half) in enumerate(self.distractors):
            side = 1.0 if i % 2 == 0 else -1.0  # alternate sides so they never stack
            off = rng.uniform(0.35, 0.60)
            along = rng.uniform(-0.15, 0.15) + 0.12 * (i // 2)
            pos = np.stack([p[:, 0] + along, p[:, 1] + side * (off + 0.2 * (i // 2)), np.full(b, half[2])], -1)
            actor.set_pose(Pose.create_from_pq(p=torch.tensor(pos, dtype=torch.float32)))

        rest = (self.agent.keyframes["rest"].qpos if self.robot_init == "rest"
                else np.asarray(ROBOT_POSES[self.robot_init]))
        noise = rng.uniform(-self.robot_init_qpos_noise, self.robot_init_qpos_noise, size=(7,))
        qpos = np.tile(rest, (b, 1))
        qpos[:, :7] += noise.reshape(b, 7)
        self.agent.reset(torch.tensor(qpos, dtype=torch.float32))

    def _initial_cabinet_qpos(self, b: int) -> torch.Tensor:
        """(b, dof) joint positions at reset: the target part at ``initial_open_fraction``, others shut."""
        q_cab = torch.zeros((b, self.cabinet.max_dof))
        q_cab[:, self.target_qidx] = self.initial_open_fraction * self.joint_limit
        return q_cab

    def evaluate(self) -> dict[str, torch.Tensor]:
        q = self.cabinet.get_qpos()[:, self.target_qidx]
        result = self.predicate(q, torch.full_like(q, self.joint_limit))
        result["drawer_qpos"] = q
        return result

    def _get_obs_extra(self, info: dict) -> dict[str, Any]:
        return dict(tcp_pose=self.agent.tcp.pose.raw_pose)

    def _get_obs_sensor_data(self, apply_texture_transforms: bool = True) -> dict:
        # rendered on the GPU (``render_backend gpu``), ManiSkill returns the pictures as CUDA tensors
        # and the rest of an observation on the simulation's device, the CPU; the pictures join the
        # rest there, where the recorder, the experts and the agents read them (a no-op on the CPU)
        data = super()._get_obs_sensor_data(apply_texture_transforms)
        return {uid: {k: v.to(self.device) if isinstance(v, torch.Tensor) else v for k, v in images.items()}
                for uid, images in data.items()}

    def compute_dense_reward(self, obs: Any, action: torch.Tensor, info: dict):
        # Progress along the joint: the benchmark reports success, the reward is for RL users.
        return info["open_fraction"]

    def compute_normalized_dense_reward(self, obs: Any, action: torch.Tensor, info: dict):
        return self.compute_dense_reward(obs=obs, action=action, info=info)

    @property
    def camera_size(self) -> int:
        """Side of every (square) camera image, in pixels."""
        return CAMERA_SIZE

    def object_names(self) -> dict[int, str]:
        """Segmentation id → entity name, for the sidecar's legend."""
        return {int(k): v.name for k, v in self.segmentation_id_map.items()}
