"""Collect goals ("put away"): every quantified object into one container.

The taught container is a role, not an identity: at replay it is the container the caller
names, else the one that looks like the taught one, else the only one, else the one that
needs the least travel.
"""
from __future__ import annotations

from tasks.settings import TasksConfig
from tasks.definition import ContainerRef, TaskDefinition
from tasks.facts import Location, WorldFacts
from tasks.goals.base import (Binding, Evidence, GoalCheck, GoalKind, Inference, Targets, binding_of,
                              bound_containers, xy_distance)
from tasks.goals.partition import overfull


class CollectGoal(GoalKind):
    name = "collect"

    def infer(self, evidence: Evidence, settings: TasksConfig) -> Inference | None:
        if "in" not in evidence.relations_used():
            return None
        final = evidence.final
        homes = evidence.contents(settings)
        if len(homes) != 1:
            return None
        ((home, placed_labels),) = homes.items()
        placed = len(placed_labels)
        task = TaskDefinition(word=evidence.word, goal="collect", objects=evidence.objects, relation="in",
                              named_criterion=evidence.criterion,
                              container=ContainerRef.of(evidence.container_views(settings).get(home, final.get(home))),
                              taught_objects=placed)
        return Inference(task, f"I see. To {evidence.word} {evidence.objects.noun()}: {self.describe(task)}")

    def choose(self, task: TaskDefinition, facts: WorldFacts, objs: list[str], boxes: list[str],
               keep: tuple[Binding, ...], settings: TasksConfig, container: str | None) -> str:
        """Bind the container role in this frame."""
        if container in boxes:
            return container
        for b in keep:
            found = b.find(facts, settings.keep_within) if b.role == "container" else None
            if found in boxes:
                return found
        ref = task.container or ContainerRef()
        for candidates in ([c for c in boxes if ref.matches(facts.get(c))],
                           [c for c in boxes if ContainerRef(ref.name).matches(facts.get(c))]):
            if len(candidates) == 1:
                return candidates[0]
        pool = [c for c in boxes if ContainerRef(ref.name).matches(facts.get(c))] or boxes

        def travel(c: str) -> tuple[int, int, float]:
            moves = [k for k in objs if facts.location(k) != Location("in", c)]
            return (overfull(facts, c, objs), len(moves), sum(xy_distance(facts.get(k), facts.get(c)) for k in moves))

        return min(pool, key=lambda c: (travel(c), facts.get(c).position[0]))

    def targets(self, task: TaskDefinition, facts: WorldFacts, criterion: str | None,
                keep: tuple[Binding, ...], settings: TasksConfig, container: str | None = None) -> Targets:
        noun = task.objects.noun()
        facts, boxes = bound_containers(facts, keep, settings)
        objs = [k for k, o in facts.objects.items()
                if k not in boxes and task.objects.matches(o, settings.member_probability)]
        if not objs:
            return Targets.refuse(f"I see no {task.objects.bare()} to {task.word}.")
        if not boxes:
            return Targets.refuse(f"I can't {task.word} {noun}: I see no container to put them in.")
        home = self.choose(task, facts, objs, boxes, keep, settings, container)
        rank = {k: i for i, k in enumerate(sorted(objs, key=lambda k: xy_distance(facts.get(k), facts.get(home))))}
        return Targets({k: Location("in", home) for k in objs},
                       f"I'll put {noun} in {facts.get(home).describe()}.",
                       (binding_of("container", facts.get(home)),), rank, facts=facts)

    def verify(self, task: TaskDefinition, facts: WorldFacts, criterion: str | None,
               settings: TasksConfig) -> GoalCheck:
        noun = task.objects.noun()
        objs = [k for k, o in facts.objects.items() if task.objects.matches(o, settings.member_probability)]
        if not objs:
            return GoalCheck(False, f"I see no {task.objects.bare()}.", ("no quantified objects",))
        problems = [f"{facts.get(k).describe()} at x={facts.get(k).position[0]:.2f} m is not in a container"
                    for k in objs if facts.location(k).kind != "in"]
        homes = sorted({facts.location(k).target for k in objs if facts.location(k).kind == "in"})
        if len(homes) > 1:
            problems.append(f"{noun} are spread over " + " and ".join(facts.get(c).describe() for c in homes))
        if problems:
            return GoalCheck(False, f"{noun.capitalize()} are not all in one container: "
                             + "; ".join(problems) + ".", tuple(problems))
        return GoalCheck(True, f"{noun.capitalize()} are all in {facts.get(homes[0]).describe()}.")

    def describe(self, task: TaskDefinition) -> str:
        shown = f" (I was shown {task.container.describe()})" if task.container else ""
        return f"Put all {task.objects.noun()} into one container{shown}."
