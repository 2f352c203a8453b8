"""`expect` conditions of the dialog-script contract, checked on the simulator's true state.

Each key of the dialog-script contract (docs/CONTRACTS.md) is one small condition class in the ``EXPECTS`` registry
(RLBench-style success conditions). A condition gets the turn's outcome and the true world
state after the turn, and returns a ``CheckResult`` saying what was expected and found.
"""
from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
import re
from typing import Any, ClassVar

from assistant.dialog.errors import DialogScriptError
from robot.state import ObjectState, container_of, in_container, moved, on_ground, on_top_of


@dataclass
class TurnOutcome:
    """What the dialog manager reports for one turn."""

    reply: str
    grounded: str | None = None
    moved: list[str] = field(default_factory=list)
    done: bool = False                  # the command was carried out (a pick held, a put settled)
    answer: Any = None                  # assistant.dialog.answers.Answer for a question


@dataclass
class CheckContext:
    outcome: TurnOutcome
    before: dict[str, ObjectState]
    after: dict[str, ObjectState]
    holding: str | None
    known_tasks: set[str]


@dataclass
class CheckResult:
    ok: bool
    key: str
    expected: Any
    found: Any

    def describe(self) -> str:
        return f"expected {self.key}: {self.expected!r}, found {self.found!r}"


class Condition(ABC):
    """One ``expect`` key; ``validate`` runs at script load, ``check`` after the turn."""

    key: ClassVar[str]

    def validate(self, value: Any, where: str) -> None:
        """Raise DialogScriptError if ``value`` is malformed for this key."""

    @abstractmethod
    def check(self, value: Any, ctx: CheckContext) -> CheckResult: ...

    def _obj(self, ctx: CheckContext, oid: str) -> ObjectState:
        if oid not in ctx.after:
            raise DialogScriptError(f"expect {self.key}: no object '{oid}' in the scene "
                                    f"(ids: {', '.join(sorted(ctx.after))})")
        return ctx.after[oid]


EXPECTS: dict[str, Condition] = {}


def register(cls: type[Condition]) -> type[Condition]:
    EXPECTS[cls.key] = cls()
    return cls


@register
class Reply(Condition):
    key = "reply"

    def validate(self, value: Any, where: str) -> None:
        try:
            re.compile(str(value))
        except re.error as e:
            raise DialogScriptError(f"{where}: expect reply is not a valid regex ({e})") from None

    def check(self, value: Any, ctx: CheckContext) -> CheckResult:
        return CheckResult(re.search(str(value), ctx.outcome.reply) is not None, self.key, value,
                           ctx.outcome.reply)


@register
class Grounded(Condition):
    key = "grounded"

    def check(self, value: Any, ctx: CheckContext) -> CheckResult:
        return CheckResult(ctx.outcome.grounded == value, self.key, value, ctx.outcome.grounded)


@register
class Holding(Condition):
    key = "holding"

    def check(self, value: Any, ctx: CheckContext) -> CheckResult:
        return CheckResult(ctx.holding == value, self.key, value, ctx.holding)


@register
class Unchanged(Condition):
    key = "unchanged"

    def check(self, value: Any, ctx: CheckContext) -> CheckResult:
        shifted = sorted(oid for oid, s in ctx.after.items() if oid in ctx.before and moved(ctx.before[oid], s))
        ok = (not shifted) if value else bool(shifted)
        return CheckResult(ok, self.key, value, {"moved": shifted})


@register
class OnGround(Condition):
    key = "on_ground"

    def check(self, value: Any, ctx: CheckContext) -> CheckResult:
        ids = value if isinstance(value, list) else [value]
        bad = [i for i in ids if not on_ground(self._obj(ctx, i))]
        return CheckResult(not bad, self.key, value, {"not_on_ground": bad})


class PairCondition(Condition):
    """A key whose value is a pair [a, b] or a list of pairs."""

    def pairs(self, value: Any) -> list[tuple[str, str]]:
        if isinstance(value, list) and len(value) == 2 and all(isinstance(v, str) for v in value):
            return [(value[0], value[1])]
        if isinstance(value, list) and all(isinstance(v, list) and len(v) == 2 for v in value):
            return [(str(a), str(b)) for a, b in value]
        raise DialogScriptError(f"expect {self.key}: use a pair [a, b] or a list of pairs, got {value!r}")

    def validate(self, value: Any, where: str) -> None:
        try:
            self.pairs(value)
        except DialogScriptError as e:
            raise DialogScriptError(f"{where}: {e}") from None

    @abstractmethod
    def holds(self, a: ObjectState, b: ObjectState, ctx: CheckContext) -> bool: ...

    def check(self, value: Any, ctx: CheckContext) -> CheckResult:
        failing = [[a, b] for a, b in self.pairs(value)
                   if not self.holds(self._obj(ctx, a), self._obj(ctx, b), ctx)]
        found = {"failing": failing, **{f"{a}": _where(self._obj(ctx, a), ctx) for a, _ in failing}}
        return CheckResult(not failing, self.key, value, found)


def _container_of(s: ObjectState, ctx: CheckContext) -> str | None:
    return container_of(s, ctx.after)


def _where(s: ObjectState, ctx: CheckContext) -> str:
    holder = _container_of(s, ctx)
    if holder is not None:
        return f"in {holder}"
    support = next((o.id for o in ctx.after.values() if o.id != s.id and on_top_of(s, o)), None)
    if support is not None:
        return f"on {support}"
    x, y, z = (round(float(v), 3) for v in s.position)
    return f"at ({x}, {y}, {z})"


