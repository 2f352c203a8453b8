"""Answers to questions about the world, from the current perception only (nothing moves).

One answerer per question form (the ``ANSWERERS`` registry, keyed like the lexicon's
``questions`` section). Each returns an ``Answer``: the sentence to say plus what it claims in
typed form (the objects it names, yes/no, a count, an attribute value, the object it is
about), so a benchmark can score it without reading the sentence.
"""
from __future__ import annotations

from dataclasses import replace
from typing import Callable

import numpy as np

from assistant.dialog.answer_context import Answer, AnswerContext, capitalised, names, with_article
from assistant.dialog.naming import hedge, short_name, top
from assistant.dialog.resolve import head_words, means_held
from assistant.language.questions import Question
from perception.records import PerceivedObject, Percept
from perception.relations import binary_predicate, bounding_volume
from perception.spatial import between as between_tensor

__all__ = ["ANSWERERS", "Answer", "AnswerContext", "answer_question", "attribute_kind"]

ATTRIBUTE_WORDS = {"colour": "color", "color": "color", "shape": "shape", "made": "material", "material": "material",
                   "size": "size", "big": "size", "kind": "name", "type": "name", "sort": "name", "called": "name"}
_BINARY = ("left", "right", "in_front_of", "behind")
NEXT_TO = 0.10         # m: an edge gap up to this is "next to" (else the nearest object is)



def _related(ctx: AnswerContext, relation: str, land: PerceivedObject, pool: list[PerceivedObject]) -> list[PerceivedObject]:
    """The objects of ``pool`` that stand ``relation`` of ``land`` (nearest first)."""
    lay, j = ctx.layout, ctx.layout.index[land.segment]
    if relation == "in":
        values = lay.inside[:, j]
    elif relation == "on":
        values = lay.on[:, j]
    elif relation == "under":
        values = lay.on[j, :]
    elif relation in ("near", "nearest"):     # within NEXT_TO, else (and for "nearest") the nearest one
        objs = lay.objects
        free = np.array([lay.loose(o) for o in objs], float)
        gap = np.maximum(0.0, np.linalg.norm(lay.xy - lay.xy[j], axis=1) - _radius(objs) - _radius([land])[0])
        gap = np.where((free > 0) & (np.arange(len(objs)) != j), gap, np.inf)
        nearest = float(gap.min(initial=np.inf))
        values = (np.isfinite(gap) & (gap <= (nearest if relation == "nearest" else max(NEXT_TO, nearest + 0.005)))).astype(float)
    elif relation in _BINARY:
        crisp = binary_predicate(lay.metrics, lay.config)[relation]
        values = crisp[:, j].astype(float) * np.array([lay.loose(o) for o in lay.objects])
    else:
        values = np.zeros(len(lay.objects))
    keep = {o.segment for o in pool}
    d = np.linalg.norm(lay.xy - lay.xy[j], axis=1)
    order = np.argsort(d)
    return [lay.objects[i] for i in order if values[i] > 0.5 and i != j and lay.objects[i].segment in keep]


def _radius(objs) -> np.ndarray:
    return np.array([float(o.width) / 2 for o in objs])


# ------------------------------------------------------------------ the answerers, one per form
def holding(q: Question, ctx: AnswerContext) -> Answer:
    """"What are you holding?" / "are you holding anything?" (yes = holding something) / "is your
    hand empty?" (yes = holding nothing: the question asks the opposite)."""
    empty = "empty" in q.words
    if ctx.held is None:
        return Answer(q.form, "Yes, my hand is empty." if empty else "Nothing; my hand is empty.", yes=empty)
    name = ctx.held_name or f"the {short_name(ctx.held)}"
    return Answer(q.form, f"{'No, ' if empty else ''}I'm holding {name}.", objects=[ctx.held], yes=not empty,
                  about=ctx.held)


def holding_check(q: Question, ctx: AnswerContext) -> Answer:
    if ctx.held is None:
        return Answer(q.form, "No, my hand is empty.", yes=False)
    yes = means_held(ctx.resolver, q.x, ctx.held, ctx.percept)
    name = ctx.held_name or f"the {short_name(ctx.held)}"
    return Answer(q.form, f"Yes, I'm holding {name}." if yes else f"No, I'm holding {name}.", yes=yes,
                  objects=[ctx.held])


