"""The language benchmark: its corpus, its scoring, and the rule reasoner on the part it is tuned on."""

import pytest

from artibench.agent.language_bench import SPLITS, load_corpus, plan_key, score
from artibench.agent.reasoner import Plan, PlanStep, Ungroundable, scene_from_variation, validate_plan
from artibench.agent.reasoners import make_reasoner
from artibench.datasets.suite import load_suite

SUITE = load_suite("artibench-s")
ROWS = load_corpus(SUITE)


def test_the_corpus_has_both_parts_and_covers_every_variation_in_each():
    assert len(ROWS) >= 300
    for split in SPLITS:
        rows = [r for r in ROWS if r.split == split]
        assert len(rows) >= 150 and {r.variation for r in rows} == set(SUITE.variations), split
        assert sum(r.expected is None for r in rows) >= 15  # refusals are scored too


def test_every_expected_plan_is_valid_in_its_scene():
    for r in (r for r in ROWS if r.expected is not None):
        scene = scene_from_variation(SUITE, SUITE.variations[r.variation])
        doc = {"instruction": r.instruction, "steps": [
            {"primitive": p, "target": t, "part": pt if p != "pick" else None, "item": it,
             "success": {"predicate": {"open": "part_open", "close": "part_closed", "pick": "item_grasped",
                                       "place": "item_inside"}[p]}} for p, t, pt, it in r.expected]}
        assert plan_key(validate_plan(doc, scene)) == r.expected, r.line


def test_the_rule_reasoner_never_plans_wrong_on_the_dev_part():
    scores = score(make_reasoner("rules", SUITE), SUITE, [r for r in ROWS if r.split == "dev"])
    total = scores.all
    assert total.silent_wrong == 0, [(r.instruction, got) for r, got in total.failures]
    assert total.right >= 0.95 * total.total


class Refuses:
    def plan(self, instruction, scene, state=None):
        raise Ungroundable(instruction, "no")


class AlwaysOpensTheTopDrawer:
    def plan(self, instruction, scene, state=None):
        return Plan(instruction, (PlanStep("open", "drawer", "top", None, {"predicate": "part_open"}),))


def test_scoring_tells_right_silent_wrong_and_refused_apart():
    rows = [r for r in ROWS if r.split == "held-out"]
    refusing = score(Refuses(), SUITE, rows).all
    assert refusing.right == sum(r.expected is None for r in rows) and refusing.silent_wrong == 0
    assert refusing.refused == refusing.total - refusing.right
    guessing = score(AlwaysOpensTheTopDrawer(), SUITE, rows).all
    right = sum(r.expected == (("open", "drawer", "top", None),) for r in rows)
    assert guessing.right == right and guessing.silent_wrong == guessing.total - right and guessing.refused == 0


@pytest.mark.parametrize("line, error", [
    ("dev,paraphrase,no_such/variation,,open it,refuse", "x.csv:2: variation 'no_such/variation' is not in suite"),
    ("dev,paraphrase,open_drawer/drawer/top,,open it,wiggle drawer/top", "x.csv:2: expected step 'wiggle drawer/top'"),
    ("dev,state,open_drawer/drawer/top,drawer.top=half,open it,refuse", "x.csv:2: state 'drawer.top=half'"),
    ("train,paraphrase,open_drawer/drawer/top,,open it,refuse", "x.csv:2: split 'train' is not one of"),
])
def test_a_malformed_corpus_row_is_named_by_file_line_and_field(tmp_path, line, error):
    path = tmp_path / "x.csv"
    path.write_text("split,category,variation,state,instruction,expected\n" + line + "\n")
    with pytest.raises(ValueError, match=error):
        load_corpus(SUITE, path)
