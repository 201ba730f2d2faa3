"""Finding an oven-like receptacle's front opening and floor in its points."""

import numpy as np
import pytest

from artibench.agent.front_goal import FrontGoalError, front_goal, side_door_goal


def _oven(front=0.70, depth=0.55, width=0.5, floor=0.265, top=0.75, step=0.01, y0=0.0):
    """Points of a box body facing the robot (at the origin along +x): floor, top, back, sides and
    the frame round the opening, as a camera in front of it would see them."""
    xs = np.arange(front, front + depth, step)
    ys = np.arange(y0 - width / 2, y0 + width / 2, step)
    zs = np.arange(floor, top, step)
    gx, gy = np.meshgrid(xs, ys)
    floor_pts = np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, floor)], 1)
    top_pts = np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, top)], 1)
    by, bz = np.meshgrid(ys, zs)
    back = np.stack([np.full(by.size, front + depth), by.ravel(), bz.ravel()], 1)
    sx, sz = np.meshgrid(xs, zs)
    sides = [np.stack([sx.ravel(), np.full(sx.size, y0 + s * width / 2), sz.ravel()], 1) for s in (-1, 1)]
    fz = np.arange(0.0, floor, step)  # the plinth's front face under the opening
    fy, fzz = np.meshgrid(ys, fz)
    plinth = np.stack([np.full(fy.size, front), fy.ravel(), fzz.ravel()], 1)
    return np.concatenate([floor_pts, top_pts, back, *sides, plinth])


def test_the_goal_lies_on_the_floor_just_inside_the_front():
    goal = front_goal(_oven(y0=0.06), inside=0.08)
    r = goal.target[:2] / np.linalg.norm(goal.target[:2])
    assert goal.target[2] == pytest.approx(0.265, abs=1e-6)  # the floor, not the top's upper face
    assert goal.top == pytest.approx(0.75, abs=1e-6)
    # 8 cm behind the floor's near edge, on its lateral middle
    assert goal.target[0] == pytest.approx(0.70 + 0.08, abs=0.02) and goal.target[1] == pytest.approx(0.06, abs=0.02)
    assert goal.mouth[0] == pytest.approx(0.70, abs=0.02) and 0.265 < goal.mouth[2] < 0.75
    assert goal.normal[2] == 0 and goal.normal[:2] @ r < -0.99  # out of the opening, toward the robot
    assert goal.floor_points > 100 and goal.log()["opening"] == "front"


def test_a_body_without_a_visible_floor_is_named():
    pts = _oven()
    no_floor = pts[np.abs(pts[:, 2] - 0.265) > 1e-6]
    with pytest.raises(FrontGoalError, match="place.no_floor"):
        front_goal(no_floor)
    with pytest.raises(FrontGoalError, match="place.not_seen: 3 receptacle points"):
        front_goal(pts[:3])


def _yawed(pts: np.ndarray, yaw: float, about: np.ndarray) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    out = pts.copy()
    out[:, :2] = (pts[:, :2] - about) @ np.array([[c, s], [-s, c]]) + about
    return out


def _side_door(front=0.70, width=0.5, y0=-0.2, floor=0.265, top=0.55, open_deg=65.0, step=0.01):
    """A door hinged at the body's -y front edge, standing ``open_deg`` open toward the robot."""
    a = np.deg2rad(open_deg)
    u = np.arange(0.0, width, step)
    zs = np.arange(floor - 0.02, top, step)
    gu, gz = np.meshgrid(u, zs)
    hinge = np.array([front, y0 - width / 2])
    along = np.array([-np.sin(a), np.cos(a)])  # from the hinge toward the free edge, swung toward the robot
    xy = hinge + gu.ravel()[:, None] * along
    return np.stack([xy[:, 0], xy[:, 1], gz.ravel()], 1)


@pytest.mark.parametrize("yaw_deg", [0.0, 12.0, -12.0])
def test_beside_a_side_door_the_goal_is_off_the_middle_away_from_the_door(yaw_deg):
    """A yawed microwave-like body whose open door (standing at its -y side) hides the floor on
    that side: the goal faces the body's own front (not the base-to-middle direction), lies
    ``inside`` behind it and ``shift`` from its middle toward +y, away from the door."""
    y0, yaw = -0.2, np.deg2rad(yaw_deg)
    centre = np.array([0.70 + 0.275, y0])
    body = _oven(y0=y0, top=0.55)
    body = body[~((np.abs(body[:, 2] - 0.265) < 1e-6) & (body[:, 1] < y0))]  # the floor behind the door unseen
    body, door = _yawed(body, yaw, centre), _yawed(_side_door(y0=y0), yaw, centre)
    goal = front_goal(body)
    side = side_door_goal(body, door, goal, shift=0.12, inside=0.035)
    facing = np.array([-np.cos(yaw), -np.sin(yaw)])  # the body's front normal, toward the robot
    assert side.normal[:2] @ facing > np.cos(np.deg2rad(1.0))
    lateral = np.array([-np.sin(yaw), np.cos(yaw)])
    front_mid = centre - np.array([np.cos(yaw), np.sin(yaw)]) * 0.275
    offset = side.target[:2] - front_mid
    assert offset @ lateral == pytest.approx(0.12, abs=0.015)  # away from the door, off the middle
    assert offset @ -facing == pytest.approx(0.035, abs=0.015)  # just behind the front
    assert side.target[2] == pytest.approx(0.265, abs=1e-6)
    assert side.mouth[:2] @ lateral == pytest.approx((front_mid + 0.12 * lateral) @ lateral, abs=0.015)


def test_a_door_lying_below_the_opening_or_unseen_is_not_a_side_door():
    body = _oven()
    goal = front_goal(body)
    flat = _side_door(y0=0.0, floor=0.25, top=0.27)  # lies flat: spans 2 cm of the opening's height
    assert side_door_goal(body, flat, goal, 0.12, 0.035) is None
    assert side_door_goal(body, _side_door(y0=0.0)[:3], goal, 0.12, 0.035) is None
