"""Suites as declarative data: categories, instances, parts, tasks, variations and levels.

A suite is one YAML file under ``artibench/datasets/suites/`` (or any path). It is validated on
load; every error names the file, the entry and the field. The format has no per-suite code, so
the full ArtiBench (132 tasks, 449 variations) is a longer file of the same shape.

Level rules, checked on load (the generalization axes):
  * L0: a training variation (``base``) under novel placements, from a disjoint seed range;
  * L1: a part never used in training, on a training instance;
  * L2: an instance never used in training, of a training category;
  * L3: a category never used in training;
  * L4: a long-horizon task (a chain of primitives).
"""

from __future__ import annotations

import hashlib
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from artibench.datasets.features import LEVELS
from artibench.datasets.schema import check_model
from artibench.datasets.suite_schema import SuiteFile, where_in

SUITES_DIR = Path(__file__).parent / "suites"
PRIMITIVES = ("open", "close", "pick", "place")
ARTICULATIONS = ("prismatic", "revolute", "none")
HORIZONS = ("short", "long")
SPLITS = ("train", "test")


class SuiteError(ValueError):
    """A malformed suite file; the message names the file, the entry and the field."""


@dataclass(frozen=True)
class Placement:
    xy: tuple[float, float]  # half-ranges of the object's position noise (m)
    yaw_deg: float  # half-range of its yaw noise
    distractors: int  # rigid distractor objects scattered around


@dataclass(frozen=True)
class Category:
    id: str
    asset: str  # procedural builder name
    articulation: str
    domain: str
    nouns: tuple[str, ...] = ()  # what instructions call it ("trash can"); default: the id, spaced


@dataclass(frozen=True)
class Part:
    id: str
    joint: str
    articulation: str
    axis: tuple[float, float, float]
    words: tuple[str, ...] = ()  # other words for it ("lowest" for bottom), besides the id, spaced


@dataclass(frozen=True)
class Instance:
    id: str
    category: str
    params: dict
    parts: tuple[Part, ...]
    words: tuple[str, ...] = ()  # what tells it from its category's other instances ("grey", "small")

    def part(self, part_id: str) -> Part:
        return next(p for p in self.parts if p.id == part_id)


@dataclass(frozen=True)
class Step:
    primitive: str
    target: str  # articulated | item


@dataclass(frozen=True)
class Task:
    id: str
    horizon: str
    steps: tuple[Step, ...]


@dataclass(frozen=True)
class Variation:
    id: str
    task: str
    instance: str
    part: str
    split: str
    level: str  # training variations carry "L0": their objects are L0's objects
    instructions: tuple[str, ...]
    items: tuple[str, ...] = ()
    base: str | None = None
    placement: str = "train"


@dataclass(frozen=True)
class Suite:
    """A validated suite; ``sha256`` is the hash of the file's bytes (stored in split manifests)."""

    name: str
    version: int
    path: Path
    sha256: str
    placements: dict[str, Placement]
    categories: dict[str, Category]
    instances: dict[str, Instance]
    tasks: dict[str, Task]
    variations: dict[str, Variation] = field(default_factory=dict)
    scenery: dict[str, str] = field(default_factory=dict)  # domain → scenery name; none: the bare floor

    def variations_of(self, split: str, level: str | None = None) -> list[Variation]:
        return [v for v in self.variations.values() if v.split == split and (level is None or v.level == level)]

    def counts(self) -> dict[str, int]:
        """Tasks and variations per split and level, in the paper's terms."""
        train = self.variations_of("train")
        short = [v for v in self.variations_of("test") if v.level != "L4"]
        long_ = self.variations_of("test", "L4")
        out = {
            "train_tasks": len({v.task for v in train}), "train_variations": len(train),
            "short_test_tasks": len({v.task for v in short}), "short_test_variations": len(short),
            "long_test_tasks": len({v.task for v in long_}), "long_test_variations": len(long_),
        }
        for level in LEVELS:
            out[f"test_{level}"] = len(self.variations_of("test", level))
        return out

    def category_of(self, variation: Variation) -> Category:
        return self.categories[self.instances[variation.instance].category]


