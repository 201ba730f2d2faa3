"""Parts named by their place in a stack against other parts: "the drawer below the top one", "the
one above it", "the drawer between the top and the bottom one". A stack is a ``SceneObject``'s
``order`` (its parts from the top); anything that does not name exactly one part of it is refused.
"""

from __future__ import annotations

from artibench.agent.lexicon import mentions
from artibench.agent.reasoner import SceneObject, Ungroundable


def part_placed(instruction: str, relative: tuple[int, str], obj: SceneObject, last, named: dict[str, str],
                which: str) -> str:
    """The part just below (``relative`` +1) or above (-1) the one its words name, or the last part
    acted on for "it" (words ""); "?" marks an "it" that could mean either of two parts."""
    step, ref = relative
    if not obj.order:
        raise Ungroundable(instruction, f"the {obj.id}'s parts are not stacked; {which}")
    if ref == "?":  # "it" after a clause that was itself placed against a part
        refs = set()
    elif ref:
        refs = {pid for pid, words in obj.parts.items() if mentions(f" {ref} ", words)}
    else:
        refs = {last[1]} if last is not None and last[0].id == obj.id else set()
    if len(refs) != 1 or (against := refs.pop()) not in obj.order:
        raise Ungroundable(instruction, f"above or below which part? {which}")
    at = obj.order.index(against) + step
    side = "below" if step > 0 else "above"
    if not 0 <= at < len(obj.order):
        raise Ungroundable(instruction, f"nothing is {side} the {against} part; {which}")
    if named and obj.order[at] not in named:
        raise Ungroundable(instruction, f"'{next(iter(named.values()))}' is not {side} the {against} part; {which}")
    return obj.order[at]


def part_between(instruction: str, ends: tuple[str, str], obj: SceneObject, named: dict[str, str],
                 which: str) -> str:
    """The one part of the stack between the two parts ``ends`` name."""
    at = []
    for end in ends:
        hits = [pid for pid, words in obj.parts.items() if mentions(f" {end} ", words)]
        if len(hits) != 1 or hits[0] not in obj.order:
            raise Ungroundable(instruction, f"between which parts? {which}")
        at.append(obj.order.index(hits[0]))
    if abs(at[0] - at[1]) != 2 or (named and obj.order[sum(at) // 2] not in named):
        raise Ungroundable(instruction, f"no one part lies between those two; {which}")
    return obj.order[sum(at) // 2]
