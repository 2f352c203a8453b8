"""Clarification: tell ambiguous candidates apart in words, and resolve the person's answer.

``describe_candidates`` gives each candidate a short phrase that singles it out *among the
candidates* ("the one on the left", "the one at the back", "the biggest one"), using group
relations restricted to the candidate set, then a colour, material or name only it has
("the blue one"), then "the one in the middle" / "the second one from the left", so the dialog can ask "Which red block: the one on
the left or the one on the right?". The phrases are ones the parser reads back as group
relations, so ``resolve_answer`` can ground the reply ("the left one", "the one on the right")
with the target restricted to the same candidates and its superlatives taken among them.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from assistant.grounding.ground import Candidate, Grounding, ground_chain
from assistant.grounding.likelihood import LabelWeights
from perception.records import PerceivedObject, Percept
from perception.relations import ObjectMetrics, improved_group
from robot.config import Config
from assistant.grounding.errors import GroundingError

PHRASES = {"leftmost": "the one on the left", "rightmost": "the one on the right",
           "foremost": "the one in front", "backmost": "the one at the back",
           "largest": "the biggest one", "smallest": "the smallest one",
           "highest": "the tallest one", "lowest": "the shortest one"}
CLEAR = 0.8                 # a phrase singles a candidate out when its score is above this ...
RIVAL = 0.2                 # ... and every other candidate's is below this
ATTRIBUTE_CONFIDENCE = 0.6  # a perceived top label this sure may name a candidate ("the blue one")


def _objects(candidates: Sequence[PerceivedObject | Candidate], percept: Percept) -> list[PerceivedObject]:
    out = []
    for c in candidates:
        if isinstance(c, PerceivedObject):
            out.append(c)
            continue
        match = next((o for o in percept.objects if o.segment == c.segment), None)
        if match is None:
            raise GroundingError(f"candidate segment {c.segment} is not in the current view")
        out.append(match)
    return out


def describe_candidates(candidates: Sequence[PerceivedObject | Candidate], percept: Percept,
                        config: Config | None = None) -> list[str]:
    """One distinguishing phrase per candidate (same order), all different."""
    objs = _objects(candidates, percept)
    if len(objs) <= 1:
        return ["that one"] * len(objs)
    from perception.settings import RelationsConfig
    cfg = config.perception.relations if config is not None else RelationsConfig()
    metrics = ObjectMetrics.of(objs)
    scores = {g: improved_group(g, metrics, cfg, None) for g in PHRASES}
    spread_x, spread_y = np.ptp(metrics.x), np.ptp(metrics.y)
    order = list(PHRASES)
    if spread_y > spread_x:                   # ask along the axis they are spread over first
        order = ["foremost", "backmost", "leftmost", "rightmost"] + order[4:]
    phrases: list[str | None] = [None] * len(objs)
    for g in order:
        s = scores[g]
        best = int(np.argmax(s))
        if phrases[best] is None and s[best] >= CLEAR and np.all(np.delete(s, best) < RIVAL):
            phrases[best] = PHRASES[g]
    _by_attributes(objs, phrases)
    missing = [i for i, p in enumerate(phrases) if p is None]
    if len(missing) == 1 and len(objs) >= 3:
        phrases[missing[0]] = "the one in the middle"
    elif missing:
        axis = metrics.x if spread_x >= spread_y else metrics.y
        rank = np.argsort(np.argsort(axis))
        side = "from the left" if spread_x >= spread_y else "from the front"
        for i in missing:
            phrases[i] = f"the {_ordinal(int(rank[i]) + 1)} one {side}"
    return [str(p) for p in phrases]


def _by_attributes(objs: list[PerceivedObject], phrases: list[str | None]) -> None:
    """Fill unnamed candidates with a colour / material / name no other candidate shares.

    Uses the perceived top label when it is confident (p >= ATTRIBUTE_CONFIDENCE), e.g.
    "the blue one", "the metal one", "the cup".
    """
    for kind, form in (("color", "the {} one"), ("material", "the {} one"), ("name", "the {}")):
        tops = []
        for o in objs:
            dist = o.labels.get(kind, {})
            label, p = max(dist.items(), key=lambda kv: kv[1]) if dist else (None, 0.0)
            tops.append(label if p >= ATTRIBUTE_CONFIDENCE else None)
        for i, label in enumerate(tops):
            if phrases[i] is None and label is not None and tops.count(label) == 1:
                phrases[i] = form.format(label)


def _ordinal(k: int) -> str:
    return {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth"}.get(k, f"{k}th")


def clarification_question(head: str, candidates: Sequence[PerceivedObject | Candidate], percept: Percept,
                           config: Config | None = None) -> str:
    """"Which red block: the one on the left or the one on the right?"."""
    phrases = describe_candidates(candidates, percept, config)
    listed = ", ".join(phrases[:-1]) + " or " + phrases[-1] if len(phrases) > 1 else phrases[0]
    return f"Which {head}: {listed}?"


def resolve_answer(answer_reference, candidates: Sequence[PerceivedObject | Candidate], percept: Percept,
                   lexicon: LabelWeights, config: Config) -> Grounding:
    """Ground a follow-up ("the one on the left", "the blue one") among the candidates only.

    Superlatives in the answer are taken among the candidates (Alg. 2 restricted to them).
    """
    chain = getattr(answer_reference, "chain", answer_reference)
    if chain is None:
        raise GroundingError("I still don't know which one you mean; please describe it.")
    return ground_chain(chain, percept, lexicon, config, candidates=_objects(candidates, percept))
