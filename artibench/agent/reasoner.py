"""The Task Reasoner: instruction + the scene's objects → a plan of (primitive, target, success condition).

One interface (``Reasoner.plan``), a registry (``REASONERS``) and one offline default, ``rules``:
a parser over the suite's own vocabulary (category nouns, instance and part words from the suite
file, item ids) and a small verb lexicon. It grounds every mention in the scene it is given and
rejects, with a reason, what it cannot ground: no known verb, an object or item that is not in the
scene, a modifier that fits no object there ("the grey cabinet" in a scene without one), or an
unspecified part of a many-part object.

Every plan, whichever reasoner made it, passes ``validate_plan``: the JSON schema ``PLAN_SCHEMA``
(checked by ``jsonschema``) and grounding against the scene. The paper's VLM reasoner (an
OpenAI-compatible backend) will produce the same JSON and go through the same check.

Written by hand: the parser (no library parses this closed, suite-defined vocabulary better than
a lexicon does; a hosted VLM is the optional heavier path).
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass, field

import jsonschema

from artibench.datasets.suite import Suite, Variation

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
    opens_downward: bool = False  # a bottom-hinged door: "pull it down" opens it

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
    """Scene objects for an articulated ``instance`` of ``suite`` and rigid ``items``."""
    out = []
    for iid in (instance, *items):
        inst = suite.instances[iid]
        cat = suite.categories[inst.category]
        parts = {p.id: (p.id.replace("_", " "), *p.words) for p in inst.parts}
        nouns = cat.nouns if parts else (iid.replace("_", " "),)
        out.append(SceneObject(iid, cat.id, nouns, inst.words, parts, inst.params.get("hinge") == "bottom"))
    return out


def validate_plan(doc: dict, scene: list[SceneObject]) -> Plan:
    """Check a plan document (any reasoner's JSON) against ``PLAN_SCHEMA`` and the scene.

    Raises:
        ValueError: naming the step and field that is malformed or names something not in the scene.
    """
    try:
        jsonschema.validate(doc, PLAN_SCHEMA)
    except jsonschema.ValidationError as exc:
        where = "/".join(str(p) for p in exc.absolute_path) or "plan"
        raise ValueError(f"plan {where}: {exc.message}") from None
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


# ---------------------------------------------------------------------------- the rule reasoner
_PUT_VERBS = ("put", "place", "store", "throw", "dispose", "drop")
_CLOSE_WORDS = ("close", "closed", "shut")
_OPEN_WORDS = ("open", "out", "lift", "raise")
_PUSH_WORDS = ("push", "in")  # "push the drawer", "slide it in"


#: what this parser does not understand and must not guess at: an instruction that uses one is
#: refused, naming what it found and the candidates, instead of planned on the words it does know
#: ("pull out the 2nd drawer from the top" would otherwise open the top drawer). Each entry:
#: (pattern over the normalised text, what the refusal says)
_NOT_UNDERSTOOD = (
    (re.compile(r" (?:then|afterwards|after that|again|before|next|finally|once) "),
     "a sequence of motions is not understood (one motion, or one item put away, per instruction)"),
    (re.compile(r" (?:not|don t|dont|never|leave|except|without|instead|but) "),
     "what not to do is not understood; say only what to do"),
    (re.compile(r" (?:whichever|which is|that is|that s|already|currently|still|is open|is closed) "),
     "the parts' state is not given to this reasoner"),
    (re.compile(r" (?:\d+(?:st|nd|rd|th)|first|second|third|fourth|fifth|last|two|three|four) "
                r"| from the (?:top|bottom|left|right) "),
     "counting or ordering parts is not understood"),
    (re.compile(r" one | the other | (?:it|that|this) (?:too|also|as well) "),
     "a reference to another part is not understood"),
)


def _not_understood(instruction: str, text: str, target: SceneObject) -> None:
    """Refuse what ``_NOT_UNDERSTOOD`` names, with the target's parts as the question's candidates."""
    for pattern, why in _NOT_UNDERSTOOD:
        if m := pattern.search(text):
            raise Ungroundable(instruction, f"{why} ({m.group(0).strip()!r}); which part of the {target.id}: "
                                            f"{', '.join(target.parts)}?")


def _normalise(text: str) -> str:
    text = text.lower().replace("'s", " ")
    return " " + re.sub(r"[^a-z0-9 ]+", " ", text).strip() + " "


def _has(text: str, phrase: str) -> bool:
    return f" {phrase} " in text


def _mentions(text: str, phrases: tuple[str, ...]) -> str | None:
    """The longest of ``phrases`` found in ``text`` (word-bounded), or None."""
    hits = [p for p in phrases if _has(text, p)]
    return max(hits, key=len) if hits else None


class RuleReasoner:
    """The offline default: a parser over the suite vocabulary (see the module docstring).

    Args:
        modifiers: every instance word of the suite ("grey", "small", …): one that the instruction
            uses must describe the object it grounds to, even when the scene holds a single object.
    """

    name = "rules"

    def __init__(self, modifiers: frozenset[str] = frozenset()):
        self.modifiers = frozenset(modifiers)

    @classmethod
    def for_suite(cls, suite: Suite) -> RuleReasoner:
        return cls(frozenset(w for inst in suite.instances.values() for w in inst.words))

    def plan(self, instruction: str, scene: list[SceneObject]) -> Plan:
        text = _normalise(instruction)
        items = [o for o in scene if o.is_item]
        containers = [o for o in scene if not o.is_item]
        item = self._item(text, items, containers)
        if item is not None:
            text = text.replace(f" {_mentions(text, item.nouns)} ", " ", 1)
        target = self._object(instruction, text, containers)
        _not_understood(instruction, text, target)
        part = self._part(instruction, text, target)
        if item is not None:
            if not any(_has(text, v) for v in _PUT_VERBS):
                raise Ungroundable(instruction, f"what to do with the {item.id} (known verbs: {', '.join(_PUT_VERBS)})")
            steps = [("open", target.id, part, None), ("pick", item.id, None, None),
                     ("place", target.id, part, item.id)]
            if _has(text, "and close") or _has(text, "and shut"):
                steps.append(("close", target.id, part, None))
        elif any(_has(text, v) for v in _PUT_VERBS) and not _has(text, "down"):
            names = ", ".join(o.id for o in items) or "none"
            raise Ungroundable(instruction, f"it asks to move an item that is not in the scene (items: {names})")
        else:
            steps = [(self._primitive(instruction, text, target), target.id, part, None)]
        doc = {"instruction": instruction, "steps": [
            {"primitive": p, "target": t, "part": pt, "item": it,
             "success": {"predicate": SUCCESS[p], **({"part": pt} if pt and p != "pick" else {}),
                         **({"item": it or t} if p in ("pick", "place") else {})}}
            for p, t, pt, it in steps]}
        return validate_plan(doc, scene)

    @staticmethod
    def _item(text: str, items: list[SceneObject], containers: list[SceneObject]) -> SceneObject | None:
        object_nouns = [n for o in containers for n in o.nouns if _has(text, n)]
        hits = []
        for o in items:
            m = _mentions(text, o.nouns)
            # an item noun inside a mentioned object noun ("can" in "trash can") is not the item
            if m and not any(n != m and _has(f" {n} ", m) for n in object_nouns):
                hits.append((len(m), o))
        return max(hits, key=lambda x: x[0])[1] if hits else None

    def _object(self, instruction: str, text: str, containers: list[SceneObject]) -> SceneObject:
        named = [o for o in containers if _mentions(text, o.nouns)]
        if not named:
            seen = ", ".join(f"{o.id} ({'/'.join(o.nouns)})" for o in containers) or "nothing articulated"
            raise Ungroundable(instruction, f"it names no object of the scene; the scene has {seen}")
        used = {w for w in self.modifiers | {w for o in named for w in o.words} if _has(text, w)}
        fitting = [o for o in named if used <= set(o.words)]
        if not fitting:
            raise Ungroundable(instruction, f"no object of the scene is {' '.join(sorted(used))}: " + ", ".join(
                f"{o.id} is {'/'.join(o.words) or 'not described'}" for o in named))
        if len(fitting) > 1:  # the most specific description wins ("the grey cabinet" over "the cabinet")
            best = max(len(used & set(o.words)) for o in fitting)
            fitting = [o for o in fitting if len(used & set(o.words)) == best]
        if len(fitting) > 1:
            raise Ungroundable(instruction, f"ambiguous: {[o.id for o in fitting]} all fit")
        return fitting[0]

    @staticmethod
    def _part(instruction: str, text: str, target: SceneObject) -> str:
        named = {pid: m for pid, words in target.parts.items() if (m := _mentions(text, words))}
        if len(named) > 1:  # "upper middle" also contains "middle": keep the longest mention
            longest = max(len(m) for m in named.values())
            named = {p: m for p, m in named.items() if len(m) == longest}
        if len(named) == 1:
            return next(iter(named))
        if len(target.parts) == 1:
            return next(iter(target.parts))
        raise Ungroundable(instruction, f"which part of the {target.id}: {', '.join(target.parts)}?")

    @staticmethod
    def _primitive(instruction: str, text: str, target: SceneObject) -> str:
        if any(_has(text, w) for w in _CLOSE_WORDS) and any(_has(text, w) for w in ("open", "lift", "raise")):
            raise Ungroundable(instruction, "it asks to open and to close: one motion per instruction, which one?")
        if any(_has(text, w) for w in _CLOSE_WORDS):
            return "close"
        if any(_has(text, w) for w in _OPEN_WORDS) or _has(text, "flip"):
            return "open"
        if any(_has(text, w) for w in _PUSH_WORDS):
            return "close"
        if _has(text, "down"):  # "pull the oven door down" opens it; "put the seat down" closes it
            return "open" if target.opens_downward else "close"
        raise Ungroundable(instruction, "no known verb (open, close, shut, pull … out, push … in, lift, "
                                        "put … in …)")


def choose_view(target_pixels: dict[str, int]) -> str:
    """The most informative camera: the one that sees most of the target part (its segmentation
    pixel count per camera); ties go to the first camera given.

    Raises:
        ValueError: no camera sees the target at all (the agent then keeps its default view).
    """
    if not target_pixels or max(target_pixels.values()) <= 0:
        raise ValueError(f"no camera sees the target part (pixels per camera: {target_pixels})")
    return max(target_pixels, key=lambda cam: (target_pixels[cam], -list(target_pixels).index(cam)))
