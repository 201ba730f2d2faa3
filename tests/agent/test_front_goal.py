"""Finding an oven-like receptacle's front opening and floor in its points."""

import numpy as np
import pytest

from artibench.agent.front_goal import FrontGoalError, front_goal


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
