"""Answers to questions that name a stack as a whole (see stacks.py): counted, asked about, or a landmark."""
from __future__ import annotations

from assistant.dialog.answer_context import Answer, AnswerContext, names
from assistant.dialog.stacks import Stack, find_stacks, said, select
from assistant.language.questions import Question


def answer_stacks(q: Question, ctx: AnswerContext) -> Answer | None:
    """The answer when ``q`` counts stacks, asks whether there is one, or asks what is on top of
    one; otherwise None, with each stack slot fixed to the stack's bottom object in ``ctx`` (or an
    Answer asking which stack / saying there is none)."""
    stacks = find_stacks(ctx.layout)
    x = q.stacks.get("x")
    if x is not None and q.form in ("count", "exists"):
        found = select(stacks, x)
        n = len(found)
        if q.form == "exists":
            return Answer(q.form, f"Yes, I see {n} {said(x, n)}." if n else f"No, I see no {said(x, 2)}.",
                          objects=[s.base for s in found], yes=bool(n), count=n)
        return Answer(q.form, f"I see {n} {said(x, n)}." if n else f"I see no {said(x, 2)}.",
                      objects=[s.base for s in found], count=n)
    chosen: dict[str, Stack] = {}
    for slot, phrase in q.stacks.items():
        if slot in ctx.fixed:
            match = [s for s in stacks if any(m.segment == ctx.fixed[slot].segment for m in s.members)]
            if match:
                chosen[slot] = match[0]
            continue
        found = select(stacks, phrase)
        if not found:
            return Answer(q.form, f"I don't see a {said(phrase, 1)}.", refused=True)
        if len(found) > 1:
            from assistant.grounding.describe import clarification_question
            bases = [s.base for s in found]
            asked = clarification_question("stack", bases, ctx.percept, ctx.resolver.config)
            return Answer(q.form, asked, question=asked, candidates=bases, asked_slot=slot)
        chosen[slot] = found[0]
        ctx.fixed[slot] = found[0].base
    y = chosen.get("y")
    if y is not None and q.form == "on_top":
        return Answer(q.form, f"On top of the {said(q.stacks['y'], 1)} is {ctx.name(y.top)}.",
                      objects=[y.top], about=y.base, count=1)
    if y is not None and q.form == "count":
        pool = {o.segment for o in ctx.many(q.x)}
        inside = [m for m in y.members if m.segment in pool]
        return Answer(q.form, f"The {said(q.stacks['y'], 1)} has {len(inside)}: {names(ctx, inside)}.",
                      objects=inside, about=y.base, count=len(inside))
    return None
