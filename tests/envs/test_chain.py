"""Long-horizon chains: items, per-step predicates, the chain expert, and a stored chain demo."""

import gymnasium as gym
import numpy as np
import pytest
import torch
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from artibench.datasets.root import DataRoot
from artibench.datasets.sidecar import read_sidecar
from artibench.datasets.suite import load_suite
from artibench.envs.assets.items import ItemSpec
from artibench.envs.experts.chain_expert import ChainExpert
from artibench.envs.experts.pick_place import PickPlaceConfig
from artibench.envs.factory import make_env
from artibench.envs.predicates import ITEM_LIFT_M, get_predicate
from artibench.envs.suite_envs import task_spec_for
from artibench.envs.tasks.chain import check_chain
from artibench.pipelines.generate import GenerateConfig, generate
from tests.conftest import N_POINTS

SUITE = load_suite("artibench-s")


def _make(env_id, **kw):
    return gym.make(env_id, obs_mode="state_dict", control_mode="pd_joint_pos", **kw)


@pytest.mark.parametrize("kwargs, match", [
    ({"shape": "cone"}, "ItemSpec.shape"),
    ({"shape": "box", "size": (0.1, 0.05)}, "size for a box must be 3"),
    ({"shape": "box", "size": (0.1, 0.09, 0.05)}, "narrowest graspable side is 0.090"),
    ({"shape": "sphere", "size": (0.05,)}, "narrowest graspable side is 0.100"),
    ({"shape": "cylinder", "size": (0.01, 0.1), "density": 0}, "ItemSpec.density"),
])
def test_bad_items_name_the_field(kwargs, match):
    with pytest.raises(ValueError, match=match):
        ItemSpec(**kwargs)


def test_chain_configuration_is_validated():
    with pytest.raises(ValueError, match="chain_steps must be open, pick, place"):
        check_chain(["pick", "open"])
    with pytest.raises(ValueError, match="exactly one item"):
        _make("ArtiChainDrawer-v1", items=[])
    with pytest.raises(ValueError, match=r"a lid or a door \(\['back_top', 'bottom', 'left', 'right'\]\), got 'top'"):
        _make("ArtiChainHinged-v1", hinged={"hinge": "top"})
    with pytest.raises(ValueError, match="PickPlaceConfig.hover"):
        PickPlaceConfig(hover=0.0)


def test_item_predicates_thresholds():
    lifted = get_predicate("item_lifted@1")
    out = lifted(torch.tensor([ITEM_LIFT_M - 1e-3, ITEM_LIFT_M, 0.2]), torch.tensor([True, True, False]))
    assert out["success"].tolist() == [False, True, False]
    placed = get_predicate("item_in_part@1")
    low, high = torch.tensor([-0.3, -0.2, 0.0]), torch.tensor([0.0, 0.2, 0.1])
    local = torch.tensor([[-0.1, 0.0, 0.05], [-0.1, 0.0, 0.05], [0.05, 0.0, 0.05]])
    out = placed(local, low, high, torch.tensor([False, True, False]))
    assert out["success"].tolist() == [True, False, False]  # inside; still held; outside


def test_the_chain_predicate_key_names_every_step_version():
    env = _make("ArtiChainDrawer-v1", chain_steps=["open", "pick", "place", "close"])
    key = env.unwrapped.predicate.key
    env.close()
    assert key == ("chain@1(open=prismatic_open@1,pick=item_lifted@1,place=item_in_part@1,"
                   "close=prismatic_closed@1;final=prismatic_closed@1)")


def _run(env, expert, seed, hook=None):
    env.reset(seed=seed)
    u = env.unwrapped
    expert.reset(u)
    t, info = 0, None
    while (a := expert.act(t, None)) is not None:
        if hook:
            hook(t, u, expert)
        _, _, _, _, info = env.step(a)
        t += 1
    return t, info


@pytest.mark.parametrize("vid", ["drawer_store_stationery/drawer/top/pen", "drawer_tidy_and_close/drawer/bottom/eraser",
                                 "box_store_toy/box/apple"])
