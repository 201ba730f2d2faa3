"""The offline rule reasoner: every suite instruction, the L4 chains, what it now understands, and what it
must refuse."""

import re

import pytest

from artibench.agent.reasoner import Ungroundable, scene_from_variation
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


def test_every_instruction_of_the_paper_scale_suite_grounds_to_its_variation():
    full = load_suite("artibench")
    reasoner, wrong, n = make_reasoner("rules", full), [], 0
    for v in full.variations.values():
        want = [(s.primitive, v.items[0] if s.primitive == "pick" else v.instance) for s in full.tasks[v.task].steps]
        for text in v.instructions or full.variations[v.base].instructions:
            n += 1
            plan = reasoner.plan(text, scene_from_variation(full, v))
            got = [(s.primitive, s.target) for s in plan.steps]
            if got != want or any(s.part != v.part for s in plan.steps if s.primitive != "pick"):
                wrong.append(text)
    assert n > 900 and wrong == []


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
    ("dance with the top drawer", "it does not know what 'dance' means here"),
    ("the top drawer", "no known verb"),
    ("put the apple in the top drawer", "an item that is not in the scene"),
])
def test_nonsense_is_rejected_with_a_reason(text, reason):
    scene = scene_from_variation(SUITE, SUITE.variations["open_drawer/drawer/top"])
    with pytest.raises(Ungroundable, match=reason):
        REASONER.plan(text, scene)


def steps(plan):
    return [(s.primitive, s.part or s.target) for s in plan.steps]


#: instructions an earlier keyword parser planned silently wrong (issue 55), each with the plan it
#: must give now in the three-drawer scene
ONCE_SILENT_WRONG = {
    "Pull out the 2nd drawer from the top": [("open", "middle")],
    "Open the drawer that is third from the top": [("open", "bottom")],
    "Open the bottom drawer and after that close it": [("open", "bottom"), ("close", "bottom")],
    "Open the bottom drawer, then the top one": [("open", "bottom"), ("open", "top")],
    "Leave the middle drawer alone and open the top one": [("open", "top")],
    "Open and close the top drawer": [("open", "top"), ("close", "top")],
    "close the bottom drawer after opening the top one": [("open", "top"), ("close", "bottom")],
    "open the second-lowest drawer": [("open", "middle")],
    "open the topmost drawer": [("open", "top")],
}


@pytest.mark.parametrize("text", list(ONCE_SILENT_WRONG))
def test_sequences_ordinals_and_negations_plan_what_they_say(text):
    drawer = scene_from_variation(SUITE, SUITE.variations["open_drawer/drawer/top"])
    assert steps(REASONER.plan(text, drawer)) == ONCE_SILENT_WRONG[text]


#: what it must refuse with a question naming the candidates, not guess at
REFUSED = {
    "Open the lowest drawer from the left": "left and right are not understood",
    "Open the top drawer and the other one": "which part of the drawer: middle, bottom?",
    "open the second drawer": "'second' counted from the top or from the bottom?",
    "open a drawer but not the top one": "which part of the drawer: middle, bottom?",
    "open the fourth drawer from the top": "the drawer has 3 parts from the top: top, middle, bottom",
    "Close the drawer that is open": "the parts' state is not given to this reasoner",
    "open all the drawers": "more than one part at a time",
    "open the drawer halfway": "how far to move a part",
    "open the top drawer if it is closed": "conditions are not understood",
    "open the drawer under the bottom one": "nothing is below the bottom part",
    "open the drawer beside the top one": "a part's place beside another is not understood",
    "open the drawer above the middle one and the one below it": "above or below which part?",
    "never open the top drawer": "it says only what not to do",
    "open it": "what 'it' or 'the other one' refers to",
}


@pytest.mark.parametrize("text", list(REFUSED))
def test_what_it_cannot_ground_to_one_reading_is_refused_not_guessed(text):
    drawer = scene_from_variation(SUITE, SUITE.variations["open_drawer/drawer/top"])
    with pytest.raises(Ungroundable, match=re.escape(REFUSED[text])):
        REASONER.plan(text, drawer)


def test_a_part_named_by_its_state_is_grounded_in_the_state_given():
    drawer = scene_from_variation(SUITE, SUITE.variations["close_drawer/drawer/top"])
    one_open = {"drawer": {"top": 0.0, "middle": 0.6, "bottom": 0.0}}
    assert steps(REASONER.plan("close the drawer that is open", drawer, one_open)) == [("close", "middle")]
    assert steps(REASONER.plan("close the open drawer", drawer, one_open)) == [("close", "middle")]
    two_open = {"drawer": {"top": 0.6, "middle": 0.6, "bottom": 0.0}}
    with pytest.raises(Ungroundable, match="which part of the drawer: top, middle?"):
        REASONER.plan("close whichever drawer is open", drawer, two_open)
    ajar = {"drawer": {"top": 0.05, "middle": 0.0, "bottom": 0.0}}  # neither open nor closed: not meant
    with pytest.raises(Ungroundable, match="no part it can mean is open"):
        REASONER.plan("close the drawer that is open", drawer, ajar)