def see(q: Question, ctx: AnswerContext) -> Answer:
    objs = list(ctx.percept.objects)
    if not objs:
        return Answer(q.form, "I don't see anything on the table.", objects=[], count=0)
    return Answer(q.form, f"I see {len(objs)} object{'s' if len(objs) != 1 else ''}: {names(ctx, objs)}.",
                  objects=objs, count=len(objs))


def count(q: Question, ctx: AnswerContext) -> Answer:
    pool = ctx.many(q.x)
    where = ""
    if q.y is not None:
        land = ctx.one("y", q.y)
        if isinstance(land, Answer):
            return replace(land, form=q.form)
        pool = _related(ctx, q.relation or "in", land, [o for o in pool if o.segment != land.segment])
        where = f" {_phrase(q.relation or 'in')} {ctx.name(land)}"
    what = head_words(q.x) if q.x is not None else "object"
    n = len(pool)
    plural = what if n == 1 else _plural(what)
    return Answer(q.form, f"I see {n} {plural}{where}." if n else f"I see no {_plural(what)}{where}.",
                  objects=pool, count=n)


def contents(q: Question, ctx: AnswerContext) -> Answer:
    box = ctx.one("y", q.y)
    if isinstance(box, Answer):
        return replace(box, form=q.form)
    inside = ctx.layout.contents(box)
    on = ctx.layout.on_it(box)
    name = ctx.name(box)
    if inside:
        return Answer(q.form, f"In {name} I see {names(ctx, inside, box)}.", objects=inside, about=box,
                      count=len(inside))
    if on:
        return Answer(q.form, f"Nothing is in {name}; on it is {names(ctx, on)}.", objects=[], about=box, count=0)
    return Answer(q.form, f"{capitalised(name)} is empty." if _container(box) else
                  f"Nothing; {name} is not a container.", objects=[], about=box, count=0)


def exists_in(q: Question, ctx: AnswerContext) -> Answer:
    box = ctx.one("y", q.y)
    if isinstance(box, Answer):
        return replace(box, form=q.form)
    on_words = {"on", "top", "clear", "free"} & q.words
    found = ctx.layout.on_it(box) if on_words else ctx.layout.contents(box)
    negate = bool({"empty", "clear", "free"} & q.words)
    rel = "on" if on_words else "in"
    yes = bool(found) != negate
    name = ctx.name(box)
    said = (f"there is {names(ctx, found, box)} {rel} {name}" if found else f"there is nothing {rel} {name}")
    return Answer(q.form, f"{'Yes' if yes else 'No'}, {said}.", objects=found, yes=yes, about=box, count=len(found))


def exists(q: Question, ctx: AnswerContext) -> Answer:
    found = ctx.many(q.x)
    what = head_words(q.x) if q.x is not None else "object"
    if not found:
        return Answer(q.form, f"No, I don't see {with_article(what)}.", yes=False, count=0)
    return Answer(q.form, f"Yes: {names(ctx, found)}.", objects=found, yes=True, count=len(found))


def on_top(q: Question, ctx: AnswerContext) -> Answer:
    base = ctx.one("y", q.y)
    if isinstance(base, Answer):
        return replace(base, form=q.form)
    found = ctx.layout.on_it(base) or ctx.layout.contents(base)
    name = ctx.name(base)
    if not found:
        return Answer(q.form, f"Nothing is on {name}.", objects=[], about=base, count=0)
    return Answer(q.form, f"On {name} is {names(ctx, found)}.", objects=found, about=base, count=len(found))


def under(q: Question, ctx: AnswerContext) -> Answer:
    obj = ctx.one("y", q.y)
    if isinstance(obj, Answer):
        return replace(obj, form=q.form)
    below = ctx.layout.support_of(obj) or ctx.layout.container_of(obj)
    name = ctx.name(obj)
    if below is None:
        return Answer(q.form, f"Nothing; {name} stands on the table.", objects=[], about=obj)
    return Answer(q.form, f"{capitalised(name)} is on {ctx.name(below)}.", objects=[below], about=below)


