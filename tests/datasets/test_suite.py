"""The suite spec: paper counts, and malformed files failing with the culprit named."""

import copy

import pytest
import yaml

from artibench.datasets.suite import SUITES_DIR, SuiteError, load_suite, render_suite

SPEC = yaml.safe_load((SUITES_DIR / "artibench-s.yaml").read_text())


def test_counts_match_the_paper():
    c = load_suite("artibench-s").counts()
    assert (c["train_tasks"], c["train_variations"]) == (9, 12)
    assert (c["short_test_tasks"], c["short_test_variations"]) == (16, 22)
    assert (c["test_L0"], c["test_L1"], c["test_L2"], c["test_L3"]) == (12, 3, 4, 3)
    assert (c["long_test_tasks"], c["long_test_variations"]) == (8, 14)


def test_artibench_has_the_papers_counts_and_holds_artibench_s():
    full, small = load_suite("artibench"), load_suite("artibench-s")
    c = full.counts()
    assert (c["train_tasks"], c["train_variations"]) == (28, 31)
    assert (c["short_test_tasks"], c["short_test_variations"]) == (98, 300)
    assert c["short_test_tasks"] + c["long_test_tasks"] >= 132 and len(full.variations) >= 449
    articulated = [k for k in full.categories.values() if k.articulation != "none"]
    assert len(articulated) >= 25
    assert {k.domain for k in articulated} == {"kitchen", "storage", "office", "tool"}
    # ArtiBench-S is a subset: its variations, by id, with the same task, object, part and level
    for vid, v in small.variations.items():
        w = full.variations[vid]
        assert (w.task, w.instance, w.part, w.split, w.level, w.items) == (v.task, v.instance, v.part, v.split,
                                                                          v.level, v.items)
        assert full.instances[v.instance].params == small.instances[v.instance].params


def test_artibench_s_is_byte_for_byte_the_suite_its_study_ran_on():
    from artibench.datasets.splits import build_manifest

    small = load_suite("artibench-s")
    assert small.sha256 == "c122e188a304257b9104cdcf0de2f25ed226d534527c9fbcb84ad1877b90d849"
    assert build_manifest(small, 0).sha256 == "c69ed5bfc32652996d3ee4f2a939ec2ba65cea3da6484ecff8700eae437c6d15"


def test_l0_variations_inherit_their_training_base():
    s = load_suite("artibench-s")
    v = s.variations["open_drawer/drawer/top@L0"]
    base = s.variations[v.base]
    assert (v.task, v.instance, v.part, v.instructions) == (base.task, base.instance, base.part, base.instructions)
    assert v.placement == "novel" and base.placement == "train"


def test_render_lists_every_variation():
    s = load_suite("artibench-s")
    text = render_suite(s)
    assert "train: 9 tasks / 12 variations" in text
    assert all(vid in text for vid in s.variations)


def _load(tmp_path, doc):
    p = tmp_path / "broken.yaml"
    p.write_text(yaml.safe_dump(doc))
    return load_suite(p)


def _variation(doc, vid):
    return next(v for v in doc["variations"] if v["id"] == vid)


@pytest.mark.parametrize(
    "mutate, culprit",
    [
        (lambda d: _variation(d, "open_drawer/drawer/top").pop("instructions"),
         "variation 'open_drawer/drawer/top': field 'instructions': missing"),
        (lambda d: d["instances"][0].update(category="spaceship"),
         "instance 'drawer': field 'category': unknown category 'spaceship'"),
        (lambda d: d["tasks"].append(dict(d["tasks"][0])), "task 'open_drawer': field 'id': duplicate id"),
        (lambda d: _variation(d, "open_drawer_small/drawer_small/top").update(instance="drawer"),
         "variation 'open_drawer_small/drawer_small/top': field 'level': L2 needs a novel instance"),
        (lambda d: _variation(d, "open_trashcan/trashcan/lid").update(instance="microwave", part="door"),
         "variation 'open_trashcan/trashcan/lid': field 'level': L3 needs a novel category"),
        (lambda d: _variation(d, "open_drawer/drawer/middle").update(part="top"),
         "variation 'open_drawer/drawer/middle': field 'level': L1 needs a novel part"),
        (lambda d: _variation(d, "open_drawer/drawer/top").update(part="handle"),
         "variation 'open_drawer/drawer/top': field 'part': instance 'drawer' has no part 'handle'"),
        (lambda d: _variation(d, "close_drawer/drawer/top@L0").update(base="nope"),
         "variation 'close_drawer/drawer/top@L0': field 'base'"),
        (lambda d: d.update(bogus_key=42), "suite: field 'bogus_key': unknown field"),
        (lambda d: _variation(d, "open_drawer/drawer/middle").update(levle="L1"),
         "variation 'open_drawer/drawer/middle': field 'levle': unknown field; did you mean 'level'?"),
        (lambda d: d["instances"][0]["parts"][0].update(jiont=d["instances"][0]["parts"][0].pop("joint")),
         "part 'drawer.top': field 'jiont': unknown field; did you mean 'joint'?"),
        (lambda d: d.update(version="one"), "suite: field 'version': input should be a valid integer, got 'one'"),
        (lambda d: d["placements"]["train"].update(yaw_deg="ten"),
         "placement 'train': field 'yaw_deg': input should be a valid number, got 'ten'"),
        (lambda d: d["tasks"][0]["steps"][0].update(targt="item"),
         "task 'open_drawer' step 0: field 'targt': unknown field; did you mean 'target'?"),
        (lambda d: d.update(scenery={"garden": "kitchen"}),
         "scenery: field 'garden': no category has domain 'garden'"),
    ],
    ids=["missing-field", "unknown-category", "duplicate-id", "L2-with-train-instance",
         "L3-with-train-category", "L1-with-train-part", "unknown-part", "bad-base", "unknown-top-key",
         "misspelt-level", "misspelt-part-key", "string-version", "string-number", "misspelt-step-key",
         "scenery-of-no-domain"],
)
def test_malformed_suites_name_the_culprit(tmp_path, mutate, culprit):
    doc = copy.deepcopy(SPEC)
    mutate(doc)
    with pytest.raises(SuiteError) as err:
        _load(tmp_path, doc)
    assert culprit in str(err.value)
    assert "broken.yaml" in str(err.value)


def test_unknown_suite_names_the_known_ones():
    with pytest.raises(ValueError, match="known suites: .*artibench-s"):
        load_suite("artibench-xl")