def test_up_and_down_follow_the_hinge_and_are_refused_where_there_is_none():
    oven = scene_from_variation(SUITE, SUITE.variations["open_oven/oven3/door"])
    box = scene_from_variation(SUITE, SUITE.variations["open_box/box/lid"])
    fridge = scene_from_variation(SUITE, SUITE.variations["close_fridge/fridge/door"])
    assert steps(REASONER.plan("lower the door of the oven", oven)) == [("open", "door")]
    assert steps(REASONER.plan("raise the oven door", oven)) == [("close", "door")]
    assert steps(REASONER.plan("take the lid off the box", box)) == [("open", "lid")]
    with pytest.raises(Ungroundable, match="'up' does not say which way the fridge's door swings"):
        REASONER.plan("lift the fridge door", fridge)


def test_synonyms_come_from_the_lexicon_and_misspellings_only_when_clear():
    fridge = scene_from_variation(SUITE, SUITE.variations["close_fridge/fridge/door"])
    toolbox = scene_from_variation(SUITE, SUITE.variations["toolbox_store_tools/toolbox/wrench"])
    assert steps(REASONER.plan("Close the refrigerator door", fridge)) == [("close", "door")]
    assert steps(REASONER.plan("close the frige", fridge)) == [("close", "door")]
    assert [s.target for s in REASONER.plan("Put the spanner in the toolbox", toolbox).steps] == [
        "toolbox", "wrench", "toolbox"]
    # four letters are too short to score: two neighbouring letters swapped are put back, nothing else
    assert steps(REASONER.plan("opne the fridge", fridge)) == [("open", "door")]
    with pytest.raises(Ungroundable, match="it does not know what 'opan' means"):
        REASONER.plan("opan the fridge", fridge)


@pytest.mark.parametrize("variation, instruction, state, want", [
    ("close_toilet/toilet/seat", "drop the toilet seat", None, [("close", "seat")]),  # a verb of carrying, no item
    ("open_drawer/drawer/top", "open the next-to-last drawer", None, [("open", "middle")]),
    ("open_drawer/drawer/top", "shut the top drawer once you have opened the bottom one", None,
     [("open", "bottom"), ("close", "top")]),
    ("microwave_heat_food/microwave/bread", "open the microwave door, then put the bread inside and shut the door",
     None, [("open", "door"), ("pick", None), ("place", "door"), ("close", "door")]),
    ("bin_dispose_trash/bin/can", "throw the can in the bin to get rid of it", None,
     [("open", "lid"), ("pick", None), ("place", "lid")]),
    ("open_drawer/drawer/bottom", "open the bottom drawer, which is closed",
     {"drawer": {"top": 0.6, "middle": 0.0, "bottom": 0.0}}, [("open", "bottom")]),
    ("close_fridge/fridge/door", "could you be so kind as to shut the fridge", None, [("close", "door")]),
])
def test_what_the_dev_part_taught(variation, instruction, state, want):
    """A relative clause after a comma, "once", a receptacle named in the clause before, a purpose that
    restates the carrying, a politeness phrase, "next-to-last" and "drop" for a part."""
    scene = scene_from_variation(SUITE, SUITE.variations[variation])
    assert [(s.primitive, s.part if s.primitive != "pick" else None)
            for s in REASONER.plan(instruction, scene, state).steps] == want


def test_a_thing_the_scene_does_not_hold_is_never_grounded_to_what_it_does():
    """Beside a fridge (one door) "the fridge drawer" names a drawer the scene does not have: refused,
    not read as the door."""
    fridge = scene_from_variation(SUITE, SUITE.variations["close_fridge/fridge/door"])
    oven = scene_from_variation(SUITE, SUITE.variations["open_oven/oven3/door"])
    with pytest.raises(Ungroundable, match="it names a drawer, which the scene does not have"):
        REASONER.plan("pull out the fridge drawer", fridge)
    with pytest.raises(Ungroundable, match="it names a microwave"):
        REASONER.plan("open the microwave door", oven)
    assert steps(REASONER.plan("close the door of the refrigerator", fridge)) == [("close", "door")]


