"""Rerun blueprints shipped inside every recording: the layout a viewer opens with.

``BLUEPRINTS`` maps a layout name to a builder ``(prefix, cameras, start_frame) -> rrb.Blueprint``:

* ``demo``: the scene in 3D (fused cloud, end-effector path, affordance), one RGB view per camera,
  the plan and success predicate over time, joint targets against actual positions, the gripper,
  the articulation's opening, the event log and the episode card; the time cursor on frame 0.
* ``failure``: the same streams arranged around the failure: depth and segmentation next to RGB
  (to see what the robot saw), the event log beside the plan, and the time cursor on the failing
  frame (``start_frame``), so the viewer opens where the episode went wrong.

``compare_blueprint`` puts two episodes (logged under two prefixes) side by side, with their
predicates and joint paths on shared plots.

Entity paths match ``recording.log_episode``: ``<prefix>/world/...``, ``<prefix>/joints/...``.
"""

from __future__ import annotations

from collections.abc import Callable

import rerun.blueprint as rrb


def _root(prefix: str) -> str:
    return f"/{prefix}" if prefix else "/"


def _path(prefix: str, rel: str) -> str:
    return f"/{prefix}/{rel}" if prefix else f"/{rel}"


def _time_panel(start_frame: int) -> rrb.TimePanel:
    return rrb.TimePanel(timeline="frame", sequence_cursor=int(start_frame), state="expanded")


def _plots(prefix: str) -> list:
    return [
        rrb.TimeSeriesView(name="plan step & success predicate", origin=_root(prefix),
                           contents=["$origin/predicate/**", "$origin/plan/step"]),
        rrb.TimeSeriesView(name="joints: target vs actual (rad)", origin=_path(prefix, "joints")),
        rrb.Horizontal(rrb.TimeSeriesView(name="gripper", origin=_path(prefix, "gripper")),
                       rrb.TimeSeriesView(name="articulation", origin=_path(prefix, "articulation"))),
    ]


def _scene(prefix: str) -> rrb.Spatial3DView:
    return rrb.Spatial3DView(name="scene", origin=_path(prefix, "world"),
                             contents=["$origin/**", "- $origin/cameras/*/depth"])


def demo_blueprint(prefix: str, cameras: list[str], start_frame: int = 0) -> rrb.Blueprint:
    """Layout for a demonstration or a successful rollout."""
    images = [rrb.Spatial2DView(name=f"{c} rgb", origin=_path(prefix, f"world/cameras/{c}"),
                                contents=["$origin/rgb"]) for c in cameras]
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(_scene(prefix), rrb.Horizontal(*images), row_shares=[3, 2]),
            rrb.Vertical(*_plots(prefix),
                         rrb.Tabs(rrb.TextLogView(name="events", origin=_path(prefix, "events")),
                                  rrb.TextDocumentView(name="episode", origin=_path(prefix, "episode")),
                                  rrb.TextDocumentView(name="plan", origin=_path(prefix, "plan/table")))),
            column_shares=[3, 2],
        ),
        _time_panel(start_frame),
        collapse_panels=False,
    )


def failure_blueprint(prefix: str, cameras: list[str], start_frame: int = 0) -> rrb.Blueprint:
    """Layout for a failed episode; the time cursor starts on ``start_frame`` (the failing frame)."""
    views = []
    for c in cameras:
        origin = _path(prefix, f"world/cameras/{c}")
        views.append(rrb.Tabs(rrb.Spatial2DView(name=f"{c} rgb", origin=origin, contents=["$origin/rgb"]),
                              rrb.Spatial2DView(name=f"{c} depth", origin=origin, contents=["$origin/depth"]),
                              rrb.Spatial2DView(name=f"{c} segmentation", origin=origin,
                                                contents=["$origin/rgb", "$origin/segmentation"])))
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(_scene(prefix), rrb.Horizontal(*views), row_shares=[3, 2]),
            rrb.Vertical(
                rrb.Horizontal(rrb.TextDocumentView(name="episode", origin=_path(prefix, "episode")),
                               rrb.TextLogView(name="events", origin=_path(prefix, "events"))),
                rrb.TextDocumentView(name="plan", origin=_path(prefix, "plan/table")),
                *_plots(prefix),
            ),
            column_shares=[3, 2],
        ),
        _time_panel(start_frame),
        collapse_panels=False,
    )


def compare_blueprint(prefixes: list[str], cameras: list[str], start_frame: int = 0) -> rrb.Blueprint:
    """Two (or more) episodes side by side: one column each, then shared predicate and joint plots."""
    columns = [
        rrb.Vertical(
            rrb.TextDocumentView(name=f"{p}: episode", origin=_path(p, "episode")),
            rrb.Spatial3DView(name=f"{p}: scene", origin=_path(p, "world"),
                              contents=["$origin/**", "- $origin/cameras/*/depth"]),
            rrb.Spatial2DView(name=f"{p}: {cameras[0]} rgb", origin=_path(p, f"world/cameras/{cameras[0]}"),
                              contents=["$origin/rgb"]),
            row_shares=[1, 3, 2],
        )
        for p in prefixes
    ]
    shared = rrb.Horizontal(
        rrb.TimeSeriesView(name="success predicate", origin="/", contents=[f"/{p}/predicate/**" for p in prefixes]),
        rrb.TimeSeriesView(name="joints (actual)", origin="/",
                           contents=[f"/{p}/joints/*/position" for p in prefixes]),
        rrb.TextLogView(name="events", origin="/", contents=[f"/{p}/events/**" for p in prefixes]),
    )
    return rrb.Blueprint(rrb.Vertical(rrb.Horizontal(*columns), shared, row_shares=[3, 1]),
                         _time_panel(start_frame), collapse_panels=False)


BLUEPRINTS: dict[str, Callable[[str, list[str], int], rrb.Blueprint]] = {
    "demo": demo_blueprint,
    "failure": failure_blueprint,
}
