"""A symbolic tabletop for plan-level checks: known labels and boxes, no pixels.

It renders itself as a ``Percept`` (points sampled on each object's faces, one-hot labels,
segments numbered in a shuffled order every frame so nothing may rely on keys across frames)
and applies ``Move``s geometrically (into a free spot of a container, onto an object, onto a
free floor spot). It exercises inference, planning, ordering and replay without the
simulator; the simulator path (``tasks.generalisation --level sim``) uses the real skills and
perception instead.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from perception.records import Percept, PerceivedObject
from tasks.facts import FALLBACK_CONTAINER_NAMES, WorldFacts
from tasks.planner import Move
from tasks.replay import StepOutcome

WALL = 0.01                       # container wall and floor thickness (m)
WORKSPACE = (-0.30, 0.30, 0.50, 0.92)


@dataclass(frozen=True)
class Item:
    """One object: labels, size (x, y, z extents), footprint centre and bottom height."""

    id: str
    name: str
    color: str
    shape: str = "cuboid"
    material: str = "wood"
    size: tuple[float, float, float] = (0.05, 0.05, 0.05)
    xy: tuple[float, float] = (0.0, 0.7)
    z0: float = 0.0

    @property
    def container(self) -> bool:
        return self.name in FALLBACK_CONTAINER_NAMES

    @property
    def top(self) -> float:
        return self.z0 + self.size[2]

    def floor(self) -> float:
        return self.z0 + WALL


def _face_points(item: Item, step: float = 0.01) -> np.ndarray:
    sx, sy, sz = item.size
    x, y = item.xy
    xs = np.arange(-sx / 2, sx / 2 + 1e-9, step)
    ys = np.arange(-sy / 2, sy / 2 + 1e-9, step)
    zs = np.arange(0.0, sz + 1e-9, step)
    gx, gy = np.meshgrid(xs, ys)
    pts = []
    top_z = WALL if item.container else sz        # an open container shows its floor
    pts.append(np.c_[gx.ravel(), gy.ravel(), np.full(gx.size, top_z)])
    for zz in zs:                                  # the four side walls
        pts.append(np.c_[xs, np.full(xs.size, -sy / 2), np.full(xs.size, zz)])
        pts.append(np.c_[xs, np.full(xs.size, sy / 2), np.full(xs.size, zz)])
        pts.append(np.c_[np.full(ys.size, -sx / 2), ys, np.full(ys.size, zz)])
        pts.append(np.c_[np.full(ys.size, sx / 2), ys, np.full(ys.size, zz)])
    out = np.vstack(pts)
    return out + np.array([x, y, item.z0])


class SymbolicWorld:
    """Items on the floor, in containers or stacked; ``percept()`` and ``apply(move)``."""

    def __init__(self, items: list[Item], seed: int = 0) -> None:
        self.items = {i.id: i for i in items}
        self.rng = np.random.default_rng(seed)
        self.moves = 0

    def percept(self) -> Percept:
        order = list(self.items)
        self.rng.shuffle(order)
        objs = []
        for seg, iid in enumerate(order):
            it = self.items[iid]
            pts = _face_points(it)
            labels = {"name": {it.name: 0.9}, "color": {it.color: 0.9}, "shape": {it.shape: 0.9},
                      "material": {it.material: 0.9}}
            objs.append(PerceivedObject(
                segment=seg, centroid=pts.mean(axis=0), height=it.top, width=max(it.size[:2]),
                volume=float(np.prod(it.size)), points=pts, colors=np.zeros((len(pts), 3), np.uint8),
                top=np.array([*it.xy, it.top]), labels=labels, id=it.id))
        return Percept(objs)

    def on_top_of(self, iid: str) -> list[str]:
        it = self.items[iid]
        return [o.id for o in self.items.values() if o.id != iid and abs(o.z0 - it.top) < 1e-6
                and np.hypot(o.xy[0] - it.xy[0], o.xy[1] - it.xy[1]) < 0.02]

    def _free(self, item: Item, region: tuple[float, float, float, float], z: float,
              ignore: str | None = None) -> tuple[float, float] | None:
        """First spot (row by row, 1 cm grid) in ``region`` where ``item`` at height ``z`` hits nothing."""
        x0, x1, y0, y1 = region
        half = max(item.size[:2]) / 2 + 0.004
        others = [o for o in self.items.values()
                  if o.id not in (item.id, ignore) and o.top > z + 1e-6 and o.z0 < z + item.size[2] - 1e-6]
        for y in np.arange(y0 + half, y1 - half + 1e-9, 0.01):
            for x in np.arange(x0 + half, x1 - half + 1e-9, 0.01):
                if all(abs(o.xy[0] - x) >= half + max(o.size[:2]) / 2 or abs(o.xy[1] - y) >= half + max(o.size[:2]) / 2
                       for o in others):
                    return float(x), float(y)
        return None

    @staticmethod
    def _inner(c: Item) -> tuple[float, float, float, float]:
        return (c.xy[0] - c.size[0] / 2 + WALL, c.xy[0] + c.size[0] / 2 - WALL,
                c.xy[1] - c.size[1] / 2 + WALL, c.xy[1] + c.size[1] / 2 - WALL)

    def apply(self, move: Move, facts: WorldFacts) -> StepOutcome:
        """Carry out one move found by perception (keys mapped through the facts' scene ids)."""
        iid = facts.get(move.obj).scene_id
        item = self.items[iid]
        if self.on_top_of(iid):
            return StepOutcome(False, f"{iid} is not clear: {', '.join(self.on_top_of(iid))} on it")
        if move.dest_kind == "on":
            dest = self.items[facts.get(move.dest).scene_id]
            if self.on_top_of(dest.id):
                return StepOutcome(False, f"{dest.id} is not clear")
            new = replace(item, xy=dest.xy, z0=dest.top)
        elif move.dest_kind == "in":
            dest = self.items[facts.get(move.dest).scene_id]
            spot = self._free(item, self._inner(dest), dest.floor(), ignore=dest.id)
            if spot is None:
                return StepOutcome(False, f"no room in {dest.id}")
            new = replace(item, xy=spot, z0=dest.floor())
        else:
            spot = self._free(item, WORKSPACE, 0.0)
            if spot is None:
                return StepOutcome(False, "no free floor spot")
            new = replace(item, xy=spot, z0=0.0)
        self.items[iid] = new
        self.moves += 1
        return StepOutcome(True)
