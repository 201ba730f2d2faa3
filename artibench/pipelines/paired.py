"""Paired comparisons of two evaluated methods on the same episodes: the exact McNemar test.

Every method runs the same paired episode seeds (``evaluate.plan_episodes``), so two runs' episodes
pair by (variation, seed). What can tell two methods apart is the discordant pairs: ``a_only``
episodes that A solved and B did not, ``b_only`` the reverse. Under "no difference" each discordant
pair goes either way with probability ½, so the exact McNemar test is the two-sided binomial test
of ``a_only`` out of ``a_only + b_only`` (scipy's ``binomtest``). The difference of the two success
rates over the pairs is shown beside its p-value.

Which pairs ``default_pairs`` compares are the paper's: ArtiBrain against the policy alone and
against each of its ablations, and each ablation against the next (w/o reasoner against w/o
reasoner and segmentation).
"""

from __future__ import annotations

from dataclasses import dataclass

from scipy import stats as st

from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.features import LEVELS


@dataclass(frozen=True)
class PairedComparison:
    """Method ``a`` against ``b`` over their paired episodes of ``level`` ("all": every level both ran)."""

    a: str
    b: str
    level: str
    both: int
    a_only: int
    b_only: int
    neither: int

    @property
    def pairs(self) -> int:
        return self.both + self.a_only + self.b_only + self.neither

    @property
    def difference(self) -> float:
        """A's success rate minus B's over the pairs."""
        return (self.a_only - self.b_only) / self.pairs if self.pairs else float("nan")

    @property
    def p_value(self) -> float:
        """Exact McNemar (two-sided); 1 with no discordant pair."""
        n = self.a_only + self.b_only
        return float(st.binomtest(self.a_only, n, 0.5).pvalue) if n else 1.0


def compare(a: str, b: str, records_a: list[EpisodeRecord], records_b: list[EpisodeRecord],
            level: str) -> PairedComparison:
    """``a`` against ``b`` on the episodes of ``level`` (or "all") that both ran, paired by (variation, seed)."""
    def outcomes(records):
        return {(r.variation, r.seed): bool(r.success) for r in records if level in ("all", r.level)}

    oa, ob = outcomes(records_a), outcomes(records_b)
    keys = oa.keys() & ob.keys()
    count = {(x, y): sum(oa[k] == x and ob[k] == y for k in keys) for x in (True, False) for y in (True, False)}
    return PairedComparison(a, b, level, count[True, True], count[True, False], count[False, True],
                            count[False, False])


def default_pairs(runs: dict[str, dict]) -> list[tuple[str, str]]:
    """The paper's comparisons among ``runs`` (label → stored run config): each unablated artibrain
    against every policy-alone run and every ablation of the same motion; each ablation against a
    larger one of the same motion."""
    def ablated(conf) -> tuple[str, ...]:
        return tuple(conf.get("ablate") or ())

    brains = {k: c for k, c in runs.items() if c["agent"] == "artibrain"}
    pairs = []
    for label, conf in brains.items():
        if ablated(conf):
            continue
        pairs += [(label, k) for k, c in runs.items() if c["agent"] == "policy"]
        pairs += [(label, k) for k, c in brains.items() if ablated(c) and c.get("motion") == conf.get("motion")]
    for label, conf in brains.items():
        pairs += [(label, k) for k, c in brains.items() if ablated(conf) and c.get("motion") == conf.get("motion")
                  and len(ablated(c)) > len(ablated(conf)) and set(ablated(conf)) <= set(ablated(c))]
    return pairs


def comparisons(pairs: list[tuple[str, str]], records: dict[str, list[EpisodeRecord]]) -> list[PairedComparison]:
    """Each pair over every level both ran and over all of them together."""
    out = []
    for a, b in pairs:
        levels = [lv for lv in LEVELS if any(r.level == lv for r in records[a])
                  and any(r.level == lv for r in records[b])]
        out += [compare(a, b, records[a], records[b], lv) for lv in levels]
        if len(levels) > 1:
            out.append(compare(a, b, records[a], records[b], "all"))
    return out


def comparisons_markdown(rows: list[PairedComparison]) -> str:
    """One line per comparison: the pairs, how they split, the difference and the exact McNemar p."""
    lines = ["| A | B | level | pairs | both | A only | B only | neither | A − B (points) | exact McNemar p |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for c in rows:
        lines.append(f"| {c.a} | {c.b} | {c.level} | {c.pairs} | {c.both} | {c.a_only} | {c.b_only} | {c.neither} | "
                     f"{100 * c.difference:+.1f} | {c.p_value:.3g} |")
    return "\n".join(lines)