def relation(q: Question, ctx: AnswerContext) -> Answer:
    if q.relation == "between" and q.y is not None and (q.y.plural or (q.y.count or 0) == 2):
        pair = ctx.many(replace(q.y, count=None))   # "what's between the two boxes?": there are two
        if len(pair) != 2:
            return Answer(q.form, f"I see {len(pair)} {_plural(head_words(q.y))}, so I can't tell which two "
                                  "you mean.", refused=True, count=len(pair))
        return _between(q, ctx, pair[0], pair[1])
    land = ctx.one("y", q.y)
    if isinstance(land, Answer):
        return replace(land, form=q.form)
    found = _related(ctx, q.relation or "near", land, list(ctx.percept.objects))
    phrase = f"{_phrase(q.relation or 'near')} {ctx.name(land)}"
    if not found:
        return Answer(q.form, f"I see nothing {phrase}.", objects=[], about=land, count=0)
    return Answer(q.form, f"{capitalised(phrase)} I see {names(ctx, found)}.", objects=found, about=land, count=len(found))


def which_container(q: Question, ctx: AnswerContext) -> Answer:
    obj = ctx.one("x", q.x)
    if isinstance(obj, Answer):
        return replace(obj, form=q.form)
    box = ctx.layout.container_of(obj)
    name = ctx.name(obj, box)
    if box is None:
        spot, _ = ctx.layout.where(obj)
        return Answer(q.form, f"{capitalised(name)} is not in anything; it is {spot}.", objects=[], about=None)
    return Answer(q.form, f"{capitalised(ctx.name(obj, box))} is in {ctx.name(box)}.", objects=[box], about=box)


def where(q: Question, ctx: AnswerContext) -> Answer:
    if q.x is not None and q.x.plural:
        objs = ctx.many(q.x)
        if not objs:
            return Answer(q.form, f"I don't see any {_plural(head_words(q.x))}.", refused=True)
        parts = [f"{ctx.name(o)} is {ctx.layout.where(o)[0]}" for o in objs]
        return Answer(q.form, capitalised("; ".join(parts)) + ".", objects=objs, about=objs[0])
    obj = ctx.one("x", q.x)
    if isinstance(obj, Answer):
        return replace(obj, form=q.form)
    spot, land = ctx.layout.where(obj)
    return Answer(q.form, f"{capitalised(ctx.name(obj))} is {spot}.", objects=[obj], about=obj)


def attribute(q: Question, ctx: AnswerContext) -> Answer:
    kind = attribute_kind(q.wording)
    obj = ctx.one("x", q.x)
    if isinstance(obj, Answer):
        return replace(obj, form=q.form)
    name = ctx.name(obj)
    if kind == "size":
        value = _size_word(obj, ctx.percept)
        return Answer(q.form, f"{capitalised(name)} is {value} (about {obj.width * 100:.0f} cm across, "
                              f"{obj.height * 100:.0f} cm high).", value=value, about=obj)
    label, p = top(obj, kind)
    if label is None:
        return Answer(q.form, f"I can't tell the {kind} of {name}.", about=obj)
    sure = "" if p >= 0.6 else "probably "
    if kind == "name":
        return Answer(q.form, f"It is {sure}{with_article(label)}{'' if sure else hedge(obj)}.", value=label, about=obj)
    word = {"color": "", "shape": "", "material": "made of "}[kind]
    return Answer(q.form, f"{capitalised(name)} is {sure}{word}{label}.", value=label, about=obj)


_MEASURES = {"bigger": ("bulk", 1), "smaller": ("bulk", -1), "taller": ("height", 1), "shorter": ("height", -1),
             "wider": ("width", 1), "narrower": ("width", -1), "closer_speaker": ("y", 1),
             "farther_speaker": ("y", -1), "closer_robot": ("reach", -1), "farther_robot": ("reach", 1),
             "leftward": ("x", -1), "rightward": ("x", 1)}