def test_the_chain_expert_verifies_every_step(vid):
    spec = task_spec_for(SUITE, SUITE.variations[vid])
    env, expert = make_env(spec, obs_mode="state_dict"), ChainExpert()
    t, info = _run(env, expert, seed=2**30 + 3)
    u = env.unwrapped
    inside = u.item_in_receptacle_frame()[0].numpy()
    low, high = u.receptacle_box()
    env.close()
    assert bool(info["success"][0]) and expert.failure_reason is None
    steps = expert.summary()["plan"]["steps"]
    assert [s["primitive"] for s in steps] == list(spec.env_kwargs["chain_steps"])
    assert all(s["verdict"] == "met" for s in steps)
    assert steps[0]["start"] == 0 and steps[-1]["end"] == t - 1
    assert all(b["start"] == a["end"] + 1 for a, b in zip(steps, steps[1:], strict=False))  # contiguous spans
    assert np.all(inside >= low) and np.all(inside <= high)
    phases = expert.phases
    assert phases["pick.close"] < phases["pick.lift"] < phases["place.release"]
    assert expert.summary()["affordance"]["contact_point"]  # the opening step's affordance


def test_an_item_goes_into_an_oven_through_its_door_pressed_flat():
    """The oven chain: the pull leaves the door half open, the open step goes on to let go of the
    handle and press the door down by its inner face; the item is carried in through the front."""
    spec = task_spec_for(SUITE, SUITE.variations["oven_place_food/oven3/bread"])
    assert spec.env_id == "ArtiChainHinged-v1"
    env, expert = make_env(spec, obs_mode="state_dict"), ChainExpert()
    t, info = _run(env, expert, seed=2**30 + 5)
    u = env.unwrapped
    door = float(u.cabinet.get_qpos()[0, u.target_qidx]) / u.joint_limit
    inside = u.item_in_receptacle_frame()[0].numpy()
    low, high = u.receptacle_box()
    env.close()
    assert u.opening == "front" and bool(info["success"][0]), expert.failure_reason
    assert door > 0.85  # pressed flat (the pull alone ends near 0.6)
    phases = expert.phases
    assert phases["open.pull"] < phases["open.release"] < phases["open.press_push"] < phases["pick.pre_grasp"]
    assert phases["place.across"] < phases["place.enter"] < phases["place.lower"] < phases["place.release"]
    steps = expert.summary()["plan"]["steps"]
    assert [s["primitive"] for s in steps] == ["open", "pick", "place"] and steps[0]["end"] + 1 == steps[1]["start"]
    # through the front: inside the cavity, under its ceiling, near the door
    assert np.all(inside >= low) and np.all(inside <= high) and inside[0] > high[0] - 0.15


@pytest.mark.parametrize("vid", ["microwave_heat_food/microwave/apple", "cabinet_store_can/cabinet2/can"])
def test_an_item_goes_in_through_a_side_door_which_is_then_shut(vid):
    """Side-door chains: the door pulled past half its range, the hand round the free edge of a door
    taller than the transit height, the item carried in level through the opening beside the free
    edge while the door stays open, and the door pushed shut by a hand that went round its free
    edge (from inside the opening to the outer face)."""
    spec = task_spec_for(SUITE, SUITE.variations[vid])
    assert spec.env_kwargs["cabinet_y"] < 0  # left hinges: the object stands aside, toward the hinge
    env, expert = make_env(spec, obs_mode="state_dict"), ChainExpert()
    env.reset(seed=2**30 + 5)
    u = env.unwrapped
    expert.reset(u)
    t, info, door, grasped = 0, None, [], []
    while (action := expert.act(t, None)) is not None:
        _, _, _, _, info = env.step(action)
        door.append(float(u.cabinet.get_qpos()[0, u.target_qidx]) / u.joint_limit)
        grasped.append(bool(u.agent.is_grasping(u.target_link)[0]))
        t += 1
    # the pull holds the handle (ManiSkill's is_grasping, as the recorder reads it) until the door is open
    let_go = next(k for k in range(1, t) if grasped[k - 1] and not grasped[k])
    assert door[let_go] > 0.5
    inside = u.item_in_receptacle_frame()[0].numpy()
    low, high = u.receptacle_box()
    env.close()
    assert u.opening == "front" and bool(info["success"][0]), expert.failure_reason
    steps = {s["primitive"]: s for s in expert.summary()["plan"]["steps"]}
    assert list(steps) == ["open", "pick", "place", "close"] and all(s["verdict"] == "met" for s in steps.values())
    # not knocked shut on the way to the item, nor while it goes in
    assert min(door[steps["pick"]["start"]:steps["place"]["end"] + 1]) > 0.5
    assert door[-1] < 0.05
    phases = expert.phases
    if vid.startswith("cabinet"):  # a door taller than the transit height: round its free edge to the item
        assert phases["open.pull"] < phases["open.round_edge"] < phases["pick.pre_grasp"]
    assert phases["place.across"] < phases["place.down"] < phases["place.enter"] < phases["place.release"]
    assert phases["place.release"] < phases["close.pre_push"] < phases["close.push"]
    assert np.all(inside >= low) and np.all(inside <= high)


