"""ArtiBrain's per-step runners: retrieval of memory entries that did the step's primitive."""

from types import SimpleNamespace

import numpy as np
import pytest

from artibench.agent.steps import retrieve_for_primitive
from artibench.datasets.catalog import Catalog
from artibench.memory_store.bank import MemoryBank, MemoryEntry


def _entry(uid: str, task: str, emb, run: str = "r", origin: str = "demo") -> MemoryEntry:
    return MemoryEntry(
        uid=uid, source_episode=uid, dataset="d", task=task, variation=f"{task}/x/door", object="x", category="oven",
        part="door", articulation="revolute", contact_point_world=[0.1, 0.2, 0.3], contact_point_part=[0.04, 0, 0],
        trajectory=[[0.1, 0.2, 0.3], [0.0, 0.2, 0.3]], crop_ref="s.mcap#/part/crop", cloud_ref="s.mcap#/part/cloud",
        embedding=list(np.asarray(emb, dtype=np.float32) / np.linalg.norm(emb)), embedder="e",
        embedder_version="1", source_run=run, origin=origin)


def test_an_open_step_finds_opening_entries_behind_many_nearer_closing_ones(tmp_path):
    cat = Catalog(tmp_path / "c.duckdb")
    bank = MemoryBank(cat)
    for i in range(30):  # 30 closing entries all nearer the query than the 2 opening ones
        bank.insert(_entry(f"close{i:02d}", "close_fridge", [1.0, 0.01 * i, 0.0]))
    bank.insert(_entry("open_a", "open_oven", [0.2, 1.0, 0.0]))
    bank.insert(_entry("open_b", "open_oven", [0.1, 1.0, 0.0]))
    embedder = SimpleNamespace(name="e", version="1")
    primitive_of = {"close_fridge": "close", "open_oven": "open"}.get
    q = np.array([1.0, 0.0, 0.0])
    assert len(bank.query(q, "e", "1", "revolute", 12)) == 12  # the fixed 4·k window: all closing
    hits = retrieve_for_primitive(bank, q, embedder, "revolute", "open", primitive_of, k=3)
    assert [h.entry.uid for h in hits] == ["open_a", "open_b"]  # the whole bucket searched, 2 remain
    closing = retrieve_for_primitive(bank, q, embedder, "revolute", "close", primitive_of, k=3)
    assert [h.entry.uid for h in closing] == ["close00", "close01", "close02"]
    cat.close()


def test_a_run_retrieves_the_demonstrations_and_its_own_rollouts_only(tmp_path):
    cat = Catalog(tmp_path / "c.duckdb")
    bank = MemoryBank(cat)
    bank.insert(_entry("demo", "open_oven", [0.5, 1.0, 0.0]))
    bank.insert(_entry("theirs", "open_oven", [1.0, 0.0, 0.0], run="other-eval", origin="rollout"))
    bank.insert(_entry("mine", "open_oven", [1.0, 0.1, 0.0], run="this-eval", origin="rollout"))
    embedder, q = SimpleNamespace(name="e", version="1"), np.array([1.0, 0.0, 0.0])
    uids = [h.entry.uid for h in retrieve_for_primitive(bank, q, embedder, "revolute", "open", lambda t: "open", 3,
                                                        run="this-eval")]
    assert uids == ["mine", "demo"]  # another evaluation's growth, though nearest, is not drawn on
    everything = retrieve_for_primitive(bank, q, embedder, "revolute", "open", lambda t: "open", 3)
    assert [h.entry.uid for h in everything] == ["theirs", "mine", "demo"]
    cat.close()


def test_every_motion_the_cli_accepts_has_its_runners():
    from artibench.agent.artibrain import RUNNERS

    assert all(set(r) == {"open", "close", "pick", "place"} for r in RUNNERS.values())


def _drawer():
    """ArtiOpenDrawer, reset; returns (env, unwrapped, the target drawer's joint)."""
    import gymnasium as gym

    import artibench.envs.registry  # noqa: F401

    env = gym.make("ArtiOpenDrawer-v1", obs_mode="state_dict", control_mode="pd_joint_pos")
    env.reset(seed=0)
    u = env.unwrapped
    return env, u, u.target_joint.name


def _set_open(u, joint: str, fraction: float) -> None:
    names = [j.name for j in u.cabinet.active_joints]
    q = u.cabinet.get_qpos().clone()
    q[0, names.index(joint)] = fraction * u.cabinet.get_qlimits()[0, names.index(joint), 1]
    u.cabinet.set_qpos(q)


def test_an_opening_a_later_place_needs_goes_wider_than_its_condition_until_the_part_stalls():
    from artibench.agent.artibrain import ArtiBrainConfig
    from artibench.agent.reasoner import PlanStep
    from artibench.agent.step_context import StepContext
    from artibench.agent.steps import ArticulatedStep

    env, u, joint = _drawer()
    opening = PlanStep("open", "drawer", "top", None, {"predicate": "part_open", "part": "top"})
    pick = PlanStep("pick", "pen", None, None, {"predicate": "item_grasped", "item": "pen"})
    into = PlanStep("place", "drawer", "top", "pen", {"predicate": "item_inside", "part": "top"})
    elsewhere = PlanStep("place", "drawer", "bottom", "pen", {"predicate": "item_inside", "part": "bottom"})
    cfg = ArtiBrainConfig(place_open=0.7, place_open_frames=5)

    def runner(plan):
        step = ArticulatedStep(StepContext(cfg=cfg, plan=tuple(plan), index=0, joints={"top": joint}, budget=200),
                               plan[0], joint)
        step.env = env.unwrapped
        step.aim(0)
        return step

    assert runner([opening]).wide_to is None  # a short-horizon opening ends at its condition
    assert runner([opening, pick, elsewhere]).wide_to is None  # the item goes into another part
    step = runner([opening, pick, into])
    assert step.wide_to == 0.7 and step.log["place_open"] == 0.7
    _set_open(u, joint, 0.55)  # the condition holds (0.5), a place wants more
    assert step._holds(u) and not step._wide_enough(1)
    _set_open(u, joint, 0.6)  # still gaining: the stall clock restarts
    assert [step._wide_enough(t) for t in range(2, 8)] == [False] * 5 + [True]  # 5 frames without gain
    step = runner([opening, pick, into])
    _set_open(u, joint, 0.72)
    assert step._wide_enough(1)  # as wide as asked
    env.close()
    with pytest.raises(ValueError, match="place_open"):
        ArtiBrainConfig(place_open=1.5)


def test_a_push_after_another_step_is_approached_by_its_pre_push_pose():
    from artibench.agent.steps import approach_keyframes

    pull = {"pre_grasp": [1.0] * 7, "grasp": [2.0] * 7}
    push = {"pre_push": [3.0] * 7}
    assert approach_keyframes(pull, "grasp", later=False) == ("grasp", [1.0] * 7, [2.0] * 7)
    assert approach_keyframes(pull, "pre_grasp", later=True) == ("pre_grasp", [1.0] * 7, None)
    # the plan's first step starts at the rest pose, as the demos do: the policy pushes from there
    assert approach_keyframes(push, "grasp", later=False) == ("grasp", None, None)
    assert approach_keyframes(push, "grasp", later=True) == ("pre_push", [3.0] * 7, None)  # a chain's close
    assert approach_keyframes({}, "grasp", later=True) == ("grasp", None, None)  # a rollout entry: no keyframes
