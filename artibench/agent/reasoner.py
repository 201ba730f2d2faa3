"""The Task Reasoner's contract: a plan of (primitive, target, success condition) for an
instruction and the scene's objects, checked against one schema and the scene.

``PLAN_SCHEMA`` (JSON schema, checked by ``jsonschema``) and ``validate_plan`` (grounding against
the scene) are what every reasoner's plan passes: the offline parser (``rule_reasoner``) and a chat
model (``chat_reasoner``) alike. ``scene_of`` lists a scene's objects with what instructions call
them: the suite's nouns and words, and the lexicon's synonyms (``lexicon.yaml``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from functools import cache

import jsonschema

from artibench.agent.lexicon import load_lexicon
from artibench.datasets.suite import Suite, Variation
from artibench.envs.assets.generators import expand

#: a step's success condition, by primitive (checked by the verifier from observations)
SUCCESS = {"open": "part_open", "close": "part_closed", "pick": "item_grasped", "place": "item_inside"}

PLAN_SCHEMA = {
    "type": "object",
    "required": ["instruction", "steps"],
    "properties": {
        "instruction": {"type": "string"},
        "steps": {
            "type": "array", "minItems": 1,
            "items": {
                "type": "object",
                "required": ["primitive", "target", "success"],
                "additionalProperties": False,
                "properties": {
                    "primitive": {"enum": list(SUCCESS)},
                    "target": {"type": "string", "minLength": 1},
                    "part": {"type": ["string", "null"]},
                    "item": {"type": ["string", "null"]},
                    "success": {"type": "object", "required": ["predicate"],
                                "properties": {"predicate": {"enum": list(SUCCESS.values())}}},
                },
            },
        },
    },
}


class Ungroundable(ValueError):
    """The instruction cannot be turned into a plan for this scene; ``reason`` says why."""

    def __init__(self, instruction: str, reason: str):
        super().__init__(f"cannot ground {instruction!r}: {reason}")
        self.instruction, self.reason = instruction, reason


@dataclass(frozen=True)
class SceneObject:
    """An object of the scene as the reasoner sees it (from the observation's object list)."""

    id: str  # instance id, e.g. "drawer2"
    category: str
    nouns: tuple[str, ...]  # what instructions call its category
    words: tuple[str, ...] = ()  # what tells it from others of its category
    parts: dict[str, tuple[str, ...]] = field(default_factory=dict)  # part id → its words (id first)
    hinge: str = ""  # where a hinged part's axis lies (bottom, back_top, left, right); "" for drawers
    order: tuple[str, ...] = ()  # stacked parts from the top ("the second drawer from the bottom")

    @property
    def is_item(self) -> bool:
        return not self.parts


@dataclass(frozen=True)
class PlanStep:
    primitive: str  # open | close | pick | place
    target: str  # the object acted on (for pick: the item; for place: the container)
    part: str | None = None  # the part of ``target`` (articulated primitives and place)
    item: str | None = None  # the item carried (place)
    success: dict = field(default_factory=dict)  # {"predicate": …, plus its arguments}


@dataclass(frozen=True)
class Plan:
    instruction: str
    steps: tuple[PlanStep, ...]
    reasoner: str = "rules"

    def to_json(self) -> dict:
        return {"instruction": self.instruction, "steps": [asdict(s) for s in self.steps]}


def scene_from_variation(suite: Suite, variation: Variation) -> list[SceneObject]:
    """The objects a variation's scene holds: its articulated instance and its items."""
    return scene_of(suite, variation.instance, variation.items)


def scene_of(suite: Suite, instance: str, items: tuple[str, ...] = ()) -> list[SceneObject]:
    """Scene objects for an articulated ``instance`` of ``suite`` and rigid ``items``, every noun and
    word normalised as instructions are (``lexicon.Lexicon.phrase``) and with the lexicon's synonyms."""
    lex = load_lexicon()

    def words(*groups) -> tuple[str, ...]:
        return tuple(dict.fromkeys(lex.phrase(w) for g in groups for w in g))

    out = []
    for iid in (instance, *items):
        inst = suite.instances[iid]
        cat = suite.categories[inst.category]
        parts = {p.id: words((p.id.replace("_", " "),), p.words, lex.parts.get(p.id, ())) for p in inst.parts}
        nouns = (words(cat.nouns, lex.categories.get(cat.id, ())) if parts
                 else words((iid.replace("_", " "),), lex.items.get(iid, ())))
        stacked = cat.articulation == "prismatic" and len(parts) > 1  # drawers are numbered from the top
        out.append(SceneObject(iid, cat.id, nouns, words(inst.words), parts, _hinge(cat.asset, inst.params),
                               tuple(parts) if stacked else ()))
    return out


def _hinge(asset: str, params: dict) -> str:
    """Where a hinged part's axis lies, as the category's generator builds it ("" for drawers and items)."""
    return str(expand(asset, params)[1].get("hinge", ""))


@cache
def _plan_validator():
    """``PLAN_SCHEMA``'s validator, built once: ``jsonschema.validate`` checks the schema itself on every
    call, which was nine tenths of a plan's time."""
    cls = jsonschema.validators.validator_for(PLAN_SCHEMA)
    cls.check_schema(PLAN_SCHEMA)
    return cls(PLAN_SCHEMA)


def validate_plan(doc: dict, scene: list[SceneObject]) -> Plan:
    """Check a plan document (any reasoner's JSON) against ``PLAN_SCHEMA`` and the scene.

    Raises:
        ValueError: naming the step and field that is malformed or names something not in the scene.
    """
    if (exc := jsonschema.exceptions.best_match(_plan_validator().iter_errors(doc))) is not None:
        where = "/".join(str(p) for p in exc.absolute_path) or "plan"
        raise ValueError(f"plan {where}: {exc.message}")
    objects = {o.id: o for o in scene}
    steps = []
    for i, s in enumerate(doc["steps"]):
        target = objects.get(s["target"])
        if target is None:
            raise ValueError(f"plan step {i}: target {s['target']!r} is not in the scene {sorted(objects)}")
        if s["primitive"] in ("open", "close", "place") and s.get("part") not in target.parts:
            raise ValueError(f"plan step {i}: part {s.get('part')!r} is not a part of {target.id!r} "
                             f"({sorted(target.parts)})")
        if s["primitive"] == "pick" and not target.is_item:
            raise ValueError(f"plan step {i}: pick target {target.id!r} is not a rigid item")
        if s["primitive"] == "place" and (s.get("item") not in objects or not objects[s["item"]].is_item):
            raise ValueError(f"plan step {i}: place needs an item of the scene, got {s.get('item')!r}")
        if s["success"]["predicate"] != SUCCESS[s["primitive"]]:
            raise ValueError(f"plan step {i}: {s['primitive']} succeeds by {SUCCESS[s['primitive']]!r}, "
                             f"not {s['success']['predicate']!r}")
        steps.append(PlanStep(s["primitive"], s["target"], s.get("part"), s.get("item"), dict(s["success"])))
    return Plan(doc["instruction"], tuple(steps))


def choose_view(target_pixels: dict[str, int]) -> str:
    """The most informative camera: the one that sees most of the target part (its segmentation
    pixel count per camera); ties go to the first camera given.

    Raises:
        ValueError: no camera sees the target at all (the agent then keeps its default view).
    """
    if not target_pixels or max(target_pixels.values()) <= 0:
        raise ValueError(f"no camera sees the target part (pixels per camera: {target_pixels})")
    return max(target_pixels, key=lambda cam: (target_pixels[cam], -list(target_pixels).index(cam)))
