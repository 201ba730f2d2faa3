"""The task reasoner's English, loaded from ``lexicon.yaml``: synonyms of the suite's nouns, verbs
by what they ask for, the words that join, negate or qualify clauses.

Text and lexicon phrases go through the same normalisation: lower case, contractions and
possessives undone, "2nd" read as "second" (the lexicon's ``ordinals``), every word lemmatised
(``simplemma``, whose English data ships in its wheel) except the few in ``keep``, and a misspelt
word put right (``rapidfuzz``) only when one known word is a clear best match. Phrases then match as
whole words, so "opened the drawers" meets "open" and "drawer".
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import simplemma
import yaml
from rapidfuzz import fuzz, process
from rapidfuzz.distance import OSA as Transpositions

LEXICON = Path(__file__).with_name("lexicon.yaml")

#: how close a misspelt word must be to one known word to be read as it (rapidfuzz's ratio, 0–100),
#: and how much nearer than the second-best: below either, the word stays as written
SPELLING_SCORE, SPELLING_MARGIN, SPELLING_MIN_LEN = 80.0, 5.0, 5
#: a shorter word is read as a known one only when two neighbouring letters are swapped, or (from this
#: length) when it is the known word with one inner letter left out; a substituted letter is too often
#: another word ("cake" is one letter from "bake")
SHORT_DROP_MIN_LEN = 3

#: English words that are neither vocabulary nor worth correcting; nor can one be what a clause acts on
FUNCTION_WORDS = frozenset(
    "i you me my your it its this that these those the a an of in into inside on onto to from with by at for and or "
    "but then be is are was were been do does did have has had can could would will should may might must shall "
    "which who whom whose what where when while there here one other same both all every each any some no not "
    "so as than up down out off over under back away again also very really please kindly thanks just now toward "
    "towards through across along around behind beside between near next outside upon within without we us right "
    "too well either whatever whichever part"
    .split())


def _contractions(text: str) -> str:
    text = text.lower().replace("\u2019", "'").replace("\u2018", "'")
    text = re.sub(r"\bcan't\b", "can not", text)
    text = re.sub(r"\bwon't\b", "will not", text)
    text = re.sub(r"n't\b", " not", text)
    text = re.sub(r"\b(it|that|this|there|here|what|which|who|he|she)'s\b", r"\1 is", text)  # "it's open" states
    # "the door's open, …" states too, where the state ends the clause ("the cabinet's open drawer" does not)
    text = re.sub(r"'s (open|closed|shut|ajar)\b(?=\s*(?:[,;.!?:]|\s[-\u2013\u2014]|$))", r" is \1", text)
    # a sentence's end and a dash part clauses as a comma does: "The laptop is open - shut it."
    text = re.sub(r"[.!?:\s]+$", "", text)
    text = re.sub(r"(?:[.!?:]+|\s[-\u2013\u2014]+)(?=\s|$)", " , ", text)
    text = re.sub(r"'(s|re|ve|ll|d|m)\b", " ", text)  # possessives and the rest: "the cabinet's drawer"
    text = re.sub(r"(\d+)(?:st|nd|rd|th)\b", r"#\1", text)  # "2nd" → "#2", made a word below
    return re.sub(r"[^a-z0-9#,; ]+", " ", text).replace(",", " , ").replace(";", " , ")


@dataclass(frozen=True)
class Lexicon:
    categories: dict[str, tuple[str, ...]]
    parts: dict[str, tuple[str, ...]]
    items: dict[str, tuple[str, ...]]
    verbs: dict[str, tuple[str, ...]]
    negations: tuple[str, ...]
    exclusions: tuple[str, ...]
    purposes: tuple[str, ...]
    sequence: tuple[str, ...]
    reversed: tuple[str, ...]
    fillers: tuple[str, ...]
    states: dict[str, tuple[str, ...]]
    keep: frozenset[str]
    ordinals: dict[str, int]  # "second" → 2
    variants: dict[str, str]  # a spelling or a form read as the suite's word: "gray" → "grey", "bigger" → "big"

    @property
    def numbered(self) -> dict[int, str]:
        return {i: w for w, i in self.ordinals.items()}

    def words(self, text: str) -> list[str]:
        """``text`` as lemmatised words (the misspelling pass is ``RuleReasoner``'s, which knows the scene)."""
        out = []
        for w in _contractions(text).split():
            w = self.variants.get(w, w)
            if w.startswith("#") and w[1:].isdigit():
                w = self.numbered.get(int(w[1:]), w)
            elif w not in self.keep and w not in self.ordinals and w != ",":
                w = simplemma.lemmatize(w, lang="en")
            out.append(w)
        return out

    def phrase(self, text: str) -> str:
        return " ".join(self.words(text))


def _phrases(lex_words, values) -> tuple[str, ...]:
    bad = [v for v in values if not isinstance(v, str)]
    if bad:  # YAML reads a bare off, on, yes or no as a boolean: quote it
        raise ValueError(f"{LEXICON.name}: {bad!r} must be quoted strings")
    return tuple(sorted({lex_words(v) for v in values}, key=lambda p: (-len(p), p)))


@lru_cache(maxsize=4)
def load_lexicon(path: Path = LEXICON) -> Lexicon:
    """The lexicon at ``path``, its phrases normalised as instructions are; cached per path.

    Raises:
        ValueError: naming the file and the key that is missing or of the wrong kind.
    """
    doc = yaml.safe_load(Path(path).read_text())
    need = {"categories": dict, "parts": dict, "items": dict, "verbs": dict, "states": dict, "negations": list,
            "exclusions": list, "purposes": list, "sequence": list, "reversed": list, "fillers": list, "keep": list,
            "ordinals": dict, "variants": dict}
    for key, kind in need.items():
        if not isinstance(doc.get(key), kind):
            raise ValueError(f"{path}: {key!r} must be a {kind.__name__}")
    ordinals = {str(w): int(i) for w, i in doc["ordinals"].items()}
    variants = {str(w): str(v) for w, v in doc["variants"].items()}
    raw = Lexicon({}, {}, {}, {}, (), (), (), (), (), (), {}, frozenset(doc["keep"]), ordinals, variants)
    ph = raw.phrase
    return Lexicon(
        categories={k: _phrases(ph, v) for k, v in doc["categories"].items()},
        parts={k: _phrases(ph, v) for k, v in doc["parts"].items()},
        items={k: _phrases(ph, v) for k, v in doc["items"].items()},
        verbs={k: _phrases(ph, v) for k, v in doc["verbs"].items()},
        negations=_phrases(ph, doc["negations"]), exclusions=_phrases(ph, doc["exclusions"]),
        purposes=_phrases(ph, doc["purposes"]), sequence=_phrases(ph, doc["sequence"]),
        reversed=_phrases(ph, doc["reversed"]), fillers=_phrases(ph, doc["fillers"]),
        states={k: _phrases(ph, v) for k, v in doc["states"].items()},
        keep=raw.keep, ordinals=ordinals, variants=variants)


def has_phrase(text: str, phrase: str) -> bool:
    """Whether normalised ``text`` (padded with spaces) holds ``phrase`` as whole words."""
    return f" {phrase} " in text


def mentions(text: str, phrases: tuple[str, ...]) -> str | None:
    """The longest of ``phrases`` found in ``text`` (word-bounded), or None."""
    hits = [p for p in phrases if has_phrase(text, p)]
    return max(hits, key=len) if hits else None


def near_a_known_word(word: str, known: frozenset[str]) -> bool:
    """Whether ``word`` is close enough to some known word to be a misspelling of it (``SPELLING_SCORE``),
    even where no one word is a clear best match ("drawr": "drawer" or "draw")."""
    best = process.extractOne(word, sorted(known), scorer=fuzz.ratio)
    return best is not None and best[1] >= SPELLING_SCORE


def correct_spelling(words: list[str], known: frozenset[str]) -> list[str]:
    """Each word that is not ``known`` (nor a common English word) replaced by the one known word it
    is clearly a misspelling of (``SPELLING_*``); any other word is left as written."""
    choices = sorted(known)
    out = []
    for w in words:
        if w in known or w in FUNCTION_WORDS or not w.isalpha():
            out.append(w)
            continue
        if len(w) < SPELLING_MIN_LEN:  # too short to score: two neighbouring letters swapped, or one left out
            letters = sorted(w)
            words = known - FUNCTION_WORDS  # a letter left out or doubled is of what a clause names, never "could"
            fits = {k for k in known
                    if len(k) == len(w) and sorted(k) == letters and Transpositions.distance(w, k) == 1}
            if not fits and len(w) >= SHORT_DROP_MIN_LEN:  # "aple": an inner letter left out ("lose" is no "close")
                fits = {k for k in words if len(k) == len(w) + 1 and k[0] == w[0]
                        and any(k[:i] + k[i + 1:] == w for i in range(1, len(k) - 1))}
            if not fits:  # "lidd": a letter typed twice
                fits = {w[:i] + w[i + 1:] for i in range(1, len(w)) if w[i] == w[i - 1]} & words
            out.append(fits.pop() if len(fits) == 1 else w)
            continue
        best = process.extract(w, choices, scorer=fuzz.ratio, limit=2)
        clear = best and best[0][1] >= SPELLING_SCORE and (len(best) < 2 or best[0][1] - best[1][1] >= SPELLING_MARGIN)
        out.append(best[0][0] if clear else w)
    return out
