"""Turning parsed references into perceived objects: grounding, anaphora, plurals, clarification."""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from assistant.grounding.describe import clarification_question, resolve_answer
from assistant.grounding.ground import Grounding, describe_node, ground_chain, ground_plural
from assistant.language.command import Reference
from perception.records import PerceivedObject, Percept
from robot.catalogue import NAMES
from robot.config import Config
from assistant.grounding.errors import GroundingError
from skills.geometry import stacked_on

ANAPHORA_RADIUS = 0.08   # m: "it" is the perceived object nearest where we last put something
POOR_FIT = 0.4           # a description word covering its object's labels below this fits it poorly


@dataclass
class Resolved:
    """The objects a reference picked out, or a question / refusal to say instead."""

    objects: list[PerceivedObject] = field(default_factory=list)
    question: str | None = None          # ambiguous: ask this, keep ``candidates``
    candidates: list[PerceivedObject] = field(default_factory=list)
    refusal: str | None = None           # nothing fits: say this
    grounding: Grounding | None = None
    label: str | None = None             # how the user named it ("the rightmost green block")

    @property
    def ok(self) -> bool:
        return bool(self.objects) and self.question is None and self.refusal is None


def head_words(ref: Reference) -> str:
    """'red block' for the target node of a reference (for questions and replies)."""
    if ref.chain is None:
        return "one"
    return describe_node(ref.chain.target_node)


def said_label(ref: Reference) -> str | None:
    """'the rightmost green block': the user's own words for a singular reference's target."""
    if ref.chain is None:
        return None
    return "the " + describe_node(ref.chain.target_node, with_group=not ref.plural)


def covered(obj: PerceivedObject, percept: Percept) -> bool:
    """Something rests on ``obj`` (the same test PickUp uses to find a stack's top)."""
    return any(stacked_on(o, obj) for o in percept.objects if o.segment != obj.segment)


class Resolver:
    """Grounds references in the current percept with the configured solver."""

    def __init__(self, config: Config, lexicon) -> None:
        self.config = config
        self.lexicon = lexicon

    def resolve(self, ref: Reference | None, percept: Percept, last_place: np.ndarray | None,
                exclude: set[int] = frozenset(), graspable: bool = False, previous: int | None = None) -> Resolved:
        """``graspable``: the reference is to be picked up, so of equally likely candidates only
        those with nothing resting on them count ("the red object" on a tower of two red blocks
        is its top one). ``previous``: the segment meant before ("the other block" is not it).
        No reference at all (a bare verb) is a refusal asking for the object."""
        if ref is None:
            return Resolved(refusal="Which object do you mean? Please name it.")
        if ref.anaphora or ref.chain is None:
            return self._anaphora(percept, last_place)
        if ref.plural:
            try:
                objs = ground_plural(ref, percept, self.lexicon, self.config, previous=previous)
            except GroundingError as e:
                return Resolved(refusal=str(e))
            objs = [o for o in objs if o.segment not in exclude]
            return (Resolved(objects=objs, label=said_label(ref)) if objs
                    else Resolved(refusal=f"I see no {head_words(ref)}s."))
        candidates = [o for o in percept.objects if o.segment not in exclude] if exclude else None
        g = ground_chain(ref.chain, percept, self.lexicon, self.config, candidates=candidates,
                         previous=previous, definite=ref.definite)
        if g.target is None:
            return Resolved(refusal=g.reason or f"I can't tell which {head_words(ref)} you mean.", grounding=g)
        if g.ambiguous:
            cands = g.ambiguous_candidates(self.config.grounding.ambiguity_ratio)
            objs = [o for c in cands for o in percept.objects if o.segment == c.segment]
            if graspable and len(objs) > 1:
                free = [o for o in objs if not covered(o, percept)]
                if len(free) == 1:
                    return Resolved(objects=free, grounding=g, label=said_label(ref))
                objs = free or objs
            if len(objs) > 1:
                q = clarification_question(head_words(ref), objs, percept, self.config)
                return Resolved(question=q, candidates=objs, grounding=g)
        word = misfit(ref, g.target, self.lexicon, kinds=("name",))
        if word is not None and set(self.lexicon.label_weights("name", word)) <= set(NAMES):
            # the best of what is there is no block: say so, don't take it (a taught name that fits
            # weakly is asked about instead: assistant/dialog/also_name.py)
            return Resolved(refusal=f"I see no {word}; the closest is {name_of(g.target)}.", grounding=g)
        return Resolved(objects=[g.target], grounding=g, label=said_label(ref))

    def answer(self, ref: Reference, candidates: list[PerceivedObject], percept: Percept) -> Resolved:
        """A follow-up ("the one on the left") chooses among the candidates asked about."""
        try:
            g = resolve_answer(ref, candidates, percept, self.lexicon, self.config)
        except GroundingError as e:
            return Resolved(refusal=str(e), candidates=candidates)
        if g.target is None:
            return Resolved(refusal=g.reason or "I still can't tell which one you mean.", candidates=candidates)
        if g.ambiguous:
            q = clarification_question(head_words(ref) if ref.chain and ref.chain.target_node.name else "one",
                                       candidates, percept, self.config)
            return Resolved(question=q, candidates=candidates, grounding=g)
        return Resolved(objects=[g.target], grounding=g)

    @staticmethod
    def _anaphora(percept: Percept, last_place: np.ndarray | None) -> Resolved:
        """'it' = what we put down last: the perceived object standing where we put it, the
        highest one there (what we put on a stack is its top)."""
        if last_place is None:
            return Resolved(refusal="I don't know what 'it' refers to yet; please name the object.")
        best, cost = None, float("inf")
        for o in percept.objects:
            d = float(np.linalg.norm(o.centroid[:2] - last_place[:2]))
            if d < ANAPHORA_RADIUS:
                c = d - 10.0 * o.height          # the top of a stack wins over the object below
                if c < cost:
                    best, cost = o, c
        if best is None:
            return Resolved(refusal="I can't see the object I moved last any more; please name it.")
        return Resolved(objects=[best])


