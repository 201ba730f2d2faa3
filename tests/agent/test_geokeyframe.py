"""GeoKeyframe: grasps scored on a cloud, the receptacle's free floor, and a whole chain through the agent."""

import numpy as np
import pytest

from artibench.agent.artibrain import ArtiBrainConfig
from artibench.agent.geokeyframe import GeoFailure, GeoKeyframeConfig, _in_hand_column, grasp_candidates, place_goal
from artibench.datasets.root import DataRoot
from artibench.datasets.sidecar import read_sidecar
from artibench.pipelines.evaluate import EvalConfig, evaluate

CFG = GeoKeyframeConfig()


def _box_cloud(centre, size, n=400, seed=0):
    """Points on the top face and the sides of an axis-aligned box resting on z = 0."""
    rng = np.random.default_rng(seed)
    lo, hi = np.asarray(centre) - np.asarray(size) / 2, np.asarray(centre) + np.asarray(size) / 2
    pts = rng.uniform(lo, hi, (n, 3))
    pts[: n // 2, 2] = hi[2]  # half on the top face
    return pts


def test_a_long_item_is_grasped_across_its_narrow_side():
    pen = _box_cloud([0.4, -0.3, 0.008], [0.14, 0.016, 0.016])
    best = grasp_candidates(pen, np.zeros((0, 3)), 0.0, CFG)[0]
    assert best.rejected is None
    assert abs(best.finger_dir[1]) > 0.95  # fingers close along y, across the pen lying along x
    assert best.width == pytest.approx(0.016, abs=0.004)
    assert np.allclose(best.centre[:2], [0.4, -0.3], atol=0.01) and best.centre[2] == pytest.approx(0.008, abs=0.002)


def test_too_wide_and_colliding_grasps_are_rejected():
    wide = _box_cloud([0.4, -0.3, 0.05], [0.1, 0.1, 0.1])
    assert {c.rejected for c in grasp_candidates(wide, np.zeros((0, 3)), 0.0, CFG)} == {"too_wide"}
    block = _box_cloud([0.4, -0.3, 0.01], [0.04, 0.02, 0.02])
    assert abs(grasp_candidates(block, np.zeros((0, 3)), 0.0, CFG)[0].finger_dir[1]) > 0.95  # across the narrow side
    # a wall where the open fingers would come down across the narrow side (5 cm to the block's side)
    wall = np.stack(np.meshgrid(np.linspace(0.3, 0.5, 21), [-0.25], np.linspace(0.0, 0.1, 11)), -1).reshape(-1, 3)
    cands = grasp_candidates(block, wall, 0.0, CFG)
    assert {c.rejected for c in cands} == {None, "collision"}
    assert cands[0].rejected is None and abs(cands[0].finger_dir[1]) < 0.9  # turned, its fingers clear of the wall
    with pytest.raises(GeoFailure, match="pick.not_seen"):
        grasp_candidates(block[:3], wall, 0.0, CFG)


def test_the_place_goal_is_the_uncovered_part_of_the_floor():
    g = np.linspace(0.0, 1.0, 25)
    floor = np.stack(np.meshgrid(0.5 + 0.4 * g, -0.15 + 0.3 * g, [0.5]), -1).reshape(-1, 3)
    walls = np.stack(np.meshgrid(0.5 + 0.4 * g, [-0.15, 0.15], 0.5 + 0.1 * g), -1).reshape(-1, 3)
    roof = np.stack(np.meshgrid(0.8 + 0.1 * g, -0.15 + 0.3 * g, [0.65]), -1).reshape(-1, 3)  # over x > 0.8
    goal = place_goal(np.concatenate([floor, walls]), roof, CFG)
    assert goal.target[2] == pytest.approx(0.5, abs=0.005) and goal.rim == pytest.approx(0.6, abs=0.01)
    assert 0.62 < goal.target[0] < 0.68 and abs(goal.target[1]) < 0.02  # the open part, not under the roof
    reach = [np.linalg.norm(p[:2]) for p in (goal.target, *goal.alternates)]
    # fallbacks ever nearer the robot, still inside the free floor
    assert len(reach) == 3 and reach == sorted(reach, reverse=True) and reach[0] - reach[2] > 0.05
    with pytest.raises(GeoFailure, match="place.floor_covered"):
        place_goal(np.concatenate([floor, walls]), np.concatenate([roof, roof - [0.15, 0.0, 0.0], roof - [0.3, 0, 0]]),
                   CFG)


def test_configuration_errors_name_the_field():
    with pytest.raises(ValueError, match="GeoKeyframeConfig.look_height"):
        GeoKeyframeConfig(look_height=0.0)
    with pytest.raises(ValueError, match="normal_z"):
        GeoKeyframeConfig(normal_z=1.5)


def test_a_chain_runs_step_by_step_through_the_agent(tmp_path):
    """Reasoner → scripted open → GeoKeyframe pick and place, each verified; everything in the sidecar."""
    home = tmp_path / "home"
    s = evaluate(EvalConfig(agent=ArtiBrainConfig(motion="expert"), levels=("L4",), seeds=1, episodes=1,
                            only=("drawer_store_stationery/drawer/top/pen",), run_id="geo", home=home,
                            wandb_mode="disabled", progress=False))
    root = DataRoot(home)
    with root.catalog(read_only=True) as c:
        (rec,) = c.episodes("eval/geo")
    side = read_sidecar(home / rec.sidecar_path)
    steps = side.plan["steps"]
    assert [(st["primitive"], st["controller"], st["verdict"]) for st in steps] == [
        ("open", "scripted", "met"), ("pick", "geokeyframe", "met"), ("place", "geokeyframe", "met")]
    assert all(b["start"] == a["end"] + 1 for a, b in zip(steps, steps[1:], strict=False))
    pick = steps[1]["tries"][0]
    assert pick["points"] >= CFG.min_points and pick["chosen"]["rejected"] is None
    assert pick["chosen"] in pick["candidates"] and pick["chosen"] == pick["candidates"][0]
    place = steps[2]["tries"][0]
    assert place["floor_points"] >= CFG.min_points and place["rim"] > place["target"][2]
    assert [v["predicate"] for v in side.plan["verifier"]] == ["part_open", "item_grasped", "item_inside"]
    assert rec.success and rec.failure_reason is None
    assert s.memory_added == 0  # a scripted-motion reference does not grow the memory
    item_events = [e.name for e in side.events if e.name in ("grasp", "release") and e.data["link"] == "item_pen"]
    assert item_events == ["grasp", "release"]


def test_an_oven_chain_goes_in_through_the_door(tmp_path):
    """The scripted open step lets go of the oven's door and presses it flat; GeoKeyframe finds the
    opening and the cavity's floor in the front view and carries the item in."""
    home = tmp_path / "home"
    evaluate(EvalConfig(agent=ArtiBrainConfig(motion="expert"), levels=("L4",), seeds=1, episodes=1,
                        only=("oven_place_food/oven3/apple",), run_id="oven", home=home,
                        wandb_mode="disabled", progress=False))
    with DataRoot(home).catalog(read_only=True) as c:
        (rec,) = c.episodes("eval/oven")
    side = read_sidecar(home / rec.sidecar_path)
    assert rec.success and rec.failure_reason is None
    phases = side.plan["phases"]
    assert phases["open door: scripted"] < phases["open door: release"] < phases["open door: hinge_press_open@1"]
    place = side.plan["steps"][2]["tries"][0]
    assert place["opening"] == "front" and place["floor_points"] >= CFG.min_points
    assert place["mouth"][2] > place["target"][2] and place["top"] > place["mouth"][2]


def test_the_hand_column_sees_a_lid_over_the_look_point():
    lid_edge = np.array([[0.60, 0.0, 0.67], [0.62, 0.02, 0.66]])  # a bin's open lid, its front edge
    assert _in_hand_column(np.array([0.60, 0.0, 0.55]), lid_edge, CFG)  # under it: the wrist would strike it
    assert not _in_hand_column(np.array([0.45, 0.0, 0.55]), lid_edge, CFG)  # backed off 15 cm: clear
    assert not _in_hand_column(np.array([0.60, 0.0, 0.70]), lid_edge, CFG)  # above it
    assert not _in_hand_column(np.array([0.60, 0.0, 0.55]), np.zeros((0, 3)), CFG)
