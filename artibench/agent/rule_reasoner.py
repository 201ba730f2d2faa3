"""The offline task reasoner (``--reasoner rules``, the default): English instructions grounded in the
scene's objects, parts and items, or refused with a question.

An instruction is read into clauses (``language.ClauseReader``: sequences, negations, purposes,
ordinals, places in a stack, states, statements, pronouns) over lemmatised, spell-checked words
(``lexicon``). Each clause is then grounded here: which object (its nouns, the suite's modifiers, a
pronoun or a first verbless clause for the one meant), which part (named, counted in a stack, above,
below or between named parts, "the other one", "the drawer" just named, named by its state in the
``state`` the agent passes), and which motion (the verb, a direction resolved by the part's hinge,
or the verb of the clause before: "open the bottom drawer, then the top one"). A clause that only
says how things are ("the fridge is open", "someone left it open") names what "it" means next.

**It never guesses.** Whatever it cannot ground to exactly one reading (two parts fit, a state it is
not given, a count with nothing to count from, "left", "all", "halfway", a condition, a word it does
not know, the same motion twice in a row) is refused with ``Ungroundable``, whose reason names what
it found and the candidates. A refusal is a good answer; a wrong plan is a bug
(``bench/reasoner_language.py`` counts both on a held-out corpus).
"""

from __future__ import annotations

import re

from artibench.agent.language import Clause, ClauseReader
from artibench.agent.lexicon import (
    FUNCTION_WORDS,
    Lexicon,
    correct_spelling,
    has_phrase,
    load_lexicon,
    mentions,
    near_a_known_word,
)
from artibench.agent.reasoner import SUCCESS, Plan, SceneObject, Ungroundable, validate_plan
from artibench.agent.stack_places import part_between, part_placed
from artibench.datasets.suite import Suite

#: a part counts as open from this fraction of its range and as closed up to this one; a part in
#: between is neither, so "the open drawer" cannot mean a drawer left 5 % ajar
OPEN_FROM, CLOSED_TO = 0.1, 0.02
#: the categories whose part is what "throw it away" opens, when no receptacle is named
_DISPOSAL = ("bin", "trashcan")
#: the motions a clause's verb can ask for, beside carrying ("put", …)
_MOTIONS = frozenset({"open", "close", "up", "down", "up_particle", "down_particle"})
#: the verb kinds that carry a named item into a receptacle
_CARRY = frozenset({"put", "put_for", "dispose", "move"})
_DETERMINERS = frozenset("the a an my your our this that its".split())
#: a purpose whose doer is the person ("… so I can put my socks in") asks the robot for nothing
_PERSONS_PURPOSE = re.compile(r"^(?:so that|so|in order that) (?:i|we) ")
_PRONOUN_IN = re.compile(r" (?:it|them|its|their) ")
#: what a plan cannot express, refused on sight: (pattern over the normalised words, why)
_NOT_EXPRESSIBLE = (
    (re.compile(r" (?:all|both|every|each|any|some|several|many|whole) "),
     "more than one part at a time is not understood (one part per clause)"),
    (re.compile(r" (?:\d+|two|three|four|five|six|number) "), "counting parts is not understood"),
    (re.compile(r" (?:half|halfway|little|slightly|partly|partially|bit|degree|percent|cm|centimetre|inch|"
                r"quarter|more|less|wider|further) "),
     "how far to move a part is not understood (open and close move it all the way)"),
    (re.compile(r" (?:if|unless|whether|in case|otherwise|until|while) "), "conditions are not understood"),
    # "left" after its subject is "leave" ("someone left the fridge open"), "right out" is how far
    (re.compile(r"(?<! someone)(?<! somebody)(?<! you)(?<! i)(?<! we)(?<! they)(?<! have)(?<! be)"
                r" (?:leftmost|rightmost|left|right)"
                r"(?! open| closed| shut| ajar| out| in| up| down| at| back| away| after| before| now| there) "),
     "left and right are not understood for parts"),
    (re.compile(r" (?:beside|next to(?! last)|near|one up from|one down from) "),
     "a part's place beside another is not understood (only above or below it in a stack)"),
)
#: a place above or below that names no part it is against ("flip the lid over") is refused
_UNPLACED = re.compile(r" (?:below|above|under|beneath|underneath|over|between) ")
#: a clause whose subject is a person ("someone left the fridge open") says what is, not what to do
#: ("you" is the robot: "once you have opened the box" is a step)
_STATEMENT = re.compile(r"^ (?:i|we|they|he|she|someone|somebody) "
                        r"(?!be |have to |need |want |like |would |wish |must |should )")


