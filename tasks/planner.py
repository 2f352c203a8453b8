"""Planning: ground a task in perceived facts and order the moves with a dependency graph.

The goal kind says where every quantified object must end up; the planner skips objects
already in place (and resting on objects in place), adds moves that clear whatever sits on an
object that must move or on a move's destination, and orders everything with a networkx
DAG: blockers before what they block, a tower's lower levels before upper ones. A cycle
(e.g. a tower that must be rebuilt in another order) is broken by first putting one blocker
on the ground.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal

import networkx as nx

from perception.records import PerceivedObject
from tasks.settings import TasksConfig
from tasks.definition import ObjectFilter, TaskDefinition
from tasks.facts import Location, WorldFacts, object_key
from tasks.goals import Binding, Targets, goal_kind

DestKind = Literal["in", "on", "ground"]


@dataclass(frozen=True)
class Move:
    """Pick ``obj`` up and put it ``dest_kind`` ``dest`` (keys of the facts the plan was made on).

    ``dest_kind == "ground"`` means any free floor spot; ``dest`` is then the object it is
    cleared from (a landmark to put it near), or None. ``purpose`` is "goal" for a move that
    places a quantified object, "clear" for one that only gets an object out of the way.
    """

    obj: str
    dest_kind: DestKind
    dest: str | None
    purpose: Literal["goal", "clear"] = "goal"

    def describe(self, facts: WorldFacts) -> str:
        what = facts.get(self.obj).describe()
        if self.dest_kind == "ground":
            return f"put {what} on the ground"
        where = facts.get(self.dest).describe() if self.dest else "somewhere"
        return f"put {what} {self.dest_kind} {where}"


@dataclass
class Plan:
    """Ordered moves reaching the task's goal from one frame, or why it cannot be reached."""

    task: str
    moves: list[Move]
    sentence: str
    impossible: bool = False
    bindings: tuple[Binding, ...] = ()
    criterion: str | None = None
    facts: WorldFacts | None = field(default=None, repr=False, compare=False)
    definition: TaskDefinition | None = field(default=None, repr=False, compare=False)   # as replayed
    readings: dict[str, dict[str, str]] = field(default_factory=dict, repr=False)   # Targets.readings

    @property
    def goal_moves(self) -> int:
        return sum(1 for m in self.moves if m.purpose == "goal")


class _Graph:
    """Moves as nodes, "must happen before" as edges (kind: clear / support / seq)."""

    def __init__(self, facts: WorldFacts, goal_moves: dict[str, Move]) -> None:
        self.facts = facts
        self.goal = dict(goal_moves)
        self.clear: dict[str, Move] = {}
        self.g = nx.DiGraph()
        self.todo = [self._node(m) for m in goal_moves.values()]
        for n in self.todo:
            self.g.add_node(n)

    @staticmethod
    def _node(m: Move) -> str:
        return f"{m.purpose}:{m.obj}"

    def move(self, node: str) -> Move:
        purpose, _, obj = node.partition(":")
        return self.goal[obj] if purpose == "goal" else self.clear[obj]

    def clearing(self, obj: str) -> str:
        if obj not in self.clear:
            self.clear[obj] = Move(obj, "ground", self.facts.support(obj), "clear")
            node = self._node(self.clear[obj])
            self.g.add_node(node)
            self.todo.append(node)
        return self._node(self.clear[obj])

    def mover(self, obj: str) -> str:
        return self._node(self.goal[obj]) if obj in self.goal else self.clearing(obj)

    def build(self) -> None:
        while self.todo:
            node = self.todo.pop()
            m = self.move(node)
            for y in self.facts.above(m.obj):
                self.g.add_edge(self.mover(y), node, kind="clear")
            if m.dest_kind == "on" and m.dest is not None:
                if m.dest in self.goal:
                    self.g.add_edge(self._node(self.goal[m.dest]), node, kind="support")
                for y in self.facts.above(m.dest):
                    if y != m.obj:
                        self.g.add_edge(self.mover(y), node, kind="clear")

    def break_cycles(self, cap: int = 50) -> bool:
        """Turn blocking edges on cycles into an extra trip to the ground; False if stuck."""
        for _ in range(cap):
            try:
                cycle = nx.find_cycle(self.g)
            except nx.NetworkXNoCycle:
                return True
            edge = next(((u, v) for u, v in cycle if self.g.edges[u, v]["kind"] == "clear"
                         and u.startswith("goal:")), None)
            if edge is None:
                return False
            u = edge[0]
            obj = u.partition(":")[2]
            node = self.clearing(obj)
            self.build()
            for _, w, kind in list(self.g.out_edges(u, data="kind")):
                if kind == "clear":          # obj was in w's way: its trip to the ground suffices
                    self.g.remove_edge(u, w)
                    self.g.add_edge(node, w, kind="clear")
            self.g.add_edge(node, u, kind="seq")
        return False


