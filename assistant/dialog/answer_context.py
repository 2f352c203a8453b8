"""What an answer is and what it is answered from: ``Answer`` (the sentence and its typed claims)
and ``AnswerContext`` (the percept, the resolver, the held object, a which-one already answered).

Split from answers.py (the answerers) so that modules answering a family of questions
(stack_answers.py) can build on them without importing the registry.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable

import numpy as np

from assistant.dialog.naming import Layout, listing
from assistant.dialog.resolve import Resolver, head_words, misfit
from assistant.grounding.errors import GroundingError
from assistant.grounding.ground import ground_plural
from assistant.language.command import Reference
from perception.records import PerceivedObject, Percept


@dataclass
class Answer:
    """What the robot says to a question, and what it claims (for scoring and the browser view)."""

    form: str
    sentence: str
    objects: list[PerceivedObject] = field(default_factory=list)   # the objects the answer names
    about: PerceivedObject | None = None    # where / which box / the winner of a comparison
    yes: bool | None = None
    count: int | None = None
    value: str | None = None                # an attribute word ("red", "block", "big")
    refused: bool = False                   # the question is about something not seen
    question: str | None = None             # asked back (which one?)
    asked_slot: str | None = None           # "x" / "y": the question's description asked back about
    candidates: list[PerceivedObject] = field(default_factory=list)


@dataclass
class AnswerContext:
    percept: Percept
    resolver: Resolver
    held: PerceivedObject | None = None
    held_name: str | None = None
    last_place: np.ndarray | None = None
    previous: int | None = None
    fixed: dict[str, PerceivedObject] = field(default_factory=dict)   # a which-one already answered
    abilities: Callable[[], str] | None = None
    _layout: Layout | None = None

    @property
    def layout(self) -> Layout:
        if self._layout is None:
            self._layout = Layout(self.percept, self.resolver.config.perception.relations)
        return self._layout

    def one(self, slot: str, ref: Reference | None) -> PerceivedObject | Answer:
        """The single object ``ref`` means, or an Answer asking which / saying it is not there."""
        if slot in self.fixed:
            return self.fixed[slot]
        r = self.resolver.resolve(ref, self.percept, self.last_place, previous=self.previous)
        if r.question:
            return Answer("", r.question, question=r.question, candidates=r.candidates, asked_slot=slot)
        if not r.ok:
            return Answer("", r.refusal or f"I don't see {with_article(head_words(ref))}.", refused=True)
        if misfit(ref, r.objects[0], self.resolver.lexicon) is not None:
            return Answer("", f"I don't see {with_article(head_words(ref))}; the nearest I see is {self.name(r.objects[0])}.",
                          refused=True)
        return r.objects[0]

    def many(self, ref: Reference | None, exclude: set[int] = frozenset()) -> list[PerceivedObject]:
        """Every object ``ref`` fits ("red blocks", "anything", "a cup on the box"); [] if none."""
        if ref is None:
            return [o for o in self.percept.objects if o.segment not in exclude]
        as_set = replace(ref, plural=True, count=ref.count if (ref.count or 0) > 1 else None, definite=False)
        try:
            objs = ground_plural(as_set, self.percept, self.resolver.lexicon, self.resolver.config,
                                 previous=self.previous)
        except GroundingError:
            return []
        return [o for o in objs if o.segment not in exclude]

    def name(self, obj: PerceivedObject, known_box: PerceivedObject | None = None) -> str:
        return self.layout.refer(obj, known_box=known_box)


def with_article(words: str) -> str:
    return ("an " if words[:1] in "aeiou" else "a ") + words


def names(ctx: AnswerContext, objs: list[PerceivedObject], known_box: PerceivedObject | None = None) -> str:
    return listing([ctx.name(o, known_box) for o in objs])


def capitalised(s: str) -> str:
    return s[:1].upper() + s[1:]
