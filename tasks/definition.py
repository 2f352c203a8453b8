"""A learned task as data: which objects it quantifies over and the goal state it must reach.

A ``TaskDefinition`` is a goal-state description (She et al. 2014, the paper's §5.5 "system
goal states"), not a replay log: replay grounds its roles in whatever scene it meets. It
round-trips through plain dicts (``to_dict`` / ``from_dict``) for the YAML library.
"""
from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any, Literal

from tasks.facts import ObjectFacts

GoalKindName = Literal["partition", "collect", "stack", "sequence"]
SEQUENCE = "sequence"                       # a task made of learned tasks (tasks.composite), not a goal state
StackOrder = Literal["largest_bottom", "smallest_bottom"]
GROUPING_KINDS = ("color", "shape", "material", "name", "size")   # size: tasks.sizes (small / large)
_IRREGULAR_PLURALS = {"box": "boxes", "glass": "glasses", "bus": "buses"}


def plural(noun: str) -> str:
    if noun in _IRREGULAR_PLURALS:
        return _IRREGULAR_PLURALS[noun]
    if noun.endswith(("s", "x", "ch", "sh")):
        return noun + "es"
    return noun + "s"


@dataclass(frozen=True)
class ObjectFilter:
    """The objects a task quantifies over: the noun ("the blocks") plus attribute constraints."""

    name: str | None = None
    attributes: dict[str, str] = field(default_factory=dict)   # e.g. {"color": "red"}

    def matches(self, obj: ObjectFacts, min_probability: float | None = None) -> bool:
        """Each constraint holds by the top label, or (if given) with p(label) >= ``min_probability``."""
        if obj.container and self.name != obj.labels.get("name"):
            return False

        def holds(kind: str, value: str) -> bool:
            return obj.labels.get(kind) == value or (min_probability is not None and obj.p(kind, value) >= min_probability)

        if self.name is not None and not holds("name", self.name):
            return False
        return all(holds(k, v) for k, v in self.attributes.items())

    def constrained(self) -> set[str]:
        """Attribute kinds this filter fixes (they cannot explain a grouping)."""
        kinds = set(self.attributes)
        if self.name is not None:
            kinds.add("name")
        return kinds

    def bare(self) -> str:
        """'red blocks' / 'objects'."""
        words = [self.attributes[k] for k in ("size", "color", "material", "shape") if k in self.attributes]
        words.append(plural(self.name) if self.name else "objects")
        return " ".join(words)

    def noun(self) -> str:
        """'the red blocks' / 'the objects'."""
        return "the " + self.bare()

    def __hash__(self) -> int:
        return hash((self.name, tuple(sorted(self.attributes.items()))))


@dataclass(frozen=True)
class ContainerRef:
    """How a taught container (or tower base) is recognised again: its perceived labels."""

    name: str | None = None
    color: str | None = None

    def matches(self, obj: ObjectFacts) -> bool:
        return ((self.name is None or obj.labels.get("name") == self.name)
                and (self.color is None or obj.labels.get("color") == self.color))

    def describe(self) -> str:
        return "the " + " ".join(w for w in (self.color, self.name or "container") if w)

    @staticmethod
    def of(obj: ObjectFacts) -> "ContainerRef":
        return ContainerRef(obj.labels.get("name"), obj.labels.get("color"))


@dataclass(frozen=True)
class MappingEntry:
    """Taught: objects whose ``attribute`` is ``value`` went into ``container``."""

    attribute: str
    value: str
    container: ContainerRef


@dataclass(frozen=True)
class TaskStep:
    """One step of a composed task: a known task word with its own arguments ("stack the cups")."""

    word: str
    objects: ObjectFilter | None = None         # None: the objects the step's task was taught on
    criterion: str | None = None                # "by size"

    def describe(self) -> str:
        """'put away the blocks', 'sort the blocks by size', 'stack'."""
        what = f" {self.objects.noun()}" if self.objects is not None else ""
        by = f" by {self.criterion}" if self.criterion else ""
        return f"{self.word}{what}{by}"

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"word": self.word}
        if self.objects is not None:
            out["objects"] = _filter_dict(self.objects)
        if self.criterion is not None:
            out["criterion"] = self.criterion
        return out

    @staticmethod
    def from_dict(data: Any, where: str) -> "TaskStep":
        if not isinstance(data, dict) or "word" not in data or set(data) - {"word", "objects", "criterion"}:
            raise ValueError(f"{where} must be a mapping with 'word' and optional 'objects', 'criterion'")
        criterion = data.get("criterion")
        if criterion is not None and criterion not in GROUPING_KINDS:
            raise ValueError(f"{where}.criterion is {criterion!r}; use one of {', '.join(GROUPING_KINDS)}")
        objs = data.get("objects")
        return TaskStep(str(data["word"]), None if objs is None else _filter_of(objs, f"{where}.objects"), criterion)


def describe_steps(steps: tuple[TaskStep, ...]) -> str:
    """'First put away the blocks, then stack the cups.'"""
    said = [s.describe() for s in steps]
    if len(said) == 1:
        return said[0][0].upper() + said[0][1:] + "."
    return "First " + ", then ".join(said) + "."


def _filter_dict(f: ObjectFilter) -> dict[str, Any]:
    return {"name": f.name, "attributes": dict(sorted(f.attributes.items()))}


