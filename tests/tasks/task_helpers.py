"""Scene builders for task tests: symbolic items (known labels) rendered as percepts."""
from __future__ import annotations

from tasks.definition import ObjectFilter
from tasks.episode import TeachingEpisode
from tasks.facts import WorldFacts, facts_from_percept
from tasks.symbolic import Item, SymbolicWorld  # noqa: F401  (Item: for tests)


def block(iid: str, color: str, x: float, y: float = 0.62, shape: str = "cuboid",
          size: tuple[float, float, float] = (0.05, 0.05, 0.05), z0: float = 0.0) -> Item:
    return Item(iid, "block", color, shape, "wood", size, (x, y), z0)


def box(iid: str, color: str, x: float, y: float = 0.80, name: str = "box") -> Item:
    return Item(iid, name, color, "cuboid", "paper", (0.20, 0.16, 0.06), (x, y))


def fig12a() -> SymbolicWorld:
    """Paper Fig. 12a: two red and two green blocks, a brown and a white box."""
    return SymbolicWorld([block("r1", "red", -0.20), block("g1", "green", -0.08),
                          block("r2", "red", 0.05), block("g2", "green", 0.18),
                          box("bb", "brown", -0.14), box("wb", "white", 0.14)], seed=1)


def contents(world: SymbolicWorld) -> dict[str, set[str]]:
    """Container scene id -> the scene ids of the objects in it, from the world's percept."""
    f = facts_from_percept(world.percept())
    out: dict[str, set[str]] = {}
    for k in f.keys():
        loc = f.location(k)
        if loc.kind == "in":
            out.setdefault(f.get(loc.target).scene_id, set()).add(f.get(k).scene_id)
    return out


def key_of(facts: WorldFacts, scene_id: str) -> str:
    return next(k for k, o in facts.objects.items() if o.scene_id == scene_id)


def teach(world: SymbolicWorld, word: str, steps: list[tuple[str, str, str]], name: str = "block",
          criterion: str | None = None) -> TeachingEpisode:
    """Run (moved id, relation, destination id) steps in ``world`` and record them."""
    ep = TeachingEpisode(word, ObjectFilter(name), criterion)
    for moved, relation, dest in steps:
        before = facts_from_percept(world.percept())
        from tasks.planner import Move
        move = Move(key_of(before, moved), relation, key_of(before, dest) if dest else None)
        assert world.apply(move, before).ok
        after = facts_from_percept(world.percept())
        ep.record("move", move.obj, relation, move.dest, before, after)
    return ep
