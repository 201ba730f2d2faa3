"""The plan contract every reasoner meets: the schema and grounding check, and the view choice."""

import pytest

from artibench.agent.reasoner import choose_view, scene_from_variation, validate_plan
from artibench.agent.reasoners import make_reasoner
from artibench.datasets.suite import load_suite

SUITE = load_suite("artibench-s")
REASONER = make_reasoner("rules", SUITE)


def test_the_scene_lists_synonyms_and_stacked_parts_from_the_top():
    drawer, = scene_from_variation(SUITE, SUITE.variations["open_drawer/drawer/top"])
    fridge, = scene_from_variation(SUITE, SUITE.variations["close_fridge/fridge/door"])
    assert drawer.order == ("top", "middle", "bottom") and "lowermost" in drawer.parts["bottom"]
    assert "refrigerator" in fridge.nouns and fridge.hinge == "right" and fridge.order == ()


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


