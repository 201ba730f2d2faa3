"""Part-aware affordance transfer: a memory entry's contact point and trajectory → the target part.

Given the source part's first-frame cloud (from the memory entry's sidecar), its contact point and
post-contact trajectory (world frame of the source episode), and the target part's cloud in the
current scene:

1. **Register** source → target with open3d: FPFH features on voxel-downsampled clouds, RANSAC
   over feature correspondences for a global initial pose, refined by point-to-point ICP. A
   second candidate starts ICP from the centroid shift alone (parts of one category mostly differ
   by placement); the candidate with the higher ICP fitness (then lower RMSE) wins.
2. **Put a floating contact back on the part**: where the transformed contact point lies farther
   off the target cloud than the source contact lay off its own cloud (by more than ``float_slack``),
   it is moved to the middle of the target surface nearest to it (the target points within
   ``cluster_radius`` of its nearest point). Measured: a box lid registered onto a trash can's
   by the centroids puts the box's handle 3 cm beyond the can's knob, in the air (the box is
   deeper); the fingers then close on nothing.
3. **Match the contact point**: the (placed) contact point is moved to the target point, within
   ``match_radius`` of it, whose FPFH descriptor is closest to the descriptor of the source point at
   the contact (the handle's local geometry: a bar's edges and corners read differently from the
   flat panel around it). Features used: FPFH (33-bin histograms of normal angles over a
   ``5 × voxel`` neighbourhood), the same features the registration uses.
4. **Transform the trajectory** with the registration and shift it by the contact correction (the
   local contact displacement, steps 2 and 3), so it starts at the matched contact point.

Every intermediate (fitness, RMSE, which initialisation won, the matched point, its displacement
and feature distance) is returned for the rollout's sidecar. Written with open3d's registration;
only the contact placement and matching (steps 2, 3) and the choice between initialisations are
hand-written.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import open3d as o3d

REG = o3d.pipelines.registration


@dataclass(frozen=True)
class TransferConfig:
    """Registration and matching settings (metres)."""

    voxel: float = 0.01
    ransac_iterations: int = 100_000
    match_radius: float = 0.02  # how far the feature match may move the transformed contact point
    match_gain: float = 0.5  # move only to a point whose FPFH distance is below gain × that of the nearest point
    float_slack: float | None = 0.01  # a contact this much farther off the part than at the source floats (None: off)
    cluster_radius: float = 0.02  # the target surface a floating contact is put on: points this near its nearest
    seed: int = 0  # open3d's RANSAC is random: seeded for reproducible transfers

    def __post_init__(self) -> None:
        if self.float_slack is not None and self.float_slack < 0:
            raise ValueError(f"TransferConfig.float_slack must be >= 0 or None, got {self.float_slack!r}")
        for name in ("voxel", "match_radius", "cluster_radius"):
            if getattr(self, name) <= 0:
                raise ValueError(f"TransferConfig.{name} must be > 0, got {getattr(self, name)!r}")
        if self.ransac_iterations < 1:
            raise ValueError(f"TransferConfig.ransac_iterations must be >= 1, got {self.ransac_iterations}")


@dataclass
class TransferResult:
    contact_point: np.ndarray  # (3,) world, target scene
    trajectory: np.ndarray  # (N, 3) world, target scene
    transform: np.ndarray  # (4, 4) source → target
    fitness: float  # ICP inlier fraction of the source points
    inlier_rmse: float  # metres
    init: str  # "ransac" | "centroid": which initialisation won
    contact_correction: np.ndarray  # (3,) matched point − transformed contact point (placement + match)
    feature_distance: float  # FPFH distance of the match (inf when no target point was in range)
    placed: np.ndarray | None = None  # (3,) the floating contact's move onto the part (step 2), None: it was on it

    def log(self) -> dict:
        """JSON-ready intermediates for the sidecar."""
        out = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in asdict(self).items()}
        out["feature_distance"] = None if not np.isfinite(self.feature_distance) else self.feature_distance
        return out


def _cloud(points: np.ndarray, voxel: float) -> tuple[o3d.geometry.PointCloud, np.ndarray]:
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    pts = pts[np.isfinite(pts).all(axis=1)]
    if len(np.unique(pts, axis=0)) < 8:
        raise ValueError(f"a part cloud needs at least 8 distinct points, got {len(np.unique(pts, axis=0))}")
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts)).voxel_down_sample(voxel)
    pcd.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=2.5 * voxel, max_nn=30))
    fpfh = REG.compute_fpfh_feature(pcd, o3d.geometry.KDTreeSearchParamHybrid(radius=5 * voxel, max_nn=100))
    return pcd, np.asarray(fpfh.data).T  # (n, 33)


def register(source: np.ndarray, target: np.ndarray, cfg: TransferConfig | None = None):
    """Rigid source → target registration of two part clouds ((N, 3), (M, 3) world points).

    Returns:
        (transform (4, 4), fitness, inlier RMSE, which init won, the clouds and their features).
    """
    cfg = cfg or TransferConfig()
    src, fs = _cloud(source, cfg.voxel)
    tgt, ft = _cloud(target, cfg.voxel)
    o3d.utility.random.seed(cfg.seed)
    dist = 1.5 * cfg.voxel
    f_src, f_tgt = REG.Feature(), REG.Feature()
    f_src.data, f_tgt.data = fs.T.copy(), ft.T.copy()
    ransac = REG.registration_ransac_based_on_feature_matching(
        src, tgt, f_src, f_tgt, True, dist, REG.TransformationEstimationPointToPoint(False), 3,
        [REG.CorrespondenceCheckerBasedOnEdgeLength(0.9), REG.CorrespondenceCheckerBasedOnDistance(dist)],
        REG.RANSACConvergenceCriteria(cfg.ransac_iterations, 0.999))
    shift = np.eye(4)
    shift[:3, 3] = np.asarray(tgt.get_center()) - np.asarray(src.get_center())
    best = None
    for name, init in (("ransac", ransac.transformation), ("centroid", shift)):
        icp = REG.registration_icp(src, tgt, 2 * cfg.voxel, init, REG.TransformationEstimationPointToPoint(),
                                   REG.ICPConvergenceCriteria(max_iteration=60))
        key = (icp.fitness, -icp.inlier_rmse)
        if best is None or key > best[0]:
            best = (key, name, icp)
    _, name, icp = best
    return np.asarray(icp.transformation), float(icp.fitness), float(icp.inlier_rmse), name, (src, fs, tgt, ft)


def _apply(transform: np.ndarray, points: np.ndarray) -> np.ndarray:
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return pts @ transform[:3, :3].T + transform[:3, 3]


def transfer_pose(pose: np.ndarray, result: TransferResult) -> tuple[np.ndarray, np.ndarray]:
    """A source-scene hand pose (7,) = xyz + quaternion (w, x, y, z) → the target scene, moved as the
    contact point was (registration, then the contact correction): (position (3,), quaternion
    (w, x, y, z) (4,)). The source episode's pre-grasp keyframe, for the keyframe approach."""
    from scipy.spatial.transform import Rotation

    pose = np.asarray(pose, dtype=np.float64).reshape(7)
    p = _apply(result.transform, pose[:3])[0] + result.contact_correction
    rot = Rotation.from_matrix(result.transform[:3, :3]) * Rotation.from_quat([*pose[4:], pose[3]])
    x, y, z, w = rot.as_quat()
    return p, np.array([w, x, y, z])


