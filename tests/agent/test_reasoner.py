"""The offline task reasoner: every suite instruction, the L4 chains, and what it must refuse."""

import pytest

from artibench.agent.reasoner import Ungroundable, choose_view, scene_from_variation, validate_plan
from artibench.agent.reasoners import make_reasoner
from artibench.datasets.suite import load_suite

SUITE = load_suite("artibench-s")
REASONER = make_reasoner("rules", SUITE)


def instructions_of(v):
    return v.instructions or SUITE.variations[v.base].instructions


@pytest.mark.parametrize("vid", sorted(SUITE.variations))
def test_every_instruction_of_the_suite_grounds_to_its_variation(vid):
    v = SUITE.variations[vid]
    scene = scene_from_variation(SUITE, v)
    want = [s.primitive for s in SUITE.tasks[v.task].steps]
    for text in instructions_of(v):
        plan = REASONER.plan(text, scene)
        assert [s.primitive for s in plan.steps] == want, text
        for s in plan.steps:
            if s.primitive == "pick":
                assert s.target in v.items and s.success == {"predicate": "item_grasped", "item": s.target}
            else:
                assert (s.target, s.part) == (v.instance, v.part), text


def test_the_l4_chains_are_exact():
    plans = {vid: REASONER.plan(instructions_of(v)[0], scene_from_variation(SUITE, v))
             for vid, v in SUITE.variations.items() if v.level == "L4"}
    assert len(plans) == 14
    microwave = plans["microwave_heat_food/microwave/apple"]
    assert [(s.primitive, s.target, s.part, s.item) for s in microwave.steps] == [
        ("open", "microwave", "door", None), ("pick", "apple", None, None),
        ("place", "microwave", "door", "apple"), ("close", "microwave", "door", None)]
    assert microwave.steps[2].success == {"predicate": "item_inside", "part": "door", "item": "apple"}
    bin_can = plans["bin_dispose_trash/bin/can"]  # "can" is the item here, not part of a "trash can"
    assert [(s.primitive, s.target) for s in bin_can.steps] == [("open", "bin"), ("pick", "can"), ("place", "bin")]
    notebook = plans["drawer_store_stationery/drawer2/top/notebook"]
    assert {s.target for s in notebook.steps} == {"drawer2", "notebook"} and notebook.steps[0].part == "top"


def test_direction_words_follow_the_hinge():
    oven = scene_from_variation(SUITE, SUITE.variations["open_oven/oven3/door"])
    toilet = scene_from_variation(SUITE, SUITE.variations["close_toilet/toilet/seat"])
    assert REASONER.plan("pull the oven door down", oven).steps[0].primitive == "open"  # bottom hinge
    assert REASONER.plan("put the toilet seat down", toilet).steps[0].primitive == "close"


@pytest.mark.parametrize("text, reason", [
    ("make me a sandwich", "names no object of the scene"),
    ("open the fridge", "names no object of the scene; the scene has drawer"),
    ("open the top drawer of the grey cabinet", "no object of the scene is grey"),
    ("open the cabinet", "which part of the drawer: top, middle, bottom"),
    ("dance with the top drawer", "no known verb"),
    ("put the apple in the top drawer", "an item that is not in the scene"),
])
def test_nonsense_is_rejected_with_a_reason(text, reason):
    scene = scene_from_variation(SUITE, SUITE.variations["open_drawer/drawer/top"])
    with pytest.raises(Ungroundable, match=reason):
        REASONER.plan(text, scene)


def test_validate_plan_names_what_is_wrong():
    scene = scene_from_variation(SUITE, SUITE.variations["open_drawer/drawer/top"])
    good = REASONER.plan("open the top drawer", scene).to_json()
    assert validate_plan(good, scene).steps[0].part == "top"
    with pytest.raises(ValueError, match="plan steps: .* should be non-empty|plan steps: \\[\\] is too short"):
        validate_plan({"instruction": "x", "steps": []}, scene)
    step = dict(good["steps"][0])
    with pytest.raises(ValueError, match="plan steps/0/primitive: 'wiggle' is not one of"):
        validate_plan({"instruction": "x", "steps": [{**step, "primitive": "wiggle"}]}, scene)
    with pytest.raises(ValueError, match="target 'fridge' is not in the scene"):
        validate_plan({"instruction": "x", "steps": [{**step, "target": "fridge"}]}, scene)
    with pytest.raises(ValueError, match="part 'lid' is not a part of 'drawer'"):
        validate_plan({"instruction": "x", "steps": [{**step, "part": "lid"}]}, scene)
    with pytest.raises(ValueError, match="open succeeds by 'part_open', not 'part_closed'"):
        validate_plan({"instruction": "x", "steps": [{**step, "success": {"predicate": "part_closed"}}]}, scene)
    with pytest.raises(ValueError, match="unknown reasoner 'gpt'"):
        make_reasoner("gpt", SUITE)


def test_the_view_that_sees_most_of_the_target_is_chosen():
    assert choose_view({"front": 120, "wrist": 800}) == "wrist"
    assert choose_view({"front": 300, "wrist": 300}) == "front"
    with pytest.raises(ValueError, match="no camera sees the target part"):
        choose_view({"front": 0, "wrist": 0})


#: instructions the parser used to plan on the words it knew, silently wrong (issue 55): each is
#: now refused with what it did not understand and the candidates
SILENT_WRONG = {  # instruction → (what the refusal says, the words it found)
    "Pull out the 2nd drawer from the top": ("counting or ordering parts is not understood", "'2nd'"),
    "Open the drawer that is third from the top": ("the parts' state is not given", "'that is'"),
    "Open the bottom drawer and after that close it": ("a sequence of motions is not understood", "'after that'"),
    "Open the bottom drawer, then the top one": ("a sequence of motions is not understood", "'then'"),
    "Leave the middle drawer alone and open the top one": ("what not to do is not understood", "'leave'"),
    "Close the drawer that is open": ("the parts' state is not given to this reasoner", "'that is'"),
    "Open the lowest drawer from the left": ("counting or ordering parts is not understood", "'from the left'"),
    "Open and close the top drawer": ("it asks to open and to close", "which one?"),
    "Open the top drawer and the other one": ("a reference to another part is not understood", "'the other'"),
}


@pytest.mark.parametrize("text", list(SILENT_WRONG))
def test_what_the_parser_does_not_understand_is_refused_not_guessed(text):
    drawer = scene_from_variation(SUITE, SUITE.variations["open_drawer/drawer/top"])
    with pytest.raises(Ungroundable) as err:
        REASONER.plan(text, drawer)
    why, found = SILENT_WRONG[text]
    assert why in str(err.value) and found in str(err.value)
    assert "top, middle, bottom" in str(err.value) or "one motion per instruction" in str(err.value)
