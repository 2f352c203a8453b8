"""Partition goals ("sort"): objects that share an attribute value share a container.

Inference picks the attribute whose values are constant inside each destination container and
differ across containers (scored with a one-to-one value/container matching, so one misread
label costs one object, not the rule). Replay assigns value groups to containers: the taught
mapping where the same value and container reappear, the rest by minimal travel
(``scipy.optimize.linear_sum_assignment``).
"""
from __future__ import annotations

from collections import Counter, defaultdict
from itertools import combinations

import numpy as np
from scipy.optimize import linear_sum_assignment

from tasks.settings import TasksConfig
from tasks.definition import GROUPING_KINDS, ContainerRef, MappingEntry, TaskDefinition, plural
from tasks.facts import Location, WorldFacts
from tasks.goals.base import (Binding, Evidence, GoalCheck, GoalKind, Inference, Targets, binding_of,
                              bound_containers, criterion_attribute, xy_distance)
from tasks.sizes import NO_SPLIT, SIZE_KIND, width_range

MOVE_COST = 1.0         # per pick-and-place, in metres of travel: fewer moves first, then less travel
OVERFULL_COST = 10.0    # per object beyond a container's rough capacity (worse than any move count)


def overfull(facts: WorldFacts, container: str, keys: list[str]) -> int:
    """How many of ``keys`` would not fit side by side in ``container`` (0 if they all do)."""
    if not keys:
        return 0
    width = max(facts.get(k).width for k in keys)
    return max(0, len(keys) - facts.get(container).capacity(width))


_ATTRIBUTE_PLURALS = {"color": "colors", "shape": "shapes", "material": "materials", "name": "kinds", "size": "sizes"}


def group_noun(attribute: str, value: str, name: str | None) -> str:
    """'the red blocks', 'the triangular blocks', 'the cups' (grouping by name)."""
    if attribute == "name":
        return "the " + plural(value)
    return f"the {value} {plural(name) if name else 'objects'}"


def explain(groups: list[list[dict[str, str]]], attribute: str) -> tuple[float, list[str | None]]:
    """Share of objects whose ``attribute`` matches a distinct per-group value, and those values.

    ``groups`` holds each container's objects' labels. Values are matched one-to-one to groups
    (no two containers may claim the same value) maximising the objects explained.
    """
    values = sorted({lab.get(attribute) for g in groups for lab in g if lab.get(attribute)})
    total = sum(len(g) for g in groups)
    if not values or total == 0:
        return 0.0, [None] * len(groups)
    counts = np.array([[sum(1 for lab in g if lab.get(attribute) == v) for v in values] for g in groups])
    rows, cols = linear_sum_assignment(-counts)
    chosen: list[str | None] = [None] * len(groups)
    explained = 0
    for r, c in zip(rows, cols):
        if counts[r, c] > 0:
            chosen[r] = values[c]
            explained += int(counts[r, c])
    return explained / total, chosen


def merge_singletons(values: dict[str, str], dists: dict[str, dict[str, float]], min_p: float,
                     fixed: frozenset[str] = frozenset()) -> dict[str, str]:
    """A value only one object has is read as another value some object has, if that object
    gives it at least ``min_p`` (one block misread as an arch among cuboids); the least sure
    lone objects are considered first, and a value several objects share is preferred.
    ``fixed`` objects keep theirs: labels recalled from a pick are no misread, and such an
    object may stand for several (two same-coloured blocks side by side are one segment)."""
    out = dict(values)
    counts = Counter(out.values())
    for k in sorted(values, key=lambda k: (dists[k].get(values[k], 0.0), k)):
        v = out[k]
        if counts[v] != 1 or k in fixed:
            continue
        others = [w for w, n in counts.items() if w != v and n >= 1 and dists[k].get(w, 0.0) >= min_p]
        if others:
            w = max(others, key=lambda w: (counts[w], dists[k].get(w, 0.0), w))
            out[k] = w
            counts[v] -= 1
            counts[w] += 1
    return out


