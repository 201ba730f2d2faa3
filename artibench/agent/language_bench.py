"""The language benchmark: paraphrased instructions with the plan each should give, or "refuse".

The corpus (``datasets/suites/<suite>.language.csv``) has a ``dev`` part, which the rule reasoner may
be tuned on, and a ``held-out`` part, which is only scored. Every row names a variation (the scene:
its articulated object and items), optionally the parts' open fractions (``drawer.top=0.6``; parts
not named are shut), the instruction, and the expected plan as ``primitive target[/part] [item]``
steps joined by `` ; ``. ``score`` runs any reasoner over rows and counts, per category of phrasing:

* **right**: the plan is the expected one, or a refusal where one is expected;
* **silent wrong**: a plan that is not the expected one (the worst outcome: the agent executes it);
* **refused**: a refusal where a plan was expected (the reasoner asked instead of guessing).
"""

from __future__ import annotations

import csv
import statistics
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from artibench.agent.reasoner import Plan, Ungroundable, scene_from_variation
from artibench.datasets.suite import SUITES_DIR, Suite

SPLITS = ("dev", "held-out")
FIELDS = ("split", "category", "variation", "state", "instruction", "expected")
REFUSE = "refuse"


def corpus_path(suite: str) -> Path:
    return SUITES_DIR / f"{suite}.language.csv"


@dataclass(frozen=True)
class Row:
    line: int
    split: str
    category: str
    variation: str
    state: dict[str, dict[str, float]] | None
    instruction: str
    expected: tuple[tuple, ...] | None  # None: a refusal is expected


def plan_key(plan: Plan) -> tuple[tuple, ...]:
    """A plan as comparable steps: (primitive, target, part, item)."""
    return tuple((s.primitive, s.target, None if s.primitive == "pick" else s.part, s.item) for s in plan.steps)


def _steps(text: str, where: str) -> tuple[tuple, ...] | None:
    if text.strip() == REFUSE:
        return None
    out = []
    for step in text.split(";"):
        words = step.split()
        if len(words) not in (2, 3) or words[0] not in ("open", "close", "pick", "place"):
            raise ValueError(f"{where}: expected step {step.strip()!r} is not 'primitive target[/part] [item]'")
        target, _, part = words[1].partition("/")
        out.append((words[0], target, part or None, words[2] if len(words) == 3 else None))
    return tuple(out)


def _state(text: str, where: str) -> dict[str, dict[str, float]] | None:
    if not text.strip():
        return None
    state: dict[str, dict[str, float]] = {}
    for pair in text.split():
        name, _, value = pair.partition("=")
        obj, _, part = name.partition(".")
        try:
            state.setdefault(obj, {})[part] = float(value)
        except ValueError:
            raise ValueError(f"{where}: state {pair!r} is not 'object.part=fraction'") from None
    return state


def load_corpus(suite: Suite, path: Path | None = None, split: str | None = None) -> list[Row]:
    """The corpus rows of ``split`` (None: both), checked against ``suite``.

    Raises:
        ValueError: naming the file, line and field that is malformed or names something unknown.
    """
    path = Path(path or corpus_path(suite.name))
    if split is not None and split not in SPLITS:
        raise ValueError(f"unknown split {split!r}; known: {list(SPLITS)}")
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        if tuple(reader.fieldnames or ()) != FIELDS:
            raise ValueError(f"{path}: columns must be {','.join(FIELDS)}, got {reader.fieldnames}")
        rows = []
        for n, r in enumerate(reader, start=2):
            where = f"{path.name}:{n}"
            if r["split"] not in SPLITS:
                raise ValueError(f"{where}: split {r['split']!r} is not one of {list(SPLITS)}")
            if r["variation"] not in suite.variations:
                raise ValueError(f"{where}: variation {r['variation']!r} is not in suite {suite.name!r}")
            if not r["instruction"].strip() or not r["category"].strip():
                raise ValueError(f"{where}: instruction and category must not be empty")
            row = Row(n, r["split"], r["category"], r["variation"], _state(r["state"], where), r["instruction"],
                      _steps(r["expected"], where))
            if split is None or row.split == split:
                rows.append(row)
    return rows


