"""An instruction's words → clauses in the order they are to be done, each with what it says beyond
its nouns: whether it is what not to do, the state or the place in a stack it names a part by
(counted, above or below a part, between two), a pronoun for something named before, a purpose it
gives, and whether it only states how something is.

This is the part of the rule reasoner that knows English word order; which object and part a clause
means is grounded in the scene by ``reasoner.RuleReasoner``. Patterns run over the normalised words
(``lexicon.Lexicon.words``), so "is" reads "be" and "drawers" reads "drawer".

Written by hand: the suite's language is small and closed, and no parser library ships an English
model inside its wheel that would ground "the second drawer from the bottom" better than these
patterns do; the lexicon, the lemmas, the ordinals and the spelling come from data and libraries.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from artibench.agent.lexicon import FUNCTION_WORDS, Lexicon

#: words after "to" that make it a preposition ("to the drawer"), not the start of a purpose
_NOT_A_VERB = frozenset("the a an it its this that them my your their our his her one where last".split())
_PRONOUN = re.compile(r" (?:it|them|that one|this one|the same one|the same|that part|this part) ")
#: "the drawer below the top one", "the one above it": (which way, the part it is placed against)
_RELATIVE_PLACE = re.compile(r" (?:just |directly |right |immediately )?"
                             r"(?P<rel>below|under|beneath|underneath|above|over) "
                             r"(?P<ref>it|that one|this one|the (?:[a-z]+ ){1,3}?(?:one|drawer|part)) ")
#: "the drawer between the top and the bottom one": read before "and" splits the clause
_BETWEEN = re.compile(r" (?:in )?between (?P<a>(?:the )?[a-z]+(?: one| drawer| part)?) and "
                      r"(?P<b>(?:the )?[a-z]+(?: one| drawer| part)?) ")
_BETWEEN_MARK = re.compile(r" between#(?P<k>\d+) ")
#: "that drawer", "this door": the one named before, by its noun
_DEMONSTRATIVE = re.compile(r" (?:that|this) (?P<w>[a-z]+) ")
_OTHER = re.compile(r" (?:the )?other(?: one)? ")
_ONE = re.compile(r" (?:the )?(?P<mod>[a-z]+) one ")
_STILL = r"(?:still |currently |now |already |right now |at the moment )?"
_RELATIVE = re.compile(r"^ (?:which|that|who) (?:be|is|are) ")
#: "leave the middle drawer alone", "leave the top drawer shut", "keep the lid closed": what not to touch
_LEAVE = re.compile(r"^ (?:just )?(?:leave .* (?:alone|be|as it be|as be|where it be|as it stand|untouched)"
                    r"|(?:leave|keep) .* (?:open|opened|closed|shut|ajar)) $")


@dataclass
class Clause:
    """One clause: ``text`` is its normalised words (padded with spaces) with what was read out of
    it removed, so that grounding sees only nouns, modifiers and verbs."""

    text: str
    negated: bool = False
    state: str | None = None  # "open" | "closed": "the drawer that is open"
    ordinal: tuple[int, str] | None = None  # (n, "top" | "bottom"): the n-th part counted from there
    unanchored: str | None = None  # an ordinal with nothing to count from ("the second drawer")
    pronoun: bool = False  # "it", "that one": what the clause before named
    other: bool = False  # "the other one": the part of the same object not named before
    purpose: str | None = None  # the purpose cut off the clause ("to warm it up")
    described: bool = False  # it only says what state something is in ("it's open"): no motion of its own
    #: (+1 below | -1 above, the words of the part it is placed against, "" for "it")
    relative: tuple[int, str] | None = None
    between: tuple[str, str] | None = None  # the words of the two parts it lies between
    notes: list[str] = field(default_factory=list)


def _alternation(phrases) -> str:
    return "|".join(re.escape(p) for p in sorted(set(phrases), key=len, reverse=True))


class ClauseReader:
    """Reads clauses with one lexicon (see the module docstring); patterns compiled once."""

    def __init__(self, lex: Lexicon):
        self.lex = lex
        states = {s: _alternation(v) for s, v in lex.states.items()}
        # (state, pattern, whether the clause only states it: "the fridge is open")
        self._state = [
            (s, re.compile(rf" (?:that|which|who) (?:be )?{_STILL}(?:{alt}) "), False) for s, alt in states.items()] + [
            (s, re.compile(rf" (?:whichever|whatever) (?P<noun>(?:[a-z]+ ){{0,3}}?)(?:be )?{_STILL}(?:{alt}) "), False)
            for s, alt in states.items()] + [
            (s, re.compile(rf" the (?:{_STILL})?(?:{alt}) (?=[a-z])"), False) for s, alt in states.items()] + [
            (s, re.compile(rf" (?:be|be left) {_STILL}(?:{alt}) $"), True) for s, alt in states.items()]
        ords = _alternation(lex.ordinals)
        self._ordinals = [
            (re.compile(rf" (?:the )?(?P<n>{ords}) (?P<noun>(?:[a-z]+ ){{0,5}}?)(?:from|count from|counting from) "
                        r"(?:the )?(?P<a>top|bottom|above|below|up|down|left|right) "), None),
            (re.compile(rf" (?:the )?(?P<n>{ords}) (?P<a>highest|lowest|topmost|bottommost|lowermost|uppermost|"
                        r"top|bottom) "), None),
            # "the third drawer down" counts down from the top, "the second drawer up" up from the bottom
            (re.compile(rf" (?:the )?(?P<n>{ords}) (?P<noun>(?:[a-z]+ ){{1,2}}?)(?P<counted>down|up) "), None),
            (re.compile(r" (?:the )?(?:second to last|second last|last but one|penultimate|next to last) "),
             (2, "bottom")),
            (re.compile(r" (?:the )?(?:very )?last "), (1, "bottom")),
        ]
        self._unanchored = re.compile(rf" (?:the )?(?P<n>{ords}) ")
        self._fillers = re.compile(rf" (?:{_alternation(lex.fillers)}) ")
        self._negation = re.compile(rf" (?:{_alternation(lex.negations)}) ")
        seps = [(p, "excl") for p in lex.exclusions] + [(p, "rev") for p in lex.reversed] + [
            (p, "seq") for p in lex.sequence] + [(",", "seq")]
        self._kind = dict(seps)
        # the space after a separator is looked at, not taken, so that two in a row (", after that,") both split
        self._sep = re.compile(rf" ({_alternation(p for p, _ in seps)})(?= )")
        self._purpose = re.compile(rf" (?:{_alternation(p for p in lex.purposes if p != 'to')}) | to (?P<w>[a-z]+) ")

    def read(self, words: list[str]) -> list[Clause]:
        """The clauses of an instruction's words, in the order they are to be done (empty ones dropped)."""
        text = self.strip_fillers(" " + " ".join(words) + " ")
        betweens: list[tuple[str, str]] = []
        while (m := _BETWEEN.search(text)) is not None:
            betweens.append((m.group("a"), m.group("b")))
            text = f"{text[:m.start()]} between#{len(betweens) - 1} {text[m.end():]}"
        pieces, kind, pos = [], "seq", 0
        for m in self._sep.finditer(text):
            pieces.append((kind, text[pos:m.start()]))
            kind, pos = self._kind[m.group(1)], m.end()
        pieces.append((kind, text[pos:]))
        merged: list[tuple[str, str]] = []
        for kind, piece in pieces:  # ", which is closed" describes the clause before; it is not one of its own
            if merged and kind == "seq" and _RELATIVE.match(piece):
                merged[-1] = (merged[-1][0], f"{merged[-1][1]} {piece}")
            else:
                merged.append((kind, piece))
        # "before you open the box, close the drawer": the clause after the comma comes first
        leading_before = text.split()[:1] == ["before"]
        ordered: list[Clause] = []
        for kind, piece in merged:
            body = " ".join(piece.split())
            if body.startswith("first "):  # "first open the drawer, then …" (ordinals say "the first")
                body = body[len("first "):]
            if not body:
                continue
            clause = self._clause(f" {body} ", negated=kind == "excl")
            if kind == "rev" and ordered:  # "close the drawer after opening the box": the box first
                ordered.insert(len(ordered) - 1, clause)
            else:
                ordered.append(clause)
        for c in ordered:
            if m := _BETWEEN_MARK.search(c.text):
                c.between, c.text = betweens[int(m.group("k"))], c.text[:m.start()] + " " + c.text[m.end():]
        # "the one above the middle one and the one below it": below which of the two?
        for before, c in zip(ordered, ordered[1:], strict=False):
            if c.relative and not c.relative[1] and before.relative:
                c.relative = (c.relative[0], "?")
        if leading_before and len(ordered) >= 2:
            ordered[0], ordered[1] = ordered[1], ordered[0]
        return ordered

    def _clause(self, text: str, negated: bool) -> Clause:
        c = Clause(text)
        c.negated = negated or bool(_LEAVE.match(text))
        for state, pattern, stated in self._state:  # before the negation: "not closed" is a state
            if m := pattern.search(c.text):
                c.state, c.described = state, stated
                keep = f" {m.group('noun')}" if "noun" in pattern.groupindex else " the "
                c.text = c.text[:m.start()] + keep + " " + c.text[m.end():]
                break
        if m := self._purpose.search(c.text):  # before the negation: "… so it does not get lost"
            if m.group("w") is None or m.group("w") not in _NOT_A_VERB:
                c.purpose, c.text = c.text[m.start():].strip(), c.text[:m.start()] + " "
        if self._negation.search(c.text):
            c.negated = True
        if m := _RELATIVE_PLACE.search(c.text):
            ref = m.group("ref")
            c.relative = (1 if m.group("rel") in ("below", "under", "beneath", "underneath") else -1,
                          "" if ref in ("it", "that one", "this one") else ref)
            c.text = c.text[:m.start()] + " " + c.text[m.end():]
        for pattern, fixed in self._ordinals:
            if m := pattern.search(c.text):
                if fixed is not None:
                    c.ordinal = fixed
                else:
                    n = self.lex.ordinals[m.group("n")]
                    counted = m.groupdict().get("counted")
                    anchor = m.group("a") if counted is None else ("top" if counted == "down" else "bottom")
                    if anchor in ("left", "right"):
                        c.notes.append(f"counting from the {anchor}")
                    anchor = "top" if anchor in ("top", "above", "up", "highest", "topmost", "uppermost") else (
                        "bottom" if anchor in ("bottom", "below", "down", "lowest", "bottommost", "lowermost")
                        else anchor)
                    c.ordinal = (n, anchor)
                noun = m.groupdict().get("noun") or ""
                c.text = c.text[:m.start()] + f" the {noun} " + c.text[m.end():]
                break
        else:
            if m := self._unanchored.search(c.text):
                c.unanchored = m.group("n")
                c.text = c.text[:m.start()] + " the " + c.text[m.end():]
        c.other = bool(_OTHER.search(c.text))
        c.pronoun = not c.other and self.refers_back(c.text)
        c.text = " " + " ".join(c.text.split()) + " "
        return c

    @staticmethod
    def refers_back(text: str) -> bool:
        """Whether ``text`` (padded) refers to what was named before: "it", "that one", "that drawer"
        (a demonstrative before a word that is not a function word: "this away" is none)."""
        m = _DEMONSTRATIVE.search(text)
        return bool(_PRONOUN.search(text)) or (m is not None and m.group("w") not in FUNCTION_WORDS | {"be"})

    def strip_fillers(self, text: str) -> str:
        """``text`` (padded with spaces) without the words that carry nothing ("please", "all the way")."""
        while (m := self._fillers.search(text)) is not None:
            text = text[:m.start()] + " " + text[m.end():]
        return text

    def one_modifier(self, text: str) -> str | None:
        """The word before "one" ("the top one" → "top"), if any."""
        m = _ONE.search(text)
        return m.group("mod") if m and m.group("mod") not in ("the", "a", "that", "this", "other", "same") else None