def _pair_overlap(a: dict[str, float], b: dict[str, float], va: str, vb: str) -> float:
    """Overlap of two groups' mean distributions restricted to their two values ``va``, ``vb``
    and renormalised: how well the classifier tells these two values apart, whatever mass
    both groups also give a third label (cylinders and cubes both half "arch" are not alike)."""
    ra = np.array([a.get(va, 0.0), a.get(vb, 0.0)])
    rb = np.array([b.get(va, 0.0), b.get(vb, 0.0)])
    if ra.sum() <= 0 or rb.sum() <= 0:
        return 0.0
    return float(np.sqrt(ra / ra.sum() * rb / rb.sum()).sum())


def merge_overlapping(values: dict[str, str], dists: dict[str, dict[str, float]], min_overlap: float) -> dict[str, str]:
    """Groups whose objects the classifier cannot tell apart are one group: while the mean
    label distributions of two value groups, restricted to the two values, overlap by
    ``min_overlap`` or more (Bhattacharyya), the group joins the value the two together give
    the most probability. Cubes read half as cuboid, half as arch (an arch's tunnel is hidden
    from most views) give overlapping groups; a cylinder block that gives "cuboid" 0.15 beside
    cubes that give "cylinder" nothing does not."""
    out = dict(values)
    for _ in range(len(set(values.values()))):
        groups: dict[str, list[str]] = defaultdict(list)
        for k, v in out.items():
            groups[v].append(k)
        means = {v: {lab: sum(dists[k].get(lab, 0.0) for k in ks) / len(ks)
                     for lab in {lab for k in ks for lab in dists[k]}} for v, ks in groups.items()}
        pairs = [(_pair_overlap(means[a], means[b], a, b), a, b) for a, b in combinations(sorted(groups), 2)]
        best = max(pairs, default=None)
        if best is None or best[0] < min_overlap:
            break
        _, a, b = best
        both = groups[a] + groups[b]
        into = max((a, b), key=lambda v: (sum(dists[k].get(v, 0.0) for k in both), v))
        for k in both:
            out[k] = into
    return out


def group_values(facts: WorldFacts, keys: list[str], attribute: str, most: int,
                 min_p: float, merge_p: float | None = None, min_overlap: float | None = None) -> dict[str, str] | None:
    """Each object's ``attribute`` value using at most ``most`` distinct values, or None.

    The top labels when they use few enough values (with lone misreads merged, see
    ``merge_singletons``, if ``merge_p`` is given, and groups the classifier cannot tell apart
    merged, see ``merge_overlapping``, if ``min_overlap`` is given); otherwise the set of ``most`` values that
    best explains the objects' label distributions (each object takes its likeliest value in
    the set), provided every object gives its value at least ``min_p``. So one misread shape
    does not make a sort impossible, while three clearly different colours for two boxes do.
    """
    top = {k: facts.get(k).labels.get(attribute) or "unknown" for k in keys}
    dists = {k: facts.get(k).probs.get(attribute) or {top[k]: 1.0} for k in keys}
    if merge_p is not None:
        top = merge_singletons(top, dists, merge_p, frozenset(k for k in keys if facts.get(k).recalled))
    if min_overlap is not None:
        top = merge_overlapping(top, dists, min_overlap)
    if len(set(top.values())) <= most:
        return top
    candidates = sorted({lab for d in dists.values() for lab, _ in sorted(d.items(), key=lambda kv: -kv[1])[:3]})
    best, best_score = None, -1.0
    for chosen in combinations(candidates, min(most, len(candidates))):
        pick = {k: max(chosen, key=lambda v: (dists[k].get(v, 0.0), v)) for k in keys}
        if any(dists[k].get(pick[k], 0.0) < min_p for k in keys):
            continue
        score = sum(dists[k].get(pick[k], 0.0) for k in keys)
        if score > best_score:
            best, best_score = pick, score
    return best


def nothing_to_split(task: TaskDefinition, facts: WorldFacts, objs: list[str], attribute: str,
                     values: list[str]) -> str | None:
    """Why a criterion the user named cannot split the objects (one value for them all), or None."""
    noun = task.objects.noun()
    if attribute == SIZE_KIND and values == [NO_SPLIT]:
        return (f"I can't {task.word} {noun} by size: they are all about the same size "
                f"({width_range([facts.get(k) for k in objs])}), so there is nothing to split them by.")
    if len(values) == 1 and len(objs) > 1:
        return (f"I can't {task.word} {noun} by {attribute}: they all have the same {attribute} "
                f"({values[0]}), so there is nothing to split them by.")
    return None


