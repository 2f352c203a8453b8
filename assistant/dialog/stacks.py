"""Questions about stacks as wholes: "how many towers are there?", "what's on top of the stack of two?".

A stack is a free-standing object (on the table, in no container, itself no container) with
at least one object on it, and the objects resting on each other above it, bottom first (the
support relation of the perceived layout, as "what is on the green block?" uses it). A
question's stack phrase (assistant/language/stack_phrase.py) picks stacks by size ("of
three"), side ("the left tower", in the robot's frame) or height ("the tallest stack"). In
other forms a stack stands where its bottom object stands ("between the tower of three and
the tower of two"), so its slot is fixed to that object before the form's answerer runs.
"""
from __future__ import annotations

from dataclasses import dataclass

from perception.records import PerceivedObject
from assistant.language.stack_phrase import StackPhrase

_SIDE_KEYS = {"left": (0, 1), "right": (0, -1), "front": (1, 1), "back": (1, -1)}   # (axis, sign): smallest first
_NUMBER_WORDS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six"}


@dataclass(frozen=True)
class Stack:
    """Objects resting on each other, bottom first."""

    members: tuple[PerceivedObject, ...]

    @property
    def base(self) -> PerceivedObject:
        return self.members[0]

    @property
    def top(self) -> PerceivedObject:
        return self.members[-1]

    @property
    def size(self) -> int:
        return len(self.members)


def find_stacks(layout) -> list[Stack]:
    """Every stack of the layout (a ``naming.Layout``), left to right."""
    from skills.rules import is_container

    out = []
    for obj in layout.objects:
        if not layout.loose(obj) or is_container(obj):
            continue
        chain = [obj]
        while True:
            up = [o for o in layout.on_it(chain[-1]) if all(o.segment != c.segment for c in chain)]
            if not up:
                break
            chain.append(up[0])
        if len(chain) >= 2:
            out.append(Stack(tuple(chain)))
    return sorted(out, key=lambda s: float(s.base.centroid[0]))


def select(stacks: list[Stack], phrase: StackPhrase) -> list[Stack]:
    """The stacks ``phrase`` fits: of its size; with a side or height word, the one most that way
    (a plural keeps all of its size: "the towers of two")."""
    fit = [s for s in stacks if phrase.size is None or s.size == phrase.size]
    if not fit or phrase.side is None or phrase.plural:
        return fit
    if phrase.side in _SIDE_KEYS:
        axis, sign = _SIDE_KEYS[phrase.side]
        return [min(fit, key=lambda s: sign * float(s.base.centroid[axis]))]
    if phrase.side in ("tall", "short"):
        sign = -1 if phrase.side == "tall" else 1
        return [min(fit, key=lambda s: sign * float(s.top.height))]
    return fit


def said(phrase: StackPhrase, n: int | None = None) -> str:
    """"stack of three" / "stacks" for replies."""
    word = "stack" if (n == 1 if n is not None else not phrase.plural) else "stacks"
    return f"{word} of {_NUMBER_WORDS.get(phrase.size, str(phrase.size))}" if phrase.size else word