class RuleReasoner:
    """See the module docstring.

    Args:
        modifiers: every instance word of the suite ("grey", "small", …): one that the instruction
            uses must describe the object it grounds to, even when the scene holds a single object.
        lexicon: the English it reads (default ``lexicon.yaml``).
    """

    name = "rules"

    def __init__(self, modifiers: frozenset[str] = frozenset(), lexicon: Lexicon | None = None,
                 nouns: frozenset[str] = frozenset()):
        self.lex = lexicon or load_lexicon()
        self.modifiers = frozenset(self.lex.phrase(m) for m in modifiers)
        # what the suite calls its objects and items: one the scene does not hold is never grounded to another
        self.nouns = frozenset(self.lex.phrase(n) for n in nouns) | frozenset(
            p for group in (*self.lex.categories.values(), *self.lex.items.values()) for p in group)
        self.reader = ClauseReader(self.lex)
        # the nouns a clause may name of something the scene lacks; "trash" the verb is no trash
        self._object_nouns = tuple(self.nouns - {p for phrases in self.lex.verbs.values() for p in phrases})
        by_phrase: dict[str, set[str]] = {}
        for kind, phrases in self.lex.verbs.items():
            for p in phrases:
                by_phrase.setdefault(p, set()).add(kind)
        self._verbs = sorted(by_phrase.items(), key=lambda x: -len(x[0]))  # (phrase, its kinds)
        self._vocab = frozenset(w for phrases in (*self.lex.verbs.values(), *self.lex.states.values(),
                                                  *self.lex.categories.values(), *self.lex.parts.values(),
                                                  *self.lex.items.values(), self.lex.negations, self.lex.fillers,
                                                  self.lex.exclusions, self.lex.sequence, self.lex.reversed)
                                for p in phrases for w in p.split()) | self.modifiers | set(self.lex.ordinals)

    @classmethod
    def for_suite(cls, suite: Suite) -> RuleReasoner:
        nouns = {n for cat in suite.categories.values() for n in cat.nouns} | {
            iid.replace("_", " ") for iid, inst in suite.instances.items() if not inst.parts}
        return cls(frozenset(w for inst in suite.instances.values() for w in inst.words), nouns=frozenset(nouns))

    # ------------------------------------------------------------------ the plan
    def plan(self, instruction: str, scene: list[SceneObject],
             state: dict[str, dict[str, float]] | None = None) -> Plan:
        """The plan for ``instruction`` in ``scene``; ``state``: object id → part → open fraction
        (what "the drawer that is open" is grounded in; without it such an instruction is refused).

        Raises:
            Ungroundable: the reason names what was not understood and the candidates.
        """
        known = self._vocab | {w for o in scene for g in (o.nouns, o.words, *o.parts.values()) for p in g
                               for w in p.split()}
        words = correct_spelling(self.lex.words(instruction), known)
        text = self.reader.strip_fillers(" " + " ".join(words) + " ")  # "all the way" counts no parts
        for pattern, why in _NOT_EXPRESSIBLE:
            if m := pattern.search(text):
                raise Ungroundable(instruction, f"{why} ({m.group(0).strip()!r}){self._question(scene)}")
        clauses = self.reader.read(words)
        for c in clauses:
            if m := _UNPLACED.search(c.text):
                raise Ungroundable(instruction, f"a part's place relative to another is not understood "
                                                f"({m.group(0).strip()!r}){self._question(scene)}")
        items = [o for o in scene if o.is_item]
        containers = [o for o in scene if not o.is_item]
        excluded: set[tuple[str, str]] = set()
        last: tuple[SceneObject, str] | None = None
        for c in (c for c in clauses if c.negated):  # what not to do holds for the whole instruction
            if (got := self._ground(instruction, c, containers, last, set(), state, strict=False)) is not None:
                excluded.add((got[0].id, got[1]))
                last = got
        positive = [c for c in clauses if not c.negated]
        if not positive:
            raise Ungroundable(instruction, "it says only what not to do; what should be done?")
        steps: list[tuple[str, str, str | None, str | None]] = []
        verb, last_item = None, None
        for i, c in enumerate(positive):
            self._purpose(instruction, c, scene)
            kinds = self._kinds(c.text)
            statement = bool(_STATEMENT.match(c.text))  # "I've finished my drink", "someone left it open"
            if statement or ((c.described or has_phrase(c.text, "be")) and not kinds):  # what "it" means next, no step
                if (said := self._item(c.text, items, containers)) is not None:
                    last_item = said
                elif (got := self._ground(instruction, c if state else Clause(c.text), containers, last, excluded,
                                          state, strict=False)) is not None:
                    last = got
                continue
            item = self._item(c.text, items, containers)
            if item is not None and kinds <= {"push"} and any(has_phrase(c.text, w) for w in ("in", "into", "inside")):
                kinds = {"put"}  # "apple in the box": an item put somewhere, said without the verb
            if item is None and not kinds and verb is None and any(self._kinds(d.text) for d in positive[i + 1:]):
                try:  # "bottom drawer, close it", "microwave, close the door": what the next clause acts on
                    obj = self._object(instruction, c, containers, last)
                except Ungroundable:
                    obj = None
                if obj is not None:
                    got = self._ground(instruction, c, containers, last, excluded, state, strict=False)
                    last = got or (obj, None)
                    continue
            if item is None and c.pronoun and last_item is not None and kinds & _CARRY:
                item = last_item  # "the can is rubbish, put it in the bin"
            if item is not None and kinds & _CARRY:
                obj, part = self._receptacle(instruction, c, item, containers, last, excluded, state, kinds)
                self._not_in_scene(instruction, c.text, scene)
                self._unknown_word(instruction, c.text, known)
                if not steps or steps[-1] != ("open", obj.id, part, None):
                    steps.append(("open", obj.id, part, None))
                steps += [("pick", item.id, None, None), ("place", obj.id, part, item.id)]
                verb, last = "put", (obj, part)
                continue
            if item is not None:
                raise Ungroundable(instruction, f"what to do with the {item.id} (put it in something?)")
            if kinds & {"put", "put_for", "dispose"} and not kinds & _MOTIONS:
                names = ", ".join(o.id for o in items) or "none"
                raise Ungroundable(instruction, f"it asks to move an item that is not in the scene (items: {names})")
            borrow = positive[i + 1] if i + 1 < len(positive) and self._bare(c) else None
            obj, part = self._ground(instruction, borrow or c, containers, last, excluded, state)
            self._not_in_scene(instruction, c.text, scene)
            self._unknown_word(instruction, c.text, known)
            primitive = self._primitive(instruction, kinds, obj) or (verb if verb in ("open", "close") else None)
            if primitive is None:
                raise Ungroundable(instruction, "no known verb (open, close, shut, pull … out, push … in, lift, "
                                                "lower, put … in …)")
            steps.append((primitive, obj.id, part, None))
            verb, last = primitive, (obj, part)
        if not steps:
            raise Ungroundable(instruction, "it says how things are, not what to do; what should be done?")
        for a, b in zip(steps, steps[1:], strict=False):  # "open the fridge and the freezer": two things meant
            if a == b:
                raise Ungroundable(instruction, f"it asks to {a[0]} the {a[1]}'s {a[2]} twice in a row: are two "
                                                f"different things meant?{self._question(scene)}")
        doc = {"instruction": instruction, "steps": [
            {"primitive": p, "target": t, "part": pt, "item": it,
             "success": {"predicate": SUCCESS[p], **({"part": pt} if pt and p != "pick" else {}),
                         **({"item": it or t} if p in ("pick", "place") else {})}}
            for p, t, pt, it in steps]}
        return validate_plan(doc, scene)

    # ------------------------------------------------------------------ words → what they ask
    def _kinds(self, text: str) -> set[str]:
        """The verb kinds ``text`` uses, longest phrase first ("put down" is not "put")."""
        found = set()
        for phrase, kinds in self._verbs:
            if has_phrase(text, phrase):
                found |= kinds
                text = text.replace(f" {phrase} ", " | ")
        return found

    def _not_in_scene(self, instruction: str, text: str, scene: list[SceneObject]) -> None:
        """Refuse a clause that grounded but also names an object or item the scene does not hold ("the
        freezer drawer" beside a fridge with no drawer), once the scene's own nouns and words are taken out."""
        own = sorted({p for o in scene for g in (o.nouns, o.words, *o.parts.values()) for p in g}, key=len,
                     reverse=True)
        for phrase in own:
            text = text.replace(f" {phrase} ", " | ")
        if (noun := mentions(text, self._object_nouns)) is not None:
            have = ", ".join(o.id for o in scene)
            raise Ungroundable(instruction, f"it names a {noun}, which the scene does not have (it has {have})")

    def _unknown_word(self, instruction: str, text: str, known: frozenset[str]) -> None:
        """Refuse a clause with a word it does not know, nor a near miss of one ("take the hammer out of
        the toolbox"): a plan would then guess at what that word adds."""
        for w in text.split():
            if (w.isalpha() and w not in known and w not in FUNCTION_WORDS and w not in _DETERMINERS
                    and not near_a_known_word(w, known)):
                raise Ungroundable(instruction, f"it does not know what {w!r} means here; say it with the "
                                                f"scene's words{self._question([])}")

    def _purpose(self, instruction: str, c: Clause, scene: list[SceneObject]) -> None:
        if c.purpose and _PERSONS_PURPOSE.match(c.purpose):
            return
        if c.purpose and not _PRONOUN_IN.search(f" {c.purpose} ") and not mentions(f" {c.purpose} ", tuple(
                p for o in scene for g in (o.nouns, *o.parts.values()) for p in g)):
            return  # it names nothing of the scene ("… to keep the food cold"): no motion asked of it
        asked = self._kinds(f" {c.purpose} ") if c.purpose else set()
        if asked and asked <= {"put", "put_for", "dispose"} and self._kinds(c.text) & {"put", "put_for", "dispose"}:
            return  # it restates the carrying the clause asks for ("throw the can in the bin to get rid of it")
        if asked & {"open", "close", "put"}:
            raise Ungroundable(instruction, f"a purpose that asks for another motion is not understood "
                                            f"({c.purpose!r}); say each motion, in order")

    @staticmethod
    def _primitive(instruction: str, kinds: set[str], obj: SceneObject) -> str | None:
        def direction(k: str) -> str:
            if obj.hinge == "bottom":  # an oven door opens downward
                return {"up": "close", "down": "open"}[k]
            if obj.hinge in ("back_top", "top"):  # a lid opens upward
                return {"up": "open", "down": "close"}[k]
            raise Ungroundable(instruction, f"'{k}' does not say which way the {obj.id}'s "
                                            f"{'door swings' if obj.hinge else 'drawer slides'}: open or close?")

        strong = {k for k in kinds if k in ("open", "close")} | {direction(k) for k in kinds if k in ("up", "down")}
        if not strong:  # a bare "up" or "down" only where no other verb decides
            strong = {direction(k.removesuffix("_particle")) for k in kinds if k in ("up_particle", "down_particle")}
        if not strong:
            strong = {"open" if k == "pull" else "close" for k in kinds if k in ("pull", "push")}
        if len(strong) > 1:
            raise Ungroundable(instruction, "it asks to open and to close the same part: which one?")
        return next(iter(strong), None)

    def _bare(self, c: Clause) -> bool:
        """A clause with a verb and nothing to act on ("open and close the top drawer": "open")."""
        return not (c.pronoun or c.other or c.state or c.ordinal or c.unanchored) and not any(
            w not in ("the", "a", "an", "|") for w in self._strip_verbs(c.text).split())

    def _strip_verbs(self, text: str) -> str:
        for phrase, _ in self._verbs:
            text = text.replace(f" {phrase} ", " ")
        return text

    # ------------------------------------------------------------------ grounding
    @staticmethod
    def _item(text: str, items: list[SceneObject], containers: list[SceneObject]) -> SceneObject | None:
        object_nouns = [n for o in containers for n in o.nouns if has_phrase(text, n)]
        hits = []
        for o in items:
            if not (m := mentions(text, o.nouns)):
                continue
            # an item noun inside a mentioned object noun ("can" in "trash can") is the item only where it
            # is said apart from that noun ("put the can in the trash can", "the bread in the bread box")
            rest = text
            for n in sorted((n for n in object_nouns if n != m and has_phrase(f" {n} ", m)), key=len, reverse=True):
                rest = rest.replace(f" {n} ", " | ")
            if has_phrase(rest, m):
                hits.append((len(m), o))
        return max(hits, key=lambda x: x[0])[1] if hits else None

    def _receptacle(self, instruction, c, item, containers, last, excluded, state, kinds):
        text = c.text.replace(f" {mentions(c.text, item.nouns)} ", " ", 1)
        pronoun = self.reader.refers_back(text)  # "throw this can away": "this" went with the item
        named = [o for o in containers if mentions(text, o.nouns) or any(mentions(text, w) for w in o.parts.values())]
        if not named and not pronoun and "dispose" in kinds:
            bins = [o for o in containers if o.category in _DISPOSAL]
            if len(bins) == 1:
                return bins[0], self._only_part(instruction, bins[0])
        if not named and not pronoun and last is not None:  # "open the microwave, then put the bread inside"
            named, pronoun = [last[0]], True
        if not named and not pronoun:
            where = ", ".join(o.id for o in containers) or "nothing"
            raise Ungroundable(instruction, f"where to put the {item.id}? (the scene has {where})")
        sub = Clause(text, state=c.state, ordinal=c.ordinal, unanchored=c.unanchored, pronoun=pronoun, other=c.other)
        return self._ground(instruction, sub, containers, last, excluded, state)

    @staticmethod
    def _only_part(instruction: str, obj: SceneObject) -> str:
        if len(obj.parts) != 1:
            raise Ungroundable(instruction, f"which part of the {obj.id}: {', '.join(obj.parts)}?")
        return next(iter(obj.parts))

    def _ground(self, instruction, c: Clause, containers, last, excluded, state, strict: bool = True):
        """The (object, part) clause ``c`` acts on; None where ``strict`` is off and it does not ground."""
        try:
            obj = self._object(instruction, c, containers, last)
            return obj, self._part(instruction, c, obj, last, excluded, state)
        except Ungroundable:
            if strict:
                raise
            return None

    def _object(self, instruction: str, c: Clause, containers: list[SceneObject], last) -> SceneObject:
        text = c.text
        named = [o for o in containers if mentions(text, o.nouns)]
        if not named:
            if (c.pronoun or c.other or self.reader.one_modifier(text) or self._bare(c)) and last is not None:
                return last[0]
            if c.pronoun or c.other:
                raise Ungroundable(instruction, "what 'it' or 'the other one' refers to: nothing was named before")
            by_part = [o for o in containers if any(mentions(text, w) for w in o.parts.values())]
            if len(by_part) == 1 or (len(containers) == 1 and (c.ordinal or c.state or c.unanchored or c.relative
                                                                or c.between)):
                return (by_part or containers)[0]
            seen = ", ".join(f"{o.id} ({'/'.join(o.nouns[:3])})" for o in containers) or "nothing articulated"
            raise Ungroundable(instruction, f"it names no object of the scene; the scene has {seen}")
        used = {w for w in self.modifiers | {w for o in named for w in o.words} if has_phrase(text, w)}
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

    def _part(self, instruction: str, c: Clause, obj: SceneObject, last, excluded, state) -> str:
        text = c.text
        if (mod := self.reader.one_modifier(text)) is not None:
            text += f"{mod} "
        named = {pid: m for pid, words in obj.parts.items() if (m := mentions(text, words))}
        if len(named) > 1:  # "upper middle" also contains "middle": a mention inside a longer one is not one
            named = {p: m for p, m in named.items()
                     if not any(m != n and has_phrase(f" {n} ", m) for n in named.values())}
        which = f"which part of the {obj.id}: {', '.join(obj.parts)}?"
        if len(named) > 1:
            raise Ungroundable(instruction, f"it names more than one part ({', '.join(named)}); {which}")
        candidates = list(named) or list(obj.parts)
        if c.ordinal is not None:
            n, anchor = c.ordinal
            if not obj.order:
                raise Ungroundable(instruction, f"the {obj.id}'s parts are not stacked, so they cannot be counted; "
                                                f"{which}")
            if anchor not in ("top", "bottom") or n > len(obj.order):
                raise Ungroundable(instruction, f"the {obj.id} has {len(obj.order)} parts from the top: "
                                                f"{', '.join(obj.order)}; which one?")
            counted = obj.order[n - 1] if anchor == "top" else obj.order[-n]
            if named and counted not in named:
                raise Ungroundable(instruction, f"'{next(iter(named))}' and the count ({counted}) disagree; {which}")
            candidates = [counted]
        elif c.relative is not None:
            candidates = [part_placed(instruction, c.relative, obj, last, named, which)]
        elif c.between is not None:
            candidates = [part_between(instruction, c.between, obj, named, which)]
        elif c.unanchored is not None and not named:
            raise Ungroundable(instruction, f"'{c.unanchored}' counted from the top or from the bottom? {which}")
        if c.other:
            if last is None or last[0].id != obj.id:
                raise Ungroundable(instruction, f"'the other one' of what? {which}")
            candidates = [p for p in candidates if p != last[1]]
        elif (c.pronoun or self._bare_noun(c)) and not named and last is not None and last[0].id == obj.id \
                and last[1] is not None:
            candidates = [last[1]]  # "it", or "the drawer" right after "the bottom drawer"
        candidates = [p for p in candidates if (obj.id, p) not in excluded]
        if c.state is not None:
            if state is None or obj.id not in state:
                raise Ungroundable(instruction, f"the parts' state is not given to this reasoner; {which}")
            frac = state[obj.id]
            candidates = [p for p in candidates if p in frac and (
                frac[p] >= OPEN_FROM if c.state == "open" else frac[p] <= CLOSED_TO)]
            if not candidates:
                raise Ungroundable(instruction, f"no part it can mean is {c.state}; {which}")
        if len(candidates) != 1:
            left = ", ".join(candidates) or "none"
            raise Ungroundable(instruction, f"which part of the {obj.id}: {left}?")
        return candidates[0]

    @staticmethod
    def _bare_noun(c: Clause) -> bool:
        """The clause names its part by nothing but the object's noun ("shut the drawer"); "a drawer"
        is not the one just named."""
        return not (c.ordinal or c.state or c.unanchored or c.relative or c.other) and not any(
            has_phrase(c.text, w) for w in ("a", "an", "any", "another", "one of"))

    @staticmethod
    def _question(scene: list[SceneObject]) -> str:
        parts = [f"{o.id}: {', '.join(o.parts)}" for o in scene if not o.is_item]
        return f"; which part ({'; '.join(parts)})?" if parts else ""