_SAID = {"bigger": "bigger", "smaller": "smaller", "taller": "taller", "shorter": "shorter", "wider": "wider",
         "narrower": "narrower", "closer_speaker": "closer to you", "farther_speaker": "farther from you",
         "closer_robot": "closer to me", "farther_robot": "farther from me", "leftward": "more to the left",
         "rightward": "more to the right"}


def compare(q: Question, ctx: AnswerContext) -> Answer:
    a, b = ctx.one("x", q.x), ctx.one("y", q.y)
    for side in (a, b):
        if isinstance(side, Answer):
            return replace(side, form=q.form)
    cmp = q.comparative or "bigger"
    metric, sign = _MEASURES[cmp]
    va, vb = (sign * (own_height(ctx.layout, o) if metric == "height" else _measure(o, metric)) for o in (a, b))
    yes = va > vb
    winner = a if yes else b
    na, nb = ctx.name(a), ctx.name(b)
    if q.wording.startswith(("which", "what")):
        return Answer(q.form, f"{capitalised(ctx.name(winner))} is {_SAID[cmp]}.", about=winner, objects=[winner])
    return Answer(q.form, f"{'Yes' if yes else 'No'}, {na} is {'' if yes else 'not '}{_SAID[cmp]} than {nb}.",
                  yes=yes, about=winner)


def check(q: Question, ctx: AnswerContext) -> Answer:
    """"Is the cup in the box?" / "does the bowl have a mug in it?" (an indefinite: any of them)."""
    b = ctx.one("y", q.y)
    if isinstance(b, Answer):
        return replace(b, form=q.form)
    rel = q.relation or ("on" if "on" in q.words else "in" if {"contain", "in"} & q.words else "near")
    if q.x is not None and not q.x.definite:
        found = _related(ctx, rel, b, ctx.many(q.x))
        said = (f"Yes, {names(ctx, found)} {'is' if len(found) == 1 else 'are'} {_phrase(rel)} {ctx.name(b)}."
                if found else f"No, I see no {head_words(q.x)} {_phrase(rel)} {ctx.name(b)}.")
        return Answer(q.form, said, yes=bool(found), objects=found, about=b)
    a = ctx.one("x", q.x)
    if isinstance(a, Answer):
        return replace(a, form=q.form)
    yes = any(o.segment == a.segment for o in _related(ctx, rel, b, [a]))
    phrase = _phrase(rel)
    return Answer(q.form, f"{'Yes' if yes else 'No'}, {ctx.name(a)} is {'' if yes else 'not '}{phrase} "
                          f"{ctx.name(b)}.", yes=yes, about=a)


def same(q: Question, ctx: AnswerContext) -> Answer:
    """"Does the red block have the same colour as the blue block?" (top perceived labels)."""
    a, b = ctx.one("x", q.x), ctx.one("y", q.y)
    for side in (a, b):
        if isinstance(side, Answer):
            return replace(side, form=q.form)
    kind = q.attribute or "color"
    la, lb = top(a, kind)[0], top(b, kind)[0]
    yes = la is not None and la == lb
    word = {"color": "colour", "name": "kind"}.get(kind, kind)
    if kind == "name":
        said = f"Yes, both are {_plural(str(la))}." if yes else f"No: one is {with_article(str(la))}, the other {with_article(str(lb))}."
    else:
        said = f"Yes, both are {la}." if yes else f"No: {ctx.name(a)} is {la} and {ctx.name(b)} is {lb}."
    return Answer(q.form, said, yes=yes, value=word)


def between(q: Question, ctx: AnswerContext) -> Answer:
    """"What is between the banana and the bottle?" (the three-place relation of perception.spatial)."""
    a, b = ctx.one("y", q.y), ctx.one("x", q.x)
    for side in (a, b):
        if isinstance(side, Answer):
            return replace(side, form=q.form)
    return _between(q, ctx, a, b)