# ---------------------------------------------------------------------------- loading
class _Ctx:
    def __init__(self, path: Path):
        self.path = path

    def fail(self, kind: str, entry: str | None, fld: str, problem: str) -> SuiteError:
        where = f"{kind} {entry!r}" if entry is not None else kind
        return SuiteError(f"{self.path}: {where}: field {fld!r}: {problem}")

    def get(self, d: dict, key: str, kind: str, entry: str | None, types=None, choices=None, default=...):
        if not isinstance(d, dict):
            raise SuiteError(f"{self.path}: {kind} {entry!r}: expected a mapping, got {type(d).__name__}")
        if key not in d:
            if default is not ...:
                return default
            raise self.fail(kind, entry, key, "missing")
        value = d[key]
        if types is not None and not isinstance(value, types):
            raise self.fail(kind, entry, key, f"expected {getattr(types, '__name__', types)}, got {value!r}")
        if choices is not None and value not in choices:
            raise self.fail(kind, entry, key, f"{value!r} is not one of {list(choices)}")
        return value


def _words(ctx: _Ctx, d: dict, key: str, kind: str, entry: str) -> tuple[str, ...]:
    """An optional list of lowercase words/phrases (the reasoner's vocabulary)."""
    words = ctx.get(d, key, kind, entry, list, default=[])
    bad = [w for w in words if not isinstance(w, str) or not w.strip() or w != w.lower()]
    if bad:
        raise ctx.fail(kind, entry, key, f"expected lowercase words, got {bad!r}")
    return tuple(w.strip() for w in words)


def _unique(ctx: _Ctx, kind: str, entries: list) -> None:
    dup = [k for k, n in Counter(e.get("id") if isinstance(e, dict) else None for e in entries).items() if n > 1]
    if dup:
        raise ctx.fail(kind, dup[0], "id", "duplicate id")