def misfit(ref: Reference | None, obj: PerceivedObject, lexicon,
           kinds: tuple[str, ...] = ("color", "name")) -> str | None:
    """The word of ``ref``'s own description (its colour or name) that ``obj`` is believed not to
    be, or None. A word fits poorly when it covers the object's labels below ``POOR_FIT`` and the
    object's likeliest label is one it does not cover (>= 0.5): grounding takes a neighbour
    colour as a last resort ("the brown block" -> the orange one), but a question about the
    brown block, when the only candidate is orange, presupposes what is not there."""
    if ref is None or ref.chain is None or ref.plural:
        return None
    from assistant.grounding.likelihood import attribute_likelihood, node_words

    node = ref.chain.target_node
    for kind in kinds:
        words = node_words(node, kind)
        probs = obj.labels.get(kind) or {}
        if not words or not probs or not all(set(lexicon.label_weights(kind, w)) & set(probs) for w in words):
            continue            # a word none of whose labels this object was read for: nothing to judge
        fit = float(attribute_likelihood([obj], kind, words, lexicon)[0])
        best = max(probs, key=probs.get)
        covers = max((lexicon.label_weights(kind, w).get(best, 0.0) for w in words), default=0.0)
        if fit < POOR_FIT and covers < 0.5:
            return words[0]
    return None


def means_held(resolver: Resolver, ref: Reference, held: PerceivedObject | None, percept: Percept) -> bool:
    """Does ``ref`` pick out the held object (as last seen) among it and what is in view?"""
    if held is None:
        return False
    ghost = replace(held, segment=1 + max((o.segment for o in percept.objects), default=0))
    with_held = Percept([ghost] + list(percept.objects), percept.timing_ms, percept.plane)
    r = resolver.resolve(ref, with_held, None)
    return any(o is ghost for o in r.objects + r.candidates)


def name_of(obj: PerceivedObject, said: dict[int, str] | None = None) -> str:
    """How to call an object in a reply: the user's words for it this turn if any, else 'the red
    block' from the perceived top labels (what the robot believes it is)."""
    if said and obj.segment in said:
        return said[obj.segment]
    words = []
    for kind in ("color", "name"):
        probs = obj.labels.get(kind) or {}
        if probs:
            words.append(max(probs.items(), key=lambda kv: kv[1])[0])
    return "the " + " ".join(words) if words else f"object {obj.segment + 1}"
