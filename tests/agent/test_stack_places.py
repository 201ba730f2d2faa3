"""Parts named by their place in a stack: above, below, between; anything else refused."""

import pytest

from artibench.agent.reasoner import Ungroundable, scene_from_variation
from artibench.agent.stack_places import part_between, part_placed
from artibench.datasets.suite import load_suite

SUITE = load_suite("artibench-s")
DRAWER = scene_from_variation(SUITE, SUITE.variations["open_drawer/drawer/top"])[0]
TOILET = scene_from_variation(SUITE, SUITE.variations["open_toilet/toilet/lid"])[0]


def test_below_and_above_count_from_the_part_named_or_the_one_acted_on_last():
    assert part_placed("x", (1, "the top one"), DRAWER, None, {}, "?") == "middle"
    assert part_placed("x", (-1, "the bottom drawer"), DRAWER, None, {}, "?") == "middle"
    assert part_placed("x", (1, ""), DRAWER, (DRAWER, "middle"), {}, "?") == "bottom"  # "the one below it"
    with pytest.raises(Ungroundable, match="nothing is below the bottom part"):
        part_placed("x", (1, "the bottom one"), DRAWER, None, {}, "?")
    with pytest.raises(Ungroundable, match="above or below which part"):
        part_placed("x", (1, "?"), DRAWER, (DRAWER, "top"), {}, "?")  # "it" after a placed clause
    with pytest.raises(Ungroundable, match="not stacked"):
        part_placed("x", (1, "the lid"), TOILET, None, {}, "?")


def test_between_names_the_one_part_two_others_enclose():
    assert part_between("x", ("the top", "the bottom one"), DRAWER, {}, "?") == "middle"
    with pytest.raises(Ungroundable, match="no one part lies between those two"):
        part_between("x", ("the top", "the middle one"), DRAWER, {}, "?")
    with pytest.raises(Ungroundable, match="no one part lies between those two"):
        part_between("x", ("the top", "the bottom one"), DRAWER, {"top": "top"}, "?")  # it names another part