def _between(q: Question, ctx: AnswerContext, a: PerceivedObject, b: PerceivedObject) -> Answer:
    lay = ctx.layout
    t = between_tensor(lay.metrics, lay.geometry)
    ia, ib = lay.index[a.segment], lay.index[b.segment]
    found = [o for i, o in enumerate(lay.objects) if i not in (ia, ib) and t[i, ia, ib] > 0.5 and lay.loose(o)]
    pair = f"{ctx.name(a)} and {ctx.name(b)}"
    if not found:
        return Answer(q.form, f"I see nothing between {pair}.", objects=[], yes=False, count=0)
    return Answer(q.form, f"Between {pair} I see {names(ctx, found)}.", objects=found, yes=True, count=len(found))


def abilities(q: Question, ctx: AnswerContext) -> Answer:
    return Answer("abilities", ctx.abilities() if ctx.abilities else "I can pick things up and put them down.",
                  value="abilities")


ANSWERERS: dict[str, Callable[[Question, AnswerContext], Answer]] = {
    "holding": holding, "holding_check": holding_check, "see": see, "count": count, "contents": contents,
    "exists_in": exists_in, "exists": exists, "on_top": on_top, "under": under, "relation": relation,
    "which_container": which_container, "where": where, "attribute": attribute, "compare": compare,
    "check": check, "same": same, "between": between, "abilities": abilities}


def answer_question(q: Question, ctx: AnswerContext) -> Answer:
    """The answer to ``q`` in ``ctx`` (a form without an answerer is a LookupError: a lexicon bug)."""
    try:
        fn = ANSWERERS[q.form]
    except KeyError:
        raise LookupError(f"question form '{q.form}' in the lexicon has no answerer in ANSWERERS") from None
    out = None
    if q.stacks:                                 # "the tower of three": the stack as a whole
        from assistant.dialog.stack_answers import answer_stacks
        out = answer_stacks(q, ctx)
    out = out or fn(q, ctx)
    out.form = q.form
    return out


# ------------------------------------------------------------------ helpers
def attribute_kind(wording: str) -> str:
    """Which attribute a wording asks: its most specific attribute word ("what kind of shape"
    asks the shape, not the kind), "name" when it has none ("what is the white thing?")."""
    kinds = [ATTRIBUTE_WORDS[w] for w in wording.split() if w in ATTRIBUTE_WORDS]
    return next((k for k in kinds if k != "name"), "name")


def _container(obj: PerceivedObject) -> bool:
    from skills.rules import is_container
    return is_container(obj)


def _phrase(relation: str) -> str:
    return {"left": "to the left of", "right": "to the right of", "in_front_of": "in front of", "behind": "behind",
            "near": "next to", "nearest": "nearest to", "between": "between", "on": "on", "in": "in", "under": "under"}.get(relation, relation)


def _plural(words: str) -> str:
    from assistant.language.lexicon import plural
    head, _, last = words.rpartition(" ")
    return (head + " " + plural(last)).strip() if last and not last.endswith("s") else words


def own_height(layout, obj: PerceivedObject) -> float:
    """How tall the object itself is: its top above the table, less the top of what it stands on
    ("is the top block taller than the cup?" compares the blocks' own heights, not the tower's)."""
    under = layout.support_of(obj)
    return float(obj.height) - (float(under.height) if under is not None else 0.0)


def _measure(obj: PerceivedObject, metric: str) -> float:
    if metric == "bulk":
        return bounding_volume(obj)
    if metric == "reach":
        return float(np.linalg.norm(np.asarray(obj.centroid, float)[:2]))
    if metric in ("x", "y"):
        return float(np.asarray(obj.centroid, float)[0 if metric == "x" else 1])
    return float(getattr(obj, metric))


def _size_word(obj: PerceivedObject, percept: Percept) -> str:
    """"big" / "small" against the others of its name (else all objects): above or below their median."""
    name = short_name(obj).split()[-1]
    alike = [o for o in percept.objects if short_name(o).split()[-1] == name] if name != "object" else []
    pool = alike if len(alike) >= 2 else list(percept.objects)
    vols = [bounding_volume(o) for o in pool]
    return "big" if bounding_volume(obj) >= float(np.median(vols)) else "small"
