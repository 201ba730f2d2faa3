"""The suite's choice of expert per variation (``envs/suite_envs.py``): where a category or a part's
geometry needs another version than its hinge's, and on seeds where the default failed, that the
chosen one succeeds. ArtiBench-S keeps its experts."""

import dataclasses

import numpy as np
import pytest

from artibench.datasets.suite import load_suite
from artibench.envs.experts import runner
from artibench.envs.factory import make_env
from artibench.envs.registry import EXPERTS
from artibench.envs.suite_envs import supported, task_spec_for
from tests.envs.test_hinge_pull import finger_axis_along_free_edge

FULL = load_suite("artibench")


def replaces(spec, old: str, reason: str, seeds: tuple[int, ...], check=None) -> None:
    """On each of ``seeds``, ``old`` fails with ``reason`` and the spec's own expert succeeds; ``check``
    (env, expert, seed) asserts more about the successful run."""
    env = make_env(spec, obs_mode="state_dict")
    for seed in seeds:
        assert runner.run_expert(env, EXPERTS[old](), seed).failure_reason == reason, seed
        expert = EXPERTS[spec.expert]()
        run = runner.run_expert(env, expert, seed)
        assert run.success, (seed, run.failure_reason)
        if check is not None:
            check(env, expert, seed)
    env.close()


#: (variation, its expert, the version it replaces, that one's failure, test seeds where it failed so,
#: neighbours that keep other experts); the measurements are in docs/TUNING.md, "Experts"
REPLACEMENTS = [
    # a deep unit's top drawer (0.68 m): pushed shut approached 20°, not 35°; its lower drawers keep @3
    ("close_organizer/organizer_tall/top", "drawer_close_ik@4", "drawer_close_ik@3", "ik_unreachable:push",
     (1180844148,), {"close_organizer/organizer_tall/lower_middle": "drawer_close_ik@3"}),
    # a wall cabinet's door (hung from 0.45 m): pressed at 0.55 m, not 0.65 m; ArtiBench-S's doors keep @3
    ("close_wall_cabinet_wide/wall_cabinet_wide/door", "hinge_push@5", "hinge_push@3", "ik_unreachable:push",
     (1106662833, 1217432798), {"close_cabinet2/cabinet2/door": "hinge_push@3"}),
    # a lid whose front edge starts above 0.5 m: pressed tilted at 80 % of its depth, not 60 %; the laptop's
    # lid keeps the straight press and the toilet's seat @1
    ("close_printer_small/printer_small/lid", "hinge_push_tilted@2", "hinge_push_tilted@1", "predicate_false_at_end",
     (1090387623, 1108736215), {"close_bread_box_small/bread_box_small/lid": "hinge_push_tilted@2",
                                "close_laptop/laptop/lid": "hinge_push@4",
                                "close_toilet/toilet/seat": "hinge_push_tilted@1"}),
    # the dishwasher's door: pulled approached 45°, not 30° (@2 lost it as it fell open); the oven keeps @2
    ("open_dishwasher/dishwasher/door@L0", "hinge_pull@3", "hinge_pull@2", "grasp_lost",
     (1147357950, 1155733236), {"open_oven/oven3/door": "hinge_pull@2"}),
    # a chain into a 4-drawer desk pedestal's top drawer: the placing hand leans 45°, not 30°, and lets go
    # 4 cm nearer the base; a 3-drawer one's keeps @1
    ("desk_pedestal_store_stationery/desk_pedestal_four/top/eraser", "chain@3", "chain@1",
     "ik_unreachable:place.carry", (1111952229, 1133190566),
     {"desk_pedestal_store_stationery/desk_pedestal_oak/top/eraser": "chain@1"}),
    # ... where leaning 45° alone (@2) left the hover above the drawer's middle out of reach
    ("desk_pedestal_store_stationery/desk_pedestal_pine/top/pen", "chain@3", "chain@2",
     "ik_unreachable:place.carry", (1102445041, 1159819784), {}),
]


@pytest.mark.parametrize("vid, expert, old, reason, seeds, neighbours", REPLACEMENTS,
                         ids=[r[0] for r in REPLACEMENTS])