def _filter_of(objs: Any, where: str) -> ObjectFilter:
    if not isinstance(objs, dict) or set(objs) - {"name", "attributes"}:
        raise ValueError(f"{where} must be a mapping with 'name' and 'attributes'")
    attrs = objs.get("attributes") or {}
    if not isinstance(attrs, dict) or any(k not in GROUPING_KINDS for k in attrs):
        raise ValueError(f"{where}.attributes must map {', '.join(GROUPING_KINDS)} to labels")
    return ObjectFilter(objs.get("name"), {str(k): str(v) for k, v in attrs.items()})


@dataclass(frozen=True)
class TaskDefinition:
    """A learned task: quantified objects, goal kind, grouping / order rule, taught bindings."""

    word: str                                   # the task verb: "sort"
    goal: GoalKindName                          # see tasks.goals.GOAL_KINDS
    objects: ObjectFilter
    relation: Literal["in", "on"] = "in"
    group_by: str | None = None                 # partition: the attribute shared inside a container
    alternatives: tuple[str, ...] = ()          # attributes that explained the teaching equally well
    named_criterion: str | None = None          # the criterion the teacher said ("by color")
    container: ContainerRef | None = None       # collect: the taught container (a role at replay)
    order: StackOrder | None = None             # stack: size order bottom to top, if taught
    mapping: tuple[MappingEntry, ...] = ()      # partition: taught value -> container
    taught_objects: int = 0                     # how many objects the teaching placed
    steps: tuple[TaskStep, ...] = ()            # sequence: the learned tasks it is made of, in order

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"word": self.word, "goal": self.goal, "objects": _filter_dict(self.objects),
                               "relation": self.relation}
        if self.steps:
            out["steps"] = [s.to_dict() for s in self.steps]
        if self.group_by is not None:
            out["group_by"] = self.group_by
        if self.alternatives:
            out["alternatives"] = list(self.alternatives)
        if self.named_criterion is not None:
            out["named_criterion"] = self.named_criterion
        if self.container is not None:
            out["container"] = {"name": self.container.name, "color": self.container.color}
        if self.order is not None:
            out["order"] = self.order
        if self.mapping:
            out["mapping"] = [{"attribute": m.attribute, "value": m.value,
                               "container": {"name": m.container.name, "color": m.container.color}}
                              for m in self.mapping]
        out["taught_objects"] = self.taught_objects
        return out

    @staticmethod
    def from_dict(data: Any, where: str) -> "TaskDefinition":
        """Build from a library entry; ``ValueError`` names ``where`` and the bad key."""
        if not isinstance(data, dict):
            raise ValueError(f"{where} must be a mapping, got {type(data).__name__}")
        known = {f.name for f in fields(TaskDefinition)}
        unknown = set(data) - known
        if unknown:
            raise ValueError(f"{where} has unknown key(s) {', '.join(sorted(map(str, unknown)))}; "
                             f"known keys: {', '.join(sorted(known))}")
        for key in ("word", "goal", "objects"):
            if key not in data:
                raise ValueError(f"{where} lacks the key '{key}'")
        goal = data["goal"]
        if not isinstance(goal, str):       # which goal kinds exist is tasks.goals' registry (the library checks)
            raise ValueError(f"{where}.goal is {goal!r}; use a goal kind's name")
        objects = _filter_of(data["objects"], f"{where}.objects")
        steps = data.get("steps") or []
        if not isinstance(steps, list):
            raise ValueError(f"{where}.steps must be a list of steps")
        if (goal == SEQUENCE) != bool(steps):
            raise ValueError(f"{where}: a task has steps exactly when its goal is {SEQUENCE}")
        relation = data.get("relation", "in")
        if relation not in ("in", "on"):
            raise ValueError(f"{where}.relation is {relation!r}; use in or on")
        group_by = data.get("group_by")
        if group_by is not None and group_by not in GROUPING_KINDS:
            raise ValueError(f"{where}.group_by is {group_by!r}; use one of {', '.join(GROUPING_KINDS)}")
        order = data.get("order")
        if order not in (None, "largest_bottom", "smallest_bottom"):
            raise ValueError(f"{where}.order is {order!r}; use largest_bottom or smallest_bottom")

        def ref(d: Any, key: str) -> ContainerRef:
            if not isinstance(d, dict) or set(d) - {"name", "color"}:
                raise ValueError(f"{where}.{key} must be a mapping with 'name' and 'color'")
            return ContainerRef(d.get("name"), d.get("color"))

        mapping = []
        for i, m in enumerate(data.get("mapping") or []):
            if not isinstance(m, dict) or set(m) != {"attribute", "value", "container"}:
                raise ValueError(f"{where}.mapping[{i}] needs exactly attribute, value, container")
            mapping.append(MappingEntry(str(m["attribute"]), str(m["value"]),
                                        ref(m["container"], f"mapping[{i}].container")))
        taught = data.get("taught_objects", 0)
        if isinstance(taught, bool) or not isinstance(taught, int):
            raise ValueError(f"{where}.taught_objects must be an integer")
        return TaskDefinition(
            word=str(data["word"]), goal=goal, objects=objects,
            relation=relation, group_by=group_by,
            alternatives=tuple(str(a) for a in data.get("alternatives") or ()),
            named_criterion=data.get("named_criterion"),
            container=ref(data["container"], "container") if data.get("container") is not None else None,
            order=order, mapping=tuple(mapping), taught_objects=taught,
            steps=tuple(TaskStep.from_dict(st, f"{where}.steps[{i}]") for i, st in enumerate(steps)))