def resolve_suite_path(name_or_path: str | Path) -> Path:
    """A suite name (``artibench-s``) or a path to a YAML file."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml"):
        if not p.is_file():
            raise FileNotFoundError(f"suite file not found: {p}")
        return p
    candidate = SUITES_DIR / f"{name_or_path}.yaml"
    if not candidate.is_file():
        known = sorted(x.stem for x in SUITES_DIR.glob("*.yaml"))
        raise ValueError(f"unknown suite {str(name_or_path)!r}; known suites: {known}")
    return candidate


def load_suite(name_or_path: str | Path) -> Suite:
    """Load and validate a suite.

    Raises:
        SuiteError: naming the file, entry and field of the first problem found.
    """
    path = resolve_suite_path(name_or_path)
    raw_bytes = path.read_bytes()
    ctx = _Ctx(path)
    try:
        doc = yaml.safe_load(raw_bytes)
    except yaml.YAMLError as exc:
        raise SuiteError(f"{path}: not valid YAML ({exc})") from None
    if not isinstance(doc, dict):
        raise SuiteError(f"{path}: suite: expected a mapping of fields, got {type(doc).__name__}")
    check_model(SuiteFile, doc, lambda loc: where_in(doc, loc), lambda msg: SuiteError(f"{path}: {msg}"))
    name = ctx.get(doc, "suite", "suite", None, str)
    version = ctx.get(doc, "version", "suite", None, int)
    placements = {}
    for key, p in ctx.get(doc, "placements", "suite", None, dict).items():
        xy = ctx.get(p, "xy", "placement", key, list)
        placements[key] = Placement((float(xy[0]), float(xy[1])), float(ctx.get(p, "yaw_deg", "placement", key)),
                                    int(ctx.get(p, "distractors", "placement", key, int, default=0)))
    for required in ("train", "novel"):
        if required not in placements:
            raise ctx.fail("placements", None, required, "missing")

    raw_cats = ctx.get(doc, "categories", "suite", None, list)
    _unique(ctx, "category", raw_cats)
    categories = {}
    for c in raw_cats:
        cid = ctx.get(c, "id", "category", None, str)
        categories[cid] = Category(cid, ctx.get(c, "asset", "category", cid, str),
                                   ctx.get(c, "articulation", "category", cid, str, ARTICULATIONS),
                                   ctx.get(c, "domain", "category", cid, str, default=""),
                                   _words(ctx, c, "nouns", "category", cid) or (cid.replace("_", " "),))

    raw_inst = ctx.get(doc, "instances", "suite", None, list)
    _unique(ctx, "instance", raw_inst)
    instances = {}
    for i in raw_inst:
        iid = ctx.get(i, "id", "instance", None, str)
        cat = ctx.get(i, "category", "instance", iid, str)
        if cat not in categories:
            raise ctx.fail("instance", iid, "category", f"unknown category {cat!r}")
        parts = []
        for p in ctx.get(i, "parts", "instance", iid, list):
            pid = ctx.get(p, "id", f"instance {iid!r} part", None, str)
            art = ctx.get(p, "articulation", "part", f"{iid}.{pid}", str, ARTICULATIONS)
            if art != categories[cat].articulation:
                raise ctx.fail("part", f"{iid}.{pid}", "articulation",
                               f"{art!r} differs from its category's {categories[cat].articulation!r}")
            axis = ctx.get(p, "axis", "part", f"{iid}.{pid}", list)
            parts.append(Part(pid, ctx.get(p, "joint", "part", f"{iid}.{pid}", str), art,
                              tuple(float(a) for a in axis), _words(ctx, p, "words", "part", f"{iid}.{pid}")))
        instances[iid] = Instance(iid, cat, dict(ctx.get(i, "params", "instance", iid, dict, default={})),
                                  tuple(parts), _words(ctx, i, "words", "instance", iid))

    raw_tasks = ctx.get(doc, "tasks", "suite", None, list)
    _unique(ctx, "task", raw_tasks)
    tasks = {}
    for t in raw_tasks:
        tid = ctx.get(t, "id", "task", None, str)
        steps = tuple(Step(ctx.get(s, "primitive", "task", tid, str, PRIMITIVES),
                           ctx.get(s, "target", "task", tid, str, ("articulated", "item")))
                      for s in ctx.get(t, "steps", "task", tid, list))
        if not steps:
            raise ctx.fail("task", tid, "steps", "empty")
        tasks[tid] = Task(tid, ctx.get(t, "horizon", "task", tid, str, HORIZONS), steps)

    raw_vars = ctx.get(doc, "variations", "suite", None, list)
    _unique(ctx, "variation", raw_vars)
    variations: dict[str, Variation] = {}
    for v in raw_vars:
        vid = ctx.get(v, "id", "variation", None, str)
        split = ctx.get(v, "split", "variation", vid, str, SPLITS)
        level = ctx.get(v, "level", "variation", vid, str, LEVELS, default="L0" if split == "train" else ...)
        base_id = ctx.get(v, "base", "variation", vid, str, default=None)
        if base_id is not None:
            if base_id not in variations or variations[base_id].split != "train":
                raise ctx.fail("variation", vid, "base", f"{base_id!r} is not a training variation listed above")
            b = variations[base_id]
            variations[vid] = Variation(vid, b.task, b.instance, b.part, split, level, b.instructions, b.items,
                                        base_id, "novel")
            continue
        task = ctx.get(v, "task", "variation", vid, str)
        if task not in tasks:
            raise ctx.fail("variation", vid, "task", f"unknown task {task!r}")
        inst = ctx.get(v, "instance", "variation", vid, str)
        if inst not in instances:
            raise ctx.fail("variation", vid, "instance", f"unknown instance {inst!r}")
        part = ctx.get(v, "part", "variation", vid, str)
        if part not in {p.id for p in instances[inst].parts}:
            raise ctx.fail("variation", vid, "part", f"instance {inst!r} has no part {part!r}")
        items = tuple(ctx.get(v, "items", "variation", vid, list, default=[]))
        for item in items:
            if item not in instances or categories[instances[item].category].articulation != "none":
                raise ctx.fail("variation", vid, "items", f"{item!r} is not a rigid item instance")
        instr = ctx.get(v, "instructions", "variation", vid, list)
        if not instr or not all(isinstance(s, str) and s for s in instr):
            raise ctx.fail("variation", vid, "instructions", "needs one or more non-empty strings")
        variations[vid] = Variation(vid, task, inst, part, split, level, tuple(instr), items, None, "train")

    scenery = ctx.get(doc, "scenery", "suite", None, dict, default={})
    domains = {c.domain for c in categories.values()}
    for domain in scenery:
        if domain not in domains:
            raise ctx.fail("scenery", None, domain, f"no category has domain {domain!r} (domains: {sorted(domains)})")
    suite = Suite(name, version, path, hashlib.sha256(raw_bytes).hexdigest(), placements, categories,
                  instances, tasks, variations, dict(scenery))
    _check_levels(ctx, suite)
    return suite


def _check_levels(ctx: _Ctx, suite: Suite) -> None:
    """Every variation's level must match the axis on which it is novel."""
    train = suite.variations_of("train")
    if not train:
        raise ctx.fail("variations", None, "split", "no training variation")
    train_instances = {v.instance for v in train}
    train_parts = {(v.instance, v.part) for v in train}
    train_categories = {suite.instances[i].category for i in train_instances}
    for v in suite.variations.values():
        horizon = suite.tasks[v.task].horizon
        cat = suite.instances[v.instance].category
        problem = None
        if v.split == "train":
            problem = "training variations must be short-horizon" if horizon != "short" else None
        elif v.level == "L0":
            problem = None if v.base else "an L0 test variation needs a 'base' training variation"
        elif v.level == "L1":
            if v.instance not in train_instances:
                problem = f"L1 needs a training instance, {v.instance!r} is not one"
            elif (v.instance, v.part) in train_parts:
                problem = f"L1 needs a novel part, {v.instance}.{v.part} is used in training"
        elif v.level == "L2":
            if cat not in train_categories:
                problem = f"L2 needs a training category, {cat!r} is not one (that is L3)"
            elif v.instance in train_instances:
                problem = f"L2 needs a novel instance, {v.instance!r} is used in training"
        elif v.level == "L3":
            problem = f"L3 needs a novel category, {cat!r} is used in training" if cat in train_categories else None
        elif v.level == "L4":
            problem = "L4 needs a long-horizon task" if horizon != "long" else None
        if v.level != "L4" and v.split == "test" and horizon != "short":
            problem = f"a long-horizon task is L4, not {v.level}"
        if problem:
            raise ctx.fail("variation", v.id, "level", problem)


