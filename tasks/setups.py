"""Seeded random setups for the generalisation test, as scene dicts (docs/CONTRACTS.md).

Every setup is a new world for a learned task: other colours, counts, shapes, containers and
positions than the teaching, sometimes with a block already in a container or stacked, plus
distractor objects the task must leave alone. The same dicts feed the simulator's scene loader
(``robot.scene.parse_scene``) and the symbolic tabletop (``to_items``).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from itertools import permutations

import numpy as np

from tasks.symbolic import WALL, Item

TASK_TYPES = ("sort_color", "sort_shape", "put_away", "stack", "sort_size", "clear_table", "tidy_up")
SIZED = {"small": (0.035, 0.035, 0.035), "large": (0.06, 0.06, 0.055)}   # sort_size blocks (x, y, z)
CLEARABLE = (("block", "cuboid", (0.05, 0.05, 0.05)), ("apple", "ellipsoid", (0.06, 0.06, 0.056)),
             ("cup", "cylinder", (0.058, 0.058, 0.08)), ("can", "cylinder", (0.052, 0.052, 0.06)))
CLEAR_COLORS = {"block": ("red", "green", "blue", "yellow"), "apple": ("red", "green"),
                "cup": ("white", "blue", "red"), "can": ("green", "red", "blue")}
BLOCK_COLORS = ("red", "green", "blue", "yellow", "orange", "purple", "pink", "white", "black")
CONTAINER_COLORS = {"box": ("brown", "white", "red", "blue"), "bowl": ("white", "blue", "red", "green", "black"),
                    "bucket": ("blue", "red", "yellow", "green", "gray")}
CONTAINER_SIZES = {2: (0.20, 0.16, 0.07), 3: (0.15, 0.14, 0.07)}   # 3 x 15 cm keeps 6 cm gaps
ROUND_SIZE = {"bowl": (0.17, 0.17, 0.06), "bucket": (0.17, 0.17, 0.11)}
BLOCK_SIZES = {"cuboid": (0.05, 0.05, 0.05), "triangular": (0.05, 0.05, 0.045), "cylinder": (0.05, 0.05, 0.05)}
DISTRACTORS = (("cup", "white", "cylinder", (0.058, 0.058, 0.08)), ("apple", "red", "ellipsoid", (0.06, 0.06, 0.056)),
               ("can", "silver", "cylinder", (0.052, 0.052, 0.09)))
RESTARTS = 30
ROW_Y = (0.51, 0.67)            # blocks in front, containers behind
SIDE = 0.05                     # m, footprint side of a block (distractors are at most 1 cm wider)
GAP = 0.055                     # m between footprints (blocks, and blocks to containers): room for the
                                # fingers, and wider than the paper's 5 cm clustering tolerance (closer
                                # objects are one cluster; same-coloured ones stay one segment)


@dataclass(frozen=True)
class Setup:
    """One generated scene: ``objects`` in scene-file form (id, name, color, shape, size, at | on)."""

    task_type: str
    seed: int
    objects: list[dict] = field(default_factory=list)
    surface: str = "ground"                     # clear_table: "table" (0.4 m)

    def scene(self) -> dict:
        table = {"table_height": 0.4} if self.surface == "table" else {}
        return {"surface": self.surface, **table, "objects": [dict(o) for o in self.objects]}


def _gap(dx: float, dy: float, reach_x: float, reach_y: float) -> float:
    """Corner-to-corner gap between two axis-aligned footprints whose centres are (dx, dy) apart
    and whose half sides add up to ``reach_x``, ``reach_y``."""
    return float(np.hypot(max(abs(dx) - reach_x, 0.0), max(abs(dy) - reach_y, 0.0)))


def _apart(dx: float, dy: float) -> bool:
    """Two objects (footprints up to ``SIDE`` square, axis-aligned) this far apart keep ``GAP``
    between their footprints, corner to corner too."""
    return _gap(dx, dy, SIDE, SIDE) >= GAP


def _clear_of(x: float, y: float, containers: list[dict]) -> bool:
    """A block footprint at (x, y) keeps ``GAP`` from every container's footprint (corners too):
    a block nearer a box than the clustering tolerance is one segment with it."""
    return all(_gap(x - c["at"][0], y - c["at"][1], (SIDE + c["size"][0]) / 2, (SIDE + c["size"][1]) / 2) >= GAP
               for c in containers if "at" in c)


def _positions(rng: np.random.Generator, n: int, taken: list[tuple[float, float]],
               containers: list[dict] | None = None) -> list[tuple[float, float]]:
    for _ in range(RESTARTS):                  # greedy rejection sampling, restarted when stuck
        out: list[tuple[float, float]] = []
        for _ in range(200 * max(n, 1)):
            if len(out) == n:
                return out
            x = float(rng.uniform(-0.27, 0.27))
            y = float(rng.uniform(*ROW_Y))
            if all(_apart(x - a, y - b) for a, b in taken + out) and _clear_of(x, y, containers or []):
                out.append((round(x, 3), round(y, 3)))
        if len(out) == n:
            return out
    raise RuntimeError(f"could not place {n} objects apart; lower the count")


def _containers(rng: np.random.Generator, n: int, kinds: tuple[str, ...] = ("box",)) -> list[dict]:
    xs = {1: [float(rng.uniform(-0.15, 0.15))], 2: [-0.15, 0.15], 3: [-0.21, 0.0, 0.21]}[n]
    used: set[tuple[str, str]] = set()
    out = []
    for i, x in enumerate(xs):
        while True:
            name = str(rng.choice(kinds))
            color = str(rng.choice(CONTAINER_COLORS[name]))
            if (name, color) not in used:
                used.add((name, color))
                break
        size = ROUND_SIZE[name] if name in ROUND_SIZE else CONTAINER_SIZES[max(2, n)]
        out.append({"id": f"c{i + 1}", "name": name, "color": color, "shape": None, "size": list(size),
                    "at": [round(x, 3), 0.82]})
    for o in out:
        o.pop("shape")
    return out


def _blocks(rng, labels: list[tuple[str, str]], containers: list[dict], disorder: bool) -> list[dict]:
    pos = _positions(rng, len(labels), [], containers)
    blocks = [{"id": f"b{i + 1}", "name": "block", "color": c, "shape": s, "size": list(BLOCK_SIZES[s]), "at": list(p)}
              for i, ((c, s), p) in enumerate(zip(labels, pos))]
    if disorder and len(blocks) >= 3:
        roll = rng.uniform()
        if roll < 0.3 and containers:
            b = blocks[int(rng.integers(len(blocks)))]
            b.pop("at")
            b["on"] = containers[int(rng.integers(len(containers)))]["id"]
        elif roll < 0.5:
            bases = [b for b in blocks if b["shape"] == "cuboid"]
            if bases:
                base = bases[0]
                top = next(b for b in blocks if b is not base)
                top.pop("at")
                top["on"] = base["id"]
    return blocks


def _distractors(rng, n: int, taken: list[dict], containers: list[dict] | None = None) -> list[dict]:
    spots = [tuple(o["at"]) for o in taken if "at" in o and o.get("name") == "block"]
    pos = _positions(rng, n, spots, containers)
    out = []
    for i, p in enumerate(pos):
        name, color, shape, size = DISTRACTORS[int(rng.integers(len(DISTRACTORS)))]
        out.append({"id": f"d{i + 1}", "name": name, "color": color, "shape": shape, "size": list(size), "at": list(p)})
    return out


def random_setup(task_type: str, seed: int) -> Setup:
    """A fresh setup for ``task_type`` (one of TASK_TYPES), fully determined by ``seed``."""
    rng = np.random.default_rng([TASK_TYPES.index(task_type), seed])
    if task_type in ("sort_color", "sort_shape"):
        k = int(rng.choice([2, 2, 3]))
        n_cont = k if k == 3 or rng.uniform() < 0.7 else 3
        if task_type == "sort_color":
            values = [str(v) for v in rng.choice(BLOCK_COLORS, size=k, replace=False)]
            counts = [int(rng.integers(1, 4)) for _ in values]
            while sum(counts) > 6:
                counts[int(np.argmax(counts))] -= 1
            labels = [(v, str(rng.choice(["cuboid", "triangular"]))) for v, c in zip(values, counts) for _ in range(c)]
        else:
            values = ["cuboid", "triangular", "cylinder"][:k]
            counts = [int(rng.integers(1, 4)) for _ in values]
            while sum(counts) > 6:
                counts[int(np.argmax(counts))] -= 1
            labels = [(str(rng.choice(BLOCK_COLORS)), v) for v, c in zip(values, counts) for _ in range(c)]
        rng.shuffle(labels)
        containers = _containers(rng, n_cont)
        objs = containers + _blocks(rng, labels, containers, disorder=True)
    elif task_type == "put_away":
        containers = _containers(rng, 1, ("box", "bowl", "bucket"))
        most = 4 if containers[0]["name"] == "box" else 3      # round containers hold fewer
        labels = [(str(rng.choice(BLOCK_COLORS)), str(rng.choice(["cuboid", "triangular"])))
                  for _ in range(int(rng.integers(2, most + 1)))]
        blocks = _blocks(rng, labels, containers, disorder=True)
        objs = containers + blocks + _distractors(rng, int(rng.integers(0, 2)), blocks, containers)
    elif task_type == "sort_size":
        counts = [int(rng.integers(1, 4)) for _ in SIZED]
        while sum(counts) > 5:
            counts[int(np.argmax(counts))] -= 1
        sizes = [v for v, c in zip(SIZED, counts) for _ in range(c)]
        rng.shuffle(sizes)
        containers = _containers(rng, 2)          # three 15 cm boxes hold one 6 cm block each
        pos = _positions(rng, len(sizes), [], containers)
        objs = containers + [{"id": f"b{i + 1}", "name": "block", "color": str(rng.choice(BLOCK_COLORS)),
                              "shape": "cuboid", "size": list(SIZED[v]), "at": list(p)}
                             for i, (v, p) in enumerate(zip(sizes, pos))]
    elif task_type == "clear_table":
        containers = _containers(rng, 1)
        kinds = [CLEARABLE[int(rng.integers(len(CLEARABLE)))] for _ in range(int(rng.integers(2, 5)))]
        pos = _positions(rng, len(kinds), [], containers)
        objs = containers + [{"id": f"o{i + 1}", "name": n, "color": str(rng.choice(CLEAR_COLORS[n])), "shape": sh,
                              "size": list(sz), "at": list(p)} for i, ((n, sh, sz), p) in enumerate(zip(kinds, pos))]
        return Setup(task_type, seed, objs, surface="table")
    elif task_type == "tidy_up":
        containers = _containers(rng, 1)
        labels = ([("red", "cuboid")] * int(rng.integers(1, 3)) + [("green", "cuboid")] * int(rng.integers(2, 4)))
        rng.shuffle(labels)
        objs = containers + _blocks(rng, labels, containers, disorder=False)
    elif task_type == "stack":
        n = int(rng.choice([3, 4, 4]))
        labels = [(str(c), "cuboid") for c in rng.choice(BLOCK_COLORS, size=n, replace=False)]
        blocks = _blocks(rng, labels, [], disorder=True)
        objs = blocks + _distractors(rng, int(rng.integers(0, 2)), blocks)
    else:
        raise ValueError(f"unknown task type {task_type!r}; use one of {', '.join(TASK_TYPES)}")
    return Setup(task_type, seed, objs)


def to_items(setup: Setup | dict) -> list[Item]:
    """Symbolic items for a scene dict (``on`` a container: a free floor slot inside it)."""
    objects = setup.objects if isinstance(setup, Setup) else setup["objects"]
    items: dict[str, Item] = {}
    pending = list(objects)
    for _ in range(len(objects) + 1):
        for o in list(pending):
            size = tuple(o.get("size") or BLOCK_SIZES["cuboid"])
            shape = o.get("shape") or "cuboid"
            if "at" in o:
                items[o["id"]] = Item(o["id"], o["name"], o["color"], shape, "wood", size, tuple(o["at"]), 0.0)
            elif o["on"] in items:
                base = items[o["on"]]
                if base.container:
                    inside = [i for i in items.values() if not i.container and abs(i.z0 - base.floor()) < 1e-9
                              and abs(i.xy[0] - base.xy[0]) < base.size[0] / 2]
                    x = base.xy[0] - base.size[0] / 2 + WALL + size[0] / 2 + 0.004 + 0.06 * len(inside)
                    y = base.xy[1] - base.size[1] / 2 + WALL + size[1] / 2 + 0.004
                    items[o["id"]] = Item(o["id"], o["name"], o["color"], shape, "wood", size, (x, y), base.floor())
                else:
                    items[o["id"]] = Item(o["id"], o["name"], o["color"], shape, "wood", size, base.xy, base.top)
            else:
                continue
            pending.remove(o)
    return list(items.values())


def minimum_moves(task_type: str, objects: list[dict]) -> int:
    """A lower bound on the moves any plan needs, from the setup's truth."""
    blocks = [o for o in objects if o["name"] == "block"]
    boxes = [o["id"] for o in objects if o["name"] in ("box", "bowl", "bucket")]
    home = {o["id"]: o.get("on") if o.get("on") in boxes else None for o in blocks}
    if task_type == "stack":
        above = {o["on"]: o["id"] for o in blocks if o.get("on")}
        best = 1
        for o in blocks:
            if not o.get("on"):
                n, k = 1, o["id"]
                while k in above:
                    k, n = above[k], n + 1
                best = max(best, n)
        return len(blocks) - best
    if task_type == "put_away":
        return min(sum(1 for b in blocks if home[b["id"]] != c) for c in boxes)
    if task_type == "clear_table":
        return sum(1 for o in objects if o["id"] not in boxes and o.get("on") not in boxes)
    if task_type == "tidy_up":
        red = [o for o in blocks if o["color"] == "red"]
        green = [o for o in blocks if o["color"] == "green"]
        return minimum_moves("put_away", red + [o for o in objects if o["id"] in boxes]) + \
            minimum_moves("stack", green)
    attr = {"sort_color": "color", "sort_shape": "shape"}.get(task_type, "size")
    if attr == "size":
        blocks = [{**b, "size": "small" if max(b["size"][:2]) < 0.045 else "large"} for b in blocks]
    values = sorted({b[attr] for b in blocks})
    best = len(blocks)
    for perm in permutations(boxes, len(values)):
        where = dict(zip(values, perm))
        best = min(best, sum(1 for b in blocks if home[b["id"]] != where[b[attr]]))
    return best