def transfer_affordance(source_cloud: np.ndarray, contact_point: np.ndarray, trajectory: np.ndarray,
                        target_cloud: np.ndarray, cfg: TransferConfig | None = None) -> TransferResult:
    """Map a contact point (3,) and trajectory (N, 3) from a source part onto a target part.

    Raises:
        ValueError: a cloud has fewer than 8 distinct points (the part is not visible enough).
    """
    cfg = cfg or TransferConfig()
    transform, fitness, rmse, init, (src, fs, tgt, ft) = register(source_cloud, target_cloud, cfg)
    contact = np.asarray(contact_point, dtype=np.float64).reshape(3)
    moved = _apply(transform, contact)[0]
    src_pts, tgt_pts = np.asarray(src.points), np.asarray(tgt.points)
    src_d = np.linalg.norm(src_pts - contact, axis=1)
    descriptor = fs[int(np.argmin(src_d))]
    placed, at = None, moved
    tgt_d = np.linalg.norm(tgt_pts - moved, axis=1)
    if cfg.float_slack is not None and tgt_d.min() > src_d.min() + cfg.float_slack:
        surface = tgt_pts[np.linalg.norm(tgt_pts - tgt_pts[int(np.argmin(tgt_d))], axis=1) <= cfg.cluster_radius]
        at = surface.mean(axis=0)
        placed = at - moved
    near = np.flatnonzero(np.linalg.norm(tgt_pts - at, axis=1) <= cfg.match_radius)
    correction, feat = at - moved, float("inf")
    if len(near):
        d = np.linalg.norm(ft[near] - descriptor, axis=1)
        nearest = int(np.argmin(np.linalg.norm(tgt_pts[near] - at, axis=1)))
        j = int(np.argmin(d))
        feat = float(d[nearest])
        if d[j] < cfg.match_gain * d[nearest]:  # a clearly better local match: move the contact to it
            correction, feat = tgt_pts[near[j]] - moved, float(d[j])
    traj = _apply(transform, trajectory) + correction
    return TransferResult(moved + correction, traj, transform, fitness, rmse, init, correction, feat, placed)