def render_suite(suite: Suite) -> str:
    """A human-readable listing: counts first, then every variation grouped by split and level."""
    c = suite.counts()
    lines = [
        f"suite {suite.name} v{suite.version}  ({suite.path.name}, sha256 {suite.sha256[:12]})",
        f"  categories {len(suite.categories)}, instances {len(suite.instances)}, tasks {len(suite.tasks)}, "
        f"variations {len(suite.variations)}",
        f"  train: {c['train_tasks']} tasks / {c['train_variations']} variations",
        f"  short-horizon test: {c['short_test_tasks']} tasks / {c['short_test_variations']} variations "
        f"(L0 {c['test_L0']}, L1 {c['test_L1']}, L2 {c['test_L2']}, L3 {c['test_L3']})",
        f"  long-horizon test (L4): {c['long_test_tasks']} tasks / {c['long_test_variations']} variations",
        f"  test in all: {c['short_test_tasks'] + c['long_test_tasks']} scenes (tasks) / "
        f"{c['short_test_variations'] + c['long_test_variations']} variations",
        "  articulated categories by domain: " + ", ".join(f"{d} {n}" for d, n in sorted(Counter(
            k.domain for k in suite.categories.values() if k.articulation != "none").items()))
        + (f"; scenery: {', '.join(f'{d} → {r}' for d, r in suite.scenery.items())}" if suite.scenery else ""),
    ]
    for split, level in [("train", None), *(("test", lv) for lv in LEVELS)]:
        vs = suite.variations_of(split, level)
        lines.append(f"\n{split}{' ' + level if level else ''} ({len(vs)})")
        for v in vs:
            inst = suite.instances[v.instance]
            part = inst.part(v.part)
            extra = f" + {', '.join(v.items)}" if v.items else ""
            lines.append(f"  {v.id:46s} {inst.category}/{v.instance}.{v.part} ({part.articulation}){extra}"
                         f"  \"{v.instructions[0]}\"")
    return "\n".join(lines)