def _in_place(facts: WorldFacts, placements: dict[str, Location]) -> set[str]:
    done: dict[str, bool] = {}

    def ok(k: str, depth: int = 0) -> bool:
        if k in done:
            return done[k]
        target = placements[k]
        good = facts.location(k) == target
        if good and target.kind == "on" and target.target in placements and depth < len(placements):
            good = ok(target.target, depth + 1)
        done[k] = good
        return good

    return {k for k in placements if ok(k)}


def order_moves(facts: WorldFacts, targets: Targets) -> list[Move] | None:
    """The moves reaching ``targets`` in a valid order (None if no order exists)."""
    placed = _in_place(facts, targets.placements)
    goal = {k: Move(k, loc.kind, loc.target) for k, loc in targets.placements.items() if k not in placed}
    graph = _Graph(facts, goal)
    graph.build()
    if not graph.break_cycles():
        return None
    big = len(targets.rank) + len(facts.objects)

    def key(node: str) -> tuple:
        purpose, _, obj = node.partition(":")
        return (0 if purpose == "clear" else 1, targets.rank.get(obj, big), obj)

    return [graph.move(n) for n in nx.lexicographical_topological_sort(graph.g, key=key)]


def _container_key(container: str | PerceivedObject | None) -> str | None:
    return object_key(container) if isinstance(container, PerceivedObject) else container


def plan(task: TaskDefinition, facts: WorldFacts, criterion: str | None = None,
         container: str | PerceivedObject | None = None, keep: tuple[Binding, ...] = (),
         settings: TasksConfig | None = None, objects: ObjectFilter | None = None) -> Plan:
    """Moves that reach ``task``'s goal from ``facts``; ``criterion`` replaces the grouping attribute.

    ``container`` binds the task's container role ("put away the blocks in the bucket");
    ``keep`` holds the bindings of an earlier plan of the same replay; ``objects`` replaces the
    quantified objects ("sort the cups" with a sort taught on blocks).
    """
    s = settings or TasksConfig()
    if objects is not None and objects != task.objects:
        task = replace(task, objects=objects)
    kind = goal_kind(task)
    targets = kind.targets(task, facts, criterion, keep, s, _container_key(container))

    def made(moves: list[Move], sentence: str, impossible: bool = False) -> Plan:
        return Plan(task.word, moves, sentence, impossible, targets.bindings, criterion, facts, task,
                    targets.readings)

    if targets.impossible:
        return made([], targets.sentence, True)
    facts = targets.facts or facts           # e.g. a bound container re-flagged after being misread
    moves = order_moves(facts, targets)
    if moves is None:
        return made([], f"I can't find an order of moves to {task.word} {task.objects.noun()}.", True)
    if not moves:
        check = kind.verify(task, facts, criterion, s)
        return made([], f"Nothing to do: {check.sentence[0].lower()}{check.sentence[1:]}" if check.ok
                    else targets.sentence)
    return made(moves, targets.sentence)
