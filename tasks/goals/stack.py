"""Stack goals: every quantified object in one tower, with a size order if the teaching showed one.

Taught on three blocks, replayed on any number: the tower is a role (its base), not a list of
the taught objects. Replay keeps the tallest correct partial tower, grows it nearest-first and
(if an order was taught) sorts by perceived volume.
"""
from __future__ import annotations

from tasks.settings import TasksConfig
from tasks.definition import TaskDefinition
from tasks.facts import Location, WorldFacts
from tasks.goals.base import (Binding, Evidence, GoalCheck, GoalKind, Inference, Targets, binding_of,
                              xy_distance)


def towers(facts: WorldFacts, keys: list[str]) -> list[list[str]]:
    """Chains of ``keys`` objects resting on each other, bottom first (longest first)."""
    members = set(keys)
    out = []
    for k in keys:
        if facts.support(k) in members:
            continue
        chain, seen = [k], {k}
        while True:
            up = [a for a in facts.above(chain[-1]) if a in members and a not in seen]
            if not up:
                break
            chain.append(up[0])
            seen.add(up[0])
        out.append(chain)
    return sorted(out, key=lambda c: (-len(c), facts.get(c[0]).position[0]))


def size_order(sizes: list[float], step: float) -> str | None:
    """'largest_bottom' if every level shrinks by ``step`` (relative), 'smallest_bottom' if it grows."""
    if len(sizes) < 3:
        return None
    pairs = list(zip(sizes, sizes[1:]))
    if all(b <= a * (1 - step) for a, b in pairs):
        return "largest_bottom"
    if all(b >= a * (1 + step) for a, b in pairs):
        return "smallest_bottom"
    return None


class StackGoal(GoalKind):
    name = "stack"

    def infer(self, evidence: Evidence, settings: TasksConfig) -> Inference | None:
        onto = [s for s in evidence.steps if s.relation == "on" and s.destination is not None
                and evidence.objects.matches(s.destination, settings.member_probability)]
        if not onto:
            return None
        final = evidence.final
        q = evidence.quantified(settings.member_probability)
        chains = towers(final, q)
        if not chains or len(chains[0]) < 2:
            return Inference(None, f"I could not see a tower of {evidence.objects.noun()} at the end; "
                                   "please teach me again.")
        tower = chains[0]
        if len(onto) == len(tower) - 1:      # sizes as seen free-standing, before each was stacked
            sizes = [onto[0].destination.volume] + [st.moved.volume for st in onto if st.moved is not None]
        else:
            sizes = [final.get(k).volume for k in tower]
        order = size_order(sizes, settings.size_step)
        task = TaskDefinition(word=evidence.word, goal="stack", objects=evidence.objects, relation="on",
                              named_criterion=evidence.criterion, order=order, taught_objects=len(tower))
        sentence = f"I see. To {evidence.word} {evidence.objects.noun()}: {self.describe(task)}"
        if len(tower) < len(q):
            sentence += f" (I'll stack all of them, not only the {len(tower)} you showed me.)"
        return Inference(task, sentence)

    def sequence(self, task: TaskDefinition, facts: WorldFacts, objs: list[str],
                 keep: tuple[Binding, ...], settings: TasksConfig) -> list[str]:
        """The tower bottom to top."""
        if task.order is not None:
            big_first = task.order == "largest_bottom"
            return sorted(objs, key=lambda k: (-facts.get(k).volume if big_first else facts.get(k).volume,
                                               facts.get(k).position[0]))
        chains = towers(facts, objs)
        chosen = None
        for b in keep:
            base = b.find(facts, settings.keep_within) if b.role == "base" else None
            chosen = next((c for c in chains if c[0] == base), None) if base else None
            if chosen:
                break
        if chosen is None:
            longest = [c for c in chains if len(c) == len(chains[0])]

            def spread(c: list[str]) -> float:
                return sum(xy_distance(facts.get(c[0]), facts.get(k)) for k in objs)

            chosen = min(longest, key=lambda c: (spread(c), facts.get(c[0]).position[0]))
        rest = sorted((k for k in objs if k not in chosen),
                      key=lambda k: (xy_distance(facts.get(k), facts.get(chosen[0])), facts.get(k).position[0]))
        return list(chosen) + rest

    def targets(self, task: TaskDefinition, facts: WorldFacts, criterion: str | None,
                keep: tuple[Binding, ...], settings: TasksConfig, container: str | None = None) -> Targets:
        objs = [k for k, o in facts.objects.items() if task.objects.matches(o, settings.member_probability)]
        if len(objs) < 2:
            return Targets.refuse(f"I can't {task.word} {task.objects.noun()}: I need at least two "
                                  f"and I see {len(objs)}.")
        seq = self.sequence(task, facts, objs, keep, settings)
        placements = {seq[0]: Location("ground")}
        placements.update({k: Location("on", below) for below, k in zip(seq, seq[1:])})
        return Targets(placements, f"I'll stack the {len(seq)} {task.objects.bare()} on "
                                   f"{facts.get(seq[0]).describe()}.",
                       (binding_of("base", facts.get(seq[0])),), {k: i for i, k in enumerate(seq)})

    def verify(self, task: TaskDefinition, facts: WorldFacts, criterion: str | None,
               settings: TasksConfig) -> GoalCheck:
        noun = task.objects.noun()
        objs = [k for k, o in facts.objects.items() if task.objects.matches(o, settings.member_probability)]
        chains = towers(facts, objs)
        problems = []
        if len(objs) < 2:
            problems.append(f"I see {len(objs)} {task.objects.bare()}")
        elif len(chains) != 1:
            problems.append(f"{noun} form {len(chains)} piles, not one tower")
        elif task.order is not None:
            sizes = [facts.get(k).volume for k in chains[0]]
            bad = [i for i, (a, b) in enumerate(zip(sizes, sizes[1:]))
                   if (b > a if task.order == "largest_bottom" else b < a)]
            if bad:
                problems.append(f"level {bad[0] + 2} is {'larger' if task.order == 'largest_bottom' else 'smaller'}"
                                " than the one below it")
        if problems:
            return GoalCheck(False, f"{noun.capitalize()} are not stacked: " + "; ".join(problems) + ".",
                             tuple(problems))
        return GoalCheck(True, f"{noun.capitalize()} are stacked in one tower of {len(objs)}.")

    def describe(self, task: TaskDefinition) -> str:
        order = {"largest_bottom": ", the largest at the bottom",
                 "smallest_bottom": ", the smallest at the bottom"}.get(task.order or "", "")
        return f"Stack all {task.objects.noun()} into one tower{order}."