def test_the_suite_s_expert_choice_succeeds_where_the_default_failed(vid, expert, old, reason, seeds, neighbours):
    spec = task_spec_for(FULL, FULL.variations[vid])
    assert spec.expert == expert
    assert {n: task_spec_for(FULL, FULL.variations[n]).expert for n in neighbours} == neighbours
    replaces(spec, old, reason, seeds)


def test_the_suite_s_side_door_pull_opens_a_right_hinged_door_with_the_fingers_away_from_its_free_edge():
    """``hinge_pull_side@3`` on the right-hinged washing machine, on two seeds where @2's first arc
    step was out of reach (its grasp put joint 6 at its limit): opened past half its range, the finger
    axis at the grasp pointing from the handle back toward the hinge, and joint 6 off its limit."""
    spec = task_spec_for(FULL, FULL.variations["open_washing_machine_right/washing_machine_right/door"])
    assert spec.expert == "hinge_pull_side@3"

    def away_from_the_free_edge(env, expert, seed):
        assert expert.current_plan.actions[expert.current_plan.phases["pull"]][5] < 3.7  # joint 6
        assert finger_axis_along_free_edge(env, expert, seed) < -0.2

    replaces(spec, "hinge_pull_side@2", "ik_unreachable:pull", (1086474953, 1107489411), away_from_the_free_edge)


def test_artibench_s_keeps_its_experts():
    """The per-category and per-height choices reach none of ArtiBench-S's variations."""
    small = load_suite("artibench-s")
    chosen = {task_spec_for(small, v).expert for v in small.variations.values() if supported(small, v)}
    assert chosen == {"chain@1", "drawer_close_ik@3", "drawer_ik@3", "hinge_pull@2", "hinge_push@3",
                      "hinge_push@4", "hinge_push_tilted@1"}


def _first_steps_drift(spec, seed: int) -> float:
    """The farthest (m) any joint of the object moves over the first 3 steps with the arm held still."""
    env = make_env(spec, obs_mode="state_dict")
    env.reset(seed=seed)
    u = env.unwrapped
    q0 = u.cabinet.get_qpos()[0].numpy().copy()
    hold = np.concatenate([u.agent.robot.get_qpos()[0, :7].numpy(), [1.0]])
    drift = 0.0
    for _ in range(3):
        env.step(hold)
        drift = max(drift, float(np.abs(u.cabinet.get_qpos()[0].numpy() - q0).max()))
    env.close()
    return drift


#: (variation, where its cabinet stands, a seed on which the rest pose touched it at the default 0.95 m)
STAND_BACK = [("open_filing_cabinet_tall/filing_cabinet_tall/bottom", 1.0, 1154447717),
              ("open_kitchen_drawers/kitchen_drawers/top@L0", 1.0, 2001925600),
              ("open_tool_chest/tool_chest/top@L0", 0.975, 1852369033)]


@pytest.mark.parametrize("vid, x, seed", STAND_BACK, ids=[r[0] for r in STAND_BACK])
def test_a_cabinet_the_rest_pose_touched_stands_back_out_of_its_reach(vid, x, seed):
    spec = task_spec_for(FULL, FULL.variations[vid])
    assert spec.env_kwargs["cabinet_x"] == x
    at_default = dataclasses.replace(spec, env_kwargs={k: v for k, v in spec.env_kwargs.items() if k != "cabinet_x"})
    assert _first_steps_drift(at_default, seed) > 1e-3  # the arm pushed a drawer at the first step
    assert _first_steps_drift(spec, seed) < 1e-4


def test_artibench_s_cabinets_keep_their_place():
    """The placements by category reach none of ArtiBench-S's drawer cabinets: only its long cabinet
    (0.80 m, ``WIDE_CABINET``) stands back, as before them."""
    small = load_suite("artibench-s")
    specs = [task_spec_for(small, v) for v in small.variations.values() if supported(small, v)]
    placed = {s.variation: s.env_kwargs.get("cabinet_x") for s in specs if "cabinet" in s.env_kwargs}
    assert len(placed) > 10
    assert {v: x for v, x in placed.items() if x is not None} == {"open_drawer_long/drawer_long/top": 1.0}