@register
class On(PairCondition):
    key = "on"

    def holds(self, a: ObjectState, b: ObjectState, ctx: CheckContext) -> bool:
        return on_top_of(a, b)


@register
class In(PairCondition):
    key = "in"

    def holds(self, a: ObjectState, b: ObjectState, ctx: CheckContext) -> bool:
        return in_container(a, b, ctx.after)


@register
class LeftOf(PairCondition):
    key = "left_of"

    def holds(self, a: ObjectState, b: ObjectState, ctx: CheckContext) -> bool:
        return float(a.position[0]) < float(b.position[0])


@register
class RightOf(PairCondition):
    key = "right_of"

    def holds(self, a: ObjectState, b: ObjectState, ctx: CheckContext) -> bool:
        return float(a.position[0]) > float(b.position[0])


@register
class InFrontOf(PairCondition):
    key = "in_front_of"

    def holds(self, a: ObjectState, b: ObjectState, ctx: CheckContext) -> bool:
        return float(a.position[1]) < float(b.position[1])   # nearer the robot


@register
class Behind(PairCondition):
    key = "behind"

    def holds(self, a: ObjectState, b: ObjectState, ctx: CheckContext) -> bool:
        return float(a.position[1]) > float(b.position[1])


@register
class TaskKnown(Condition):
    key = "task_known"

    def check(self, value: Any, ctx: CheckContext) -> CheckResult:
        return CheckResult(str(value) in ctx.known_tasks, self.key, value, sorted(ctx.known_tasks))


@register
class TaskUnknown(Condition):
    key = "task_unknown"

    def check(self, value: Any, ctx: CheckContext) -> CheckResult:
        return CheckResult(str(value) not in ctx.known_tasks, self.key, value, sorted(ctx.known_tasks))


@register
class SortedBy(Condition):
    key = "sorted_by"

    def validate(self, value: Any, where: str) -> None:
        if not (isinstance(value, dict) and set(value) == {"name", "attribute"}):
            raise DialogScriptError(f"{where}: expect sorted_by needs {{name, attribute}}, got {value!r}")
        if value["attribute"] not in ("name", "color", "shape", "material", "size"):
            raise DialogScriptError(f"{where}: sorted_by attribute must be name, color, shape, material or size")

    def check(self, value: Any, ctx: CheckContext) -> CheckResult:
        objs = [s for s in ctx.after.values() if s.name == value["name"]]
        where = {s.id: _container_of(s, ctx) for s in objs}
        loose = sorted(i for i, c in where.items() if c is None)
        by_container: dict[str, set[str]] = {}
        by_value: dict[str, set[str]] = {}
        sizes = _true_sizes(objs) if value["attribute"] == "size" else {}
        for s in objs:
            c = where[s.id]
            if c is None:
                continue
            v = sizes[s.id] if sizes else str(getattr(s, value["attribute"]))
            by_container.setdefault(c, set()).add(v)
            by_value.setdefault(v, set()).add(c)
        mixed = {c: sorted(v) for c, v in by_container.items() if len(v) > 1}
        split = {v: sorted(c) for v, c in by_value.items() if len(c) > 1}
        ok = bool(objs) and not loose and not mixed and not split
        return CheckResult(ok, self.key, value, {"not_in_container": loose, "mixed": mixed, "split": split,
                                                  "containers": {c: sorted(v) for c, v in by_container.items()}})


def _true_sizes(objs: list[ObjectState]) -> dict[str, str]:
    """small / large / medium from the catalogue extents, split as perception's widths are (tasks.sizes)."""
    from tasks.sizes import size_distribution, split_width

    split = split_width([max(s.size[0], s.size[1]) for s in objs])
    out = {}
    for s in objs:
        dist = size_distribution(max(s.size[0], s.size[1]), split)
        out[s.id] = max(dist, key=dist.get)
    return out


@register
class AllIn(Condition):
    key = "all_in"

    def validate(self, value: Any, where: str) -> None:
        if not (isinstance(value, dict) and set(value) == {"name", "container"}):
            raise DialogScriptError(f"{where}: expect all_in needs {{name, container}}, got {value!r}")

    def check(self, value: Any, ctx: CheckContext) -> CheckResult:
        box = self._obj(ctx, value["container"])
        objs = [s for s in ctx.after.values() if s.name == value["name"] and s.id != box.id]
        outside = sorted(s.id for s in objs if not in_container(s, box, ctx.after))
        return CheckResult(bool(objs) and not outside, self.key, value, {"outside": outside})


def validate_expect(expect: Any, where: str) -> None:
    """Check an ``expect`` mapping at load time: known keys, well-formed values."""
    if not isinstance(expect, dict):
        raise DialogScriptError(f"{where}: expect must be a mapping, got {expect!r}")
    for key, value in expect.items():
        if key not in EXPECTS:
            raise DialogScriptError(f"{where}: unknown expect key '{key}' (known: {', '.join(sorted(EXPECTS))})")
        EXPECTS[key].validate(value, where)


def check_expect(expect: dict, ctx: CheckContext) -> list[CheckResult]:
    return [EXPECTS[k].check(v, ctx) for k, v in expect.items()]