@dataclass
class Tally:
    total: int = 0
    right: int = 0
    silent_wrong: int = 0
    refused: int = 0
    failures: list[tuple[Row, str]] = field(default_factory=list)  # (row, what it gave)


@dataclass
class Scores:
    by_category: dict[str, Tally]
    plan_ms: list[float]

    @property
    def all(self) -> Tally:
        t = Tally()
        for c in self.by_category.values():
            t.total, t.right = t.total + c.total, t.right + c.right
            t.silent_wrong, t.refused = t.silent_wrong + c.silent_wrong, t.refused + c.refused
            t.failures += c.failures
        return t

    def table(self) -> str:
        """A markdown table: per category, right / silent wrong / refused, as counts and rates."""
        lines = ["| phrasing | instructions | right | silent wrong | refused |", "|---|---|---|---|---|"]
        for name, t in [*sorted(self.by_category.items()), ("**all**", self.all)]:
            cells = [f"{k} ({100 * k / t.total:.0f} %)" if t.total else str(k)
                     for k in (t.right, t.silent_wrong, t.refused)]
            lines.append(f"| {name} | {t.total} | {' | '.join(cells)} |")
        return "\n".join(lines)


def score(reasoner, suite: Suite, rows: list[Row]) -> Scores:
    """Plans every row with ``reasoner`` (anything with ``plan(instruction, scene, state)``) and tallies it."""
    by: dict[str, Tally] = defaultdict(Tally)
    times = []
    for row in rows:
        scene = scene_from_variation(suite, suite.variations[row.variation])
        state = None if row.state is None else {  # the parts a row does not name are shut, as the agent reports
            o.id: {p: row.state.get(o.id, {}).get(p, 0.0) for p in o.parts} for o in scene if not o.is_item}
        t0 = time.perf_counter()
        try:
            got, shown = plan_key(reasoner.plan(row.instruction, scene, state)), None
        except Ungroundable as exc:
            got, shown = None, f"refused: {exc.reason}"
        times.append((time.perf_counter() - t0) * 1000)
        t = by[row.category]
        t.total += 1
        if got == row.expected:
            t.right += 1
            continue
        if got is None:
            t.refused += 1
        else:
            t.silent_wrong += 1
            shown = " ; ".join(" ".join(x for x in (p, f"{tg}/{pt}" if pt else tg, it) if x) for p, tg, pt, it in got)
        t.failures.append((row, shown))
    return Scores(dict(by), times)


def task_plan(suite: Suite, variation_id: str) -> tuple[tuple, ...]:
    """The plan a variation's own task is: its steps on its part and item, as ``plan_key`` gives them."""
    v = suite.variations[variation_id]
    item = v.items[0] if v.items else None
    return tuple((s.primitive, item if s.primitive == "pick" else v.instance, None if s.primitive == "pick" else v.part,
                  item if s.primitive == "place" else None) for s in suite.tasks[v.task].steps)


def phrasings(suite: Suite, variation_id: str, split: str, path: Path | None = None) -> tuple[str, ...]:
    """The corpus's ``split`` instructions that ask for exactly ``variation_id``'s own task in its scene
    (no state given): what ``artibench eval --instructions <split>`` gives that variation's episodes.

    Raises:
        ValueError: the corpus holds no such instruction for the variation.
    """
    want = task_plan(suite, variation_id)
    out = tuple(r.instruction for r in load_corpus(suite, path, split)
                if r.variation == variation_id and r.state is None and r.expected == want)
    if not out:
        raise ValueError(f"the {split} language corpus of {suite.name!r} has no instruction for {variation_id!r}")
    return out


def median_ms(scores: Scores) -> float:
    return statistics.median(scores.plan_ms) if scores.plan_ms else 0.0