#: readings the held-out parts' failures taught, each a construction now planned as it is meant
DRAWER = "open_drawer/drawer/top"
READINGS = [
    (DRAWER, "open the drawer under the top one", [("open", "middle")]),
    (DRAWER, "open the top drawer, and after that the one below it", [("open", "top"), ("open", "middle")]),
    (DRAWER, "close the drawer just above the bottom drawer", [("close", "middle")]),
    (DRAWER, "before you open the middle drawer, close the bottom one", [("close", "bottom"), ("open", "middle")]),
    (DRAWER, "open up the top drawer", [("open", "top")]),  # a bare "up" decides nothing here
    (DRAWER, "close the bottom drawer all the way", [("close", "bottom")]),  # a filler, not "all" parts
    (DRAWER, "I'd like you to open the top drawer, thanks", [("open", "top")]),
    (DRAWER, "open the bottom drawer so I can put my socks in", [("open", "bottom")]),  # the person's
    (DRAWER, "open the top drawr", [("open", "top")]),  # a near miss of a known word is no unknown word
    (DRAWER, "leave the top drawer shut and open the bottom one", [("open", "bottom")]),
    (DRAWER, "shut the third drawer down", [("close", "bottom")]),  # counted down from the top
    (DRAWER, "open the second drawer up", [("open", "middle")]),  # and up from the bottom
    ("bin_dispose_trash/bin/can", "the can is rubbish, put it in the bin", [("open", "lid"), ("pick", "can"),
                                                                          ("place", "lid")]),
    ("drawer_tidy_and_close/drawer/bottom/eraser", "tidy the rubber into the lowest drawer and push it shut",
     [("open", "bottom"), ("pick", "eraser"), ("place", "bottom"), ("close", "bottom")]),
    ("open_toilet/toilet/lid", "lift the toilet lidd", [("open", "lid")]),  # a letter typed twice
    ("open_toilet/toilet/lid", "open the lid without touching the seat", [("open", "lid")]),
    ("close_fridge/fridge/door", "the fridge door's open, close it please", [("close", "door")]),
    ("close_laptop/laptop/lid", "The laptop is open - shut it.", [("close", "lid")]),
    ("bin_dispose_trash/bin/can", "I've finished my drink, throw the can in the bin",
     [("open", "lid"), ("pick", "can"), ("place", "lid")]),
    (DRAWER, "slide the bottom drawer back", [("close", "bottom")]),
    ("oven_place_food/oven3/bread", "slide the bread into the oven", [("open", "door"), ("pick", "bread"),
                                                                      ("place", "door")]),
    ("drawer_tidy_and_close/drawer/bottom/eraser", "put the eraser into the bottom drawer and shut the drawer",
     [("open", "bottom"), ("pick", "eraser"), ("place", "bottom"), ("close", "bottom")]),
    (DRAWER, "pull the lowest drawer right out", [("open", "bottom")]),
    (DRAWER, "open the bottom drawer, if you don't mind", [("open", "bottom")]),
    (DRAWER, "open the drawer in between the top and the bottom one", [("open", "middle")]),
    (DRAWER, "slide the top drawer back in place", [("close", "top")]),
    ("cabinet_store_can/cabinet2/can", "put the can in the cupboard to keep it out of the way",
     [("open", "door"), ("pick", "can"), ("place", "door")]),
    ("close_fridge/fridge/door", "someone left the fridge open, shut it", [("close", "door")]),
    (DRAWER, "opn the top drawer", [("open", "top")]),
    ("bin_dispose_trash/bin/paper_ball", "the paper ball goes in the bin", [("open", "lid"), ("pick", "paper_ball"),
                                                                           ("place", "lid")]),
    (DRAWER, "close the top drawer once you have opened the bottom drawer",
     [("open", "bottom"), ("close", "top")]),  # "you" is the robot: a step, not a statement
    ("oven_place_food/oven3/apple", "apple in the oven", [("open", "door"), ("pick", "apple"), ("place", "door")]),
    (DRAWER, "bottom drawer, close it", [("close", "bottom")]),
    ("close_fridge/fridge/door", "fridge, close", [("close", "door")]),
    (DRAWER, "open the middle drawer and close it right after", [("open", "middle"),
                                                                                  ("close", "middle")]),
    ("bin_dispose_trash/bin/can", "throw this can away", [("open", "lid"), ("pick", "can"), ("place", "lid")]),
    ("bin_dispose_trash/bin/paper_ball", "throw out the paper ball", [("open", "lid"), ("pick", "paper_ball"),
                                                                    ("place", "lid")]),
    ("close_microwave/microwave/door", "microwave, close the door", [("close", "door")]),
    ("open_drawer_long/drawer_long/top", "long cabinet, top drawer, open it", [("open", "top")]),
    ("open_drawer2/drawer2/top", "close the second drawer of the grey cabinet counting from the top",
     [("close", "middle")]),
]


