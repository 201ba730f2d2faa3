"""Paired comparisons: the exact McNemar test on two methods' paired episodes, and the paper's pairs."""

import pytest

from artibench.datasets.episode import EpisodeRecord
from artibench.pipelines.paired import compare, default_pairs


def test_paired_methods_are_compared_by_the_exact_mcnemar_test():
    def recs(outcomes):
        return [EpisodeRecord(uid=f"{i}", dataset="d", task="t", instruction="i", variation="v", level="L0", seed=i,
                              env_id="e", env_kwargs="{}", source="rollout", run_id="r", success=ok,
                              failure_reason=None, failed_step=None, predicate="p@1", frames=1, fps=20,
                              sidecar_path="", sidecar_sha256="", created_at="") for i, ok in enumerate(outcomes)]

    a = recs([True] * 9 + [False] * 1 + [True] * 5)  # 9 pairs A alone solved, 1 B alone, 5 both
    b = recs([False] * 9 + [True] * 1 + [True] * 5)
    c = compare("A", "B", a, b, "L0")
    assert (c.both, c.a_only, c.b_only, c.neither, c.pairs) == (5, 9, 1, 0, 15)
    assert c.p_value == pytest.approx(0.021484375)  # 2 · P(X ≤ 1), X ~ Bin(10, ½)
    assert c.difference == pytest.approx(8 / 15)
    assert compare("A", "A", a, a, "all").p_value == 1.0
    confs = {"artibrain": {"agent": "artibrain", "motion": "approach"},
             "policy": {"agent": "policy", "motion": "policy"},
             "nr": {"agent": "artibrain", "motion": "approach", "ablate": ["reasoner"]},
             "nrs": {"agent": "artibrain", "motion": "approach", "ablate": ["reasoner", "segmentation"]},
             "expert": {"agent": "expert", "motion": "policy"}}
    assert default_pairs(confs) == [("artibrain", "policy"), ("artibrain", "nr"), ("artibrain", "nrs"), ("nr", "nrs")]