class PartitionGoal(GoalKind):
    name = "partition"

    def infer(self, evidence: Evidence, settings: TasksConfig) -> Inference | None:
        if "in" not in evidence.relations_used():
            return None
        final = evidence.final
        by_container = evidence.contents(settings)
        if len(by_container) < 2:
            return None
        containers = sorted(by_container, key=lambda c: final.get(c).position[0])
        groups = [by_container[c] for c in containers]
        kinds = [k for k in GROUPING_KINDS if k not in evidence.objects.constrained()]
        scores = {k: explain(groups, k) for k in kinds}
        best = max(s for s, _ in scores.values())
        noun = evidence.objects.noun()
        if best < settings.min_explained:
            return Inference(None, f"I could not tell what {noun} in each container have in common; "
                                   "please teach me again with one kind of object per container.")
        tied = [k for k in kinds if scores[k][0] >= best - 1e-9]
        named = evidence.criterion
        if named in scores and scores[named][0] >= settings.min_explained:
            attribute, why = named, f"because you said by {named}"
        else:
            order = [k for k in settings.preference if k in tied] + [k for k in tied if k not in settings.preference]
            attribute = order[0]
            why = "" if len(tied) == 1 else "by default"
        ties = tuple(k for k in tied if k != attribute)
        values = scores[attribute][1]
        views = evidence.container_views(settings)
        mapping = tuple(MappingEntry(attribute, v, ContainerRef.of(views.get(c, final.get(c))))
                        for c, v in zip(containers, values) if v is not None)
        task = TaskDefinition(word=evidence.word, goal="partition", objects=evidence.objects, relation="in",
                              group_by=attribute, alternatives=ties, named_criterion=named,
                              mapping=mapping, taught_objects=sum(len(g) for g in groups))
        sentence = f"I see. To {evidence.word} {noun}: {self.describe(task)}"
        if ties:
            other = " and ".join(ties)
            sentence += (f" The objects in each container also share their {other}; I chose {attribute}"
                         f" {why}. Say \"{evidence.word} {noun} by {ties[0]}\" to use {ties[0]} instead.")
        elif named and attribute != named:
            sentence += f" (You said by {named}, but what you showed me is grouped by {attribute}.)"
        return Inference(task, sentence, ties)

    def targets(self, task: TaskDefinition, facts: WorldFacts, criterion: str | None,
                keep: tuple[Binding, ...], settings: TasksConfig, container: str | None = None) -> Targets:
        attribute = criterion_attribute(task, criterion)
        noun = task.objects.noun()
        if attribute not in GROUPING_KINDS:
            return Targets.refuse(f"I can't {task.word} {noun} by {attribute}: "
                                  f"I can only group by {', '.join(GROUPING_KINDS)}.")
        facts, boxes = bound_containers(facts, keep, settings)
        objs = [k for k, o in facts.objects.items()
                if k not in boxes and task.objects.matches(o, settings.member_probability)]
        if not objs:
            return Targets.refuse(f"I see no {task.objects.bare()} to {task.word}.")
        if not boxes:
            return Targets.refuse(f"I can't {task.word} {noun}: I see no containers.")
        labels = group_values(facts, objs, attribute, len(boxes), settings.group_probability,
                              settings.merge_probability, settings.merge_overlap)
        if labels is None:
            n = len({facts.get(k).labels.get(attribute) for k in objs})
            m = len(boxes)
            return Targets.refuse(f"I can't {task.word} {noun} by {attribute}: there are {n} "
                                  f"{_ATTRIBUTE_PLURALS[attribute]} but only {m} "
                                  f"container{'s' if m != 1 else ''}.")
        groups: dict[str, list[str]] = defaultdict(list)
        for k in objs:
            groups[labels[k]].append(k)
        values = sorted(groups)
        if criterion is not None:
            refusal = nothing_to_split(task, facts, objs, attribute, values)
            if refusal is not None:
                return Targets.refuse(refusal)
        fixed: dict[str, str] = {}
        for b in keep:
            kind, _, value = b.role.partition("=")
            c = b.find(facts, settings.keep_within) if kind == attribute and value in groups else None
            if c in boxes and c not in fixed.values():
                fixed[value] = c
        for entry in task.mapping:
            if entry.attribute != attribute or entry.value not in groups or entry.value in fixed:
                continue
            same = [c for c in boxes if entry.container.matches(facts.get(c)) and c not in fixed.values()]
            if len(same) == 1:
                fixed[entry.value] = same[0]
        free_values = [v for v in values if v not in fixed]
        free_boxes = [c for c in boxes if c not in fixed.values()]
        if free_values:
            cost = np.array([[sum(0.0 if facts.location(k) == Location("in", c) else
                                  MOVE_COST + xy_distance(facts.get(k), facts.get(c)) for k in groups[v])
                              + OVERFULL_COST * overfull(facts, c, groups[v]) for c in free_boxes]
                             for v in free_values])
            rows, cols = linear_sum_assignment(cost)
            fixed.update({free_values[r]: free_boxes[c] for r, c in zip(rows, cols)})
        placements = {k: Location("in", fixed[v]) for v in values for k in groups[v]}
        rank = {k: i for i, k in enumerate(sorted(objs, key=lambda k: (values.index(labels[k]),
                                                                        facts.get(k).position[0])))}
        bindings = tuple(binding_of(f"{attribute}={v}", facts.get(fixed[v])) for v in values)
        parts = [f"{group_noun(attribute, v, task.objects.name)} in {facts.get(fixed[v]).describe()}"
                 for v in values]
        sentence = "I'll put " + (", ".join(parts[:-1]) + " and " + parts[-1] if len(parts) > 1 else parts[0]) + "."
        readings = {k: {attribute: labels[k]} for k in objs}     # a merged misread takes its group's value
        return Targets(placements, sentence, bindings, rank, facts=facts, readings=readings)

    def verify(self, task: TaskDefinition, facts: WorldFacts, criterion: str | None,
               settings: TasksConfig) -> GoalCheck:
        attribute = criterion_attribute(task, criterion)
        noun = task.objects.noun()
        objs = [k for k, o in facts.objects.items() if task.objects.matches(o, settings.member_probability)]
        problems: list[str] = []
        holds: dict[str, set[str]] = defaultdict(set)
        homes: dict[str, set[str]] = defaultdict(set)
        used = {facts.location(k).target for k in objs if facts.location(k).kind == "in"}
        labels = group_values(facts, objs, attribute, max(1, len(used)), settings.group_probability,
                              settings.merge_probability, settings.merge_overlap) or {
            k: facts.get(k).labels.get(attribute) or "unknown" for k in objs}
        for k in objs:
            o = facts.get(k)
            loc = facts.location(k)
            value = labels[k]
            if loc.kind != "in":
                problems.append(f"{o.describe()} at x={o.position[0]:.2f} m is not in a container")
                continue
            holds[loc.target].add(value)
            homes[value].add(loc.target)
        for c, vals in holds.items():
            if len(vals) > 1:
                problems.append(f"{facts.get(c).describe()} holds {' and '.join(sorted(vals))} {plural(task.objects.name or 'object')}")
        for v, cs in homes.items():
            if len(cs) > 1:
                problems.append(f"{group_noun(attribute, v, task.objects.name)} are split over "
                                + " and ".join(sorted(facts.get(c).describe() for c in cs)))
        if not objs:
            problems.append(f"I see no {task.objects.bare()}")
        if problems:
            return GoalCheck(False, f"{noun.capitalize()} are not sorted by {attribute}: " + "; ".join(problems) + ".",
                             tuple(problems))
        return GoalCheck(True, f"{noun.capitalize()} are sorted by {attribute}.")

    def describe(self, task: TaskDefinition) -> str:
        return (f"Put {task.objects.noun()} into containers so that each container holds one "
                f"{task.group_by}.")