@pytest.mark.parametrize("variation, instruction, want", READINGS)
def test_each_reading_plans_what_it_says(variation, instruction, want):
    """Places above, below and between parts of a stack, a leading "before", "up" as a particle,
    statements of state and of what a person did, a person's purpose, "leave … shut", ordinals
    counted down or up, telegraphic requests, back-references ("this can", "the drawer"), and
    misspellings of short words."""
    scene = scene_from_variation(SUITE, SUITE.variations[variation])
    assert steps(REASONER.plan(instruction, scene)) == want


def test_a_clause_that_only_states_a_part_is_open_is_no_motion_but_what_it_names():
    fridge = scene_from_variation(SUITE, SUITE.variations["close_fridge/fridge/door"])
    laptop = scene_from_variation(SUITE, SUITE.variations["close_laptop/laptop/lid"])
    assert steps(REASONER.plan("the fridge is open, please close it", fridge)) == [("close", "door")]
    assert steps(REASONER.plan("close the laptop, it's open", laptop)) == [("close", "lid")]
    drawer = scene_from_variation(SUITE, SUITE.variations["close_drawer/drawer/top"])
    one_open = {"drawer": {"top": 0.0, "middle": 0.6, "bottom": 0.0}}
    assert steps(REASONER.plan("a drawer is open, close it", drawer, one_open)) == [("close", "middle")]
    with pytest.raises(Ungroundable, match="what 'it' or 'the other one' refers to"):
        REASONER.plan("a drawer is open, close it", drawer)  # no state given: which drawer is not known


def test_a_word_it_does_not_know_is_refused_and_a_near_miss_of_one_it_does_is_read():
    toolbox = scene_from_variation(SUITE, SUITE.variations["toolbox_store_tools/toolbox/wrench"])
    with pytest.raises(Ungroundable, match="it does not know what 'hammer' means"):
        REASONER.plan("take the hammer out of the toolbox", toolbox)
    oven = scene_from_variation(SUITE, SUITE.variations["oven_place_food/oven3/apple"])
    assert [s.target for s in REASONER.plan("put the aple in the oven", oven).steps] == ["oven3", "apple", "oven3"]


def test_a_purpose_that_asks_for_a_motion_in_the_scene_is_refused_and_one_that_names_nothing_there_is_not():
    with_pen = scene_from_variation(SUITE, SUITE.variations["drawer_store_stationery/drawer/top/pen"])
    with pytest.raises(Ungroundable, match="a purpose that asks for another motion"):
        REASONER.plan("open the top drawer to put the pen in", with_pen)
    fridge = scene_from_variation(SUITE, SUITE.variations["close_fridge/fridge/door"])
    assert steps(REASONER.plan("close the fridge to keep the food cold", fridge)) == [("close", "door")]


@pytest.mark.parametrize("variation, instruction, reason", [
    ("open_toilet/toilet/lid", "open the lid with the seat", "it names more than one part"),  # not the longer word
    (DRAWER, "open the drawer between the top and the middle one", "no one part lies between those two"),
    ("close_fridge/fridge/door", "someone left the fridge open", "it says how things are, not what to do"),
    ("close_fridge/fridge/door", "open the fridge and the refrigerator",  # two names for one thing
     "it asks to open the fridge's door twice in a row"),
    ("close_fridge/fridge/door", "open the fridge's freezer door", "'freezer'"),  # a freezer is not the fridge
])
def test_what_reads_two_ways_or_asks_for_nothing_is_refused_in_its_scene(variation, instruction, reason):
    scene = scene_from_variation(SUITE, SUITE.variations[variation])
    with pytest.raises(Ungroundable, match=re.escape(reason)):
        REASONER.plan(instruction, scene)


@pytest.mark.parametrize("vid, item, text", [
    ("open_bread_box/bread_box/lid", "bread", "put the bread in the bread box"),
    ("open_trashcan/trashcan/lid", "can", "put the can in the trash can"),
])
def test_an_item_named_inside_its_container_s_name_is_still_the_item(vid, item, text):
    from artibench.agent.reasoner import SceneObject

    suite = load_suite("artibench")
    v = suite.variations[vid]
    scene = [*scene_from_variation(suite, v), SceneObject(item, item, (item,))]
    plan = make_reasoner("rules", suite).plan(text, scene)
    assert [(s.primitive, s.target) for s in plan.steps] == [("open", v.instance), ("pick", item),
                                                              ("place", v.instance)]
    container = text.split(" in the ")[1]  # said alone, the container's name names no item
    opened = make_reasoner("rules", suite).plan(f"open the {container}", scene)
    assert [(s.primitive, s.target) for s in opened.steps] == [("open", v.instance)]
