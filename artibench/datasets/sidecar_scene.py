"""The sidecar's 3D channels in Foxglove's well-known schemas, so that Foxglove's 3D panel draws them.

* ``/part/cloud``: the target part's first-frame points as ``foxglove.PointCloud`` (x, y, z as
  FLOAT32, 12 bytes a point, in the ``world`` frame). Sidecars of layout 1 held them as JSON
  (``{"points": [[x, y, z], …]}``); ``points_of`` reads either.
* ``/affordance/scene``: the affordance as ``foxglove.SceneUpdate``: one entity ``affordance`` with a
  sphere at the contact point and a line strip along the trajectory, in ``world``. The affordance's
  full record (target part, link, pose, source entry) stays on ``/affordance`` (JSON), which no
  Foxglove schema holds.
"""

from __future__ import annotations

import numpy as np
from foxglove_schemas_protobuf.Color_pb2 import Color
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from foxglove_schemas_protobuf.PackedElementField_pb2 import PackedElementField
from foxglove_schemas_protobuf.Point3_pb2 import Point3
from foxglove_schemas_protobuf.PointCloud_pb2 import PointCloud
from foxglove_schemas_protobuf.Pose_pb2 import Pose
from foxglove_schemas_protobuf.Quaternion_pb2 import Quaternion
from foxglove_schemas_protobuf.SceneEntity_pb2 import SceneEntity
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from foxglove_schemas_protobuf.SpherePrimitive_pb2 import SpherePrimitive
from foxglove_schemas_protobuf.Vector3_pb2 import Vector3
from google.protobuf.timestamp_pb2 import Timestamp

WORLD = "world"
CONTACT_DIAMETER = 0.02  # m: the contact point's sphere
CONTACT_COLOR = Color(r=0.9, g=0.2, b=0.1, a=1.0)
TRAJECTORY_COLOR = Color(r=0.1, g=0.8, b=0.3, a=1.0)
TRAJECTORY_WIDTH = 0.005  # m


def identity_pose() -> Pose:
    return Pose(position=Vector3(x=0.0, y=0.0, z=0.0), orientation=Quaternion(x=0.0, y=0.0, z=0.0, w=1.0))


def point_cloud(points: np.ndarray, stamp: Timestamp, frame_id: str = WORLD) -> PointCloud:
    """``points`` (n, 3) as a ``foxglove.PointCloud`` of FLOAT32 x, y, z."""
    xyz = np.ascontiguousarray(np.asarray(points, dtype=np.float32).reshape(-1, 3))
    fields = [PackedElementField(name=n, offset=4 * i, type=PackedElementField.NumericType.FLOAT32)
              for i, n in enumerate("xyz")]
    return PointCloud(timestamp=stamp, frame_id=frame_id, pose=identity_pose(), point_stride=12, fields=fields,
                      data=xyz.tobytes())


def points_of(message) -> np.ndarray:
    """(n, 3) float32 points of a ``/part/cloud`` message: a ``foxglove.PointCloud`` (layout 2) or the
    JSON dict of layout 1.

    Raises:
        ValueError: a point cloud without FLOAT32 x, y, z fields.
    """
    if isinstance(message, dict):
        return np.array(message["points"], dtype=np.float32).reshape(-1, 3)
    offsets = {f.name: f.offset for f in message.fields if f.type == PackedElementField.NumericType.FLOAT32}
    if not {"x", "y", "z"} <= offsets.keys() or message.point_stride % 4:
        raise ValueError("/part/cloud: a PointCloud without FLOAT32 x, y, z fields")
    flat = np.frombuffer(message.data, dtype=np.float32).reshape(-1, message.point_stride // 4)
    return np.ascontiguousarray(flat[:, [offsets[k] // 4 for k in "xyz"]])


def affordance_scene(affordance: dict, stamp: Timestamp) -> SceneUpdate | None:
    """The affordance's contact point (a sphere) and trajectory (a line strip) as a
    ``foxglove.SceneUpdate``; None when it has neither (a failed or scripted episode may not)."""
    contact, trajectory = affordance.get("contact_point"), affordance.get("trajectory") or []
    if contact is None and not trajectory:
        return None
    entity = SceneEntity(timestamp=stamp, frame_id=affordance.get("frame") or WORLD, id="affordance",
                         frame_locked=False)
    if contact is not None:
        x, y, z = (float(v) for v in contact)
        entity.spheres.append(SpherePrimitive(
            pose=Pose(position=Vector3(x=x, y=y, z=z), orientation=Quaternion(w=1.0)),
            size=Vector3(x=CONTACT_DIAMETER, y=CONTACT_DIAMETER, z=CONTACT_DIAMETER), color=CONTACT_COLOR))
    if len(trajectory) >= 2:
        entity.lines.append(LinePrimitive(
            type=LinePrimitive.Type.LINE_STRIP, pose=identity_pose(), thickness=TRAJECTORY_WIDTH,
            scale_invariant=False, points=[Point3(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in trajectory],
            color=TRAJECTORY_COLOR))
    return SceneUpdate(entities=[entity])