def test_a_pick_that_closes_on_nothing_fails_that_step():
    spec = task_spec_for(SUITE, SUITE.variations["drawer_store_stationery/drawer/middle/eraser"])
    env, expert = make_env(spec, obs_mode="state_dict"), ChainExpert()

    def snatch(t, u, ex):  # the item vanishes from under the closing fingers
        if t == ex.phases.get("pick.close"):
            from mani_skill.utils.structs.pose import Pose
            u.item.set_pose(Pose.create_from_pq(p=torch.tensor([[0.2, -0.6, 0.01]])))

    _, info = _run(env, expert, seed=2**30 + 5, hook=snatch)
    env.close()
    assert not bool(info["success"][0])
    assert expert.failure_reason == "step_failed:pick"
    assert [(s["primitive"], s["verdict"]) for s in expert.steps] == [("open", "met"), ("pick", "unmet")]


def test_a_chain_demo_is_stored_with_its_steps_and_item_events(tmp_path):
    vid = "drawer_store_stationery/drawer/top/pen"
    cfg = GenerateConfig(suite="artibench-s", split="test", episodes_per_variation=1, only=(vid,), home=tmp_path,
                         n_points=N_POINTS, progress=False)
    summary = generate(cfg)
    assert (summary.attempted, summary.succeeded, summary.stored_episodes) == (1, 1, 1)
    with DataRoot(tmp_path).catalog(read_only=True) as c:
        (row,) = c.episodes(cfg.dataset)
    assert row.level == "L4" and row.env_id == "ArtiChainDrawer-v1" and row.predicate.startswith("chain@1(open=")
    side = read_sidecar(tmp_path / row.sidecar_path)
    assert [s["primitive"] for s in side.plan["steps"]] == ["open", "pick", "place"]
    item_events = [e.name for e in side.events if e.data.get("link") == "item_pen"]
    assert item_events[:2] == ["grasp", "release"]
    assert not [e for e in side.events if e.name in ("slip", "failure")]
    ds = LeRobotDataset("artibench/" + cfg.dataset.replace("/", "__"),
                        root=DataRoot(tmp_path).dataset_path(cfg.dataset))
    assert ds.num_episodes == 1 and ds.num_frames == row.frames == side.plan["steps"][-1]["end"] + 1


def test_the_verifier_judges_item_steps_on_a_chain_scene():
    from artibench.agent.reasoner import PlanStep
    from artibench.agent.verifier import Verifier, VerifierError

    spec = task_spec_for(SUITE, SUITE.variations["drawer_store_stationery/drawer/middle/eraser"])
    env, expert, verifier = make_env(spec, obs_mode="state_dict"), ChainExpert(), Verifier()
    pick = PlanStep("pick", "eraser", None, None, {"predicate": "item_grasped"})
    place = PlanStep("place", "drawer", "middle", "eraser", {"predicate": "item_inside"})
    verdicts = {}

    def judge(t, u, ex):
        if t == ex.phases.get("pick.lift", -1) + 10:
            verdicts["held"] = verifier.check(u, pick, None, t).met
        if t == 0:
            verdicts["before"] = verifier.check(u, pick, None, t).met
    _, info = _run(env, expert, seed=2**30 + 5, hook=judge)
    verdicts["placed"] = verifier.check(env.unwrapped, place, None, 999).met
    with pytest.raises(VerifierError, match="'pen' is not the scene's item 'eraser'"):
        verifier.check(env.unwrapped, PlanStep("pick", "pen", None, None, {"predicate": "item_grasped"}), None, 0)
    env.close()
    assert bool(info["success"][0]) and verdicts == {"before": False, "held": True, "placed": True}
    assert verifier.history[-1]["predicate_version"] == "item_in_part@1"
