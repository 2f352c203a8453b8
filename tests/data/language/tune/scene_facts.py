"""Print the facts of every tuning scene (positions, sizes, supports, contents, footprint gaps).

Run from the repository root: .venv/bin/python tests/data/language/tune/scene_facts.py
Used only to check the corpus by hand; it reads robot/scene.py, nothing of the parser.
"""
from __future__ import annotations

import itertools
import sys
from pathlib import Path

import numpy as np

from robot.catalogue import NAMES
from robot.scene import footprint, load_scene, placements

HERE = Path(__file__).resolve().parent


def poly_gap(a: np.ndarray, b: np.ndarray) -> float:
    """Smallest distance between the edges of two non-overlapping convex polygons."""
    def seg_d(p, q0, q1):
        d = q1 - q0
        t = np.clip(np.dot(p - q0, d) / np.dot(d, d), 0, 1)
        return np.linalg.norm(p - (q0 + t * d))
    best = np.inf
    for P, Q in ((a, b), (b, a)):
        for p in P:
            for i in range(len(Q)):
                best = min(best, seg_d(p, Q[i], Q[(i + 1) % len(Q)]))
    return float(best)


def facts(path: Path) -> dict:
    s = load_scene(path)
    pl = placements(s)
    ids = {o.id: o for o in s.objects}
    out = {}
    for o in s.objects:
        _, shape, size = o.resolved()
        pos = np.array(pl[o.id].position)
        base = ids[o.on] if o.on else None
        out[o.id] = dict(
            id=o.id, name=o.name, color=o.color, shape=shape, size=np.array(size), pos=pos,
            xy=pos[:2], top=pos[2] + size[2] - s.surface_z, on=o.on,
            inside=o.on if base is not None and NAMES[base.name].container else None,
            stacked_on=o.on if base is not None and not NAMES[base.name].container else None,
            floor=o.at is not None, volume=float(np.prod(size)))
    for o in out.values():
        o["under"] = [p["id"] for p in out.values() if p["stacked_on"] == o["id"]]
        o["contents"] = [p["id"] for p in out.values() if p["inside"] == o["id"]]
    ground = [o for o in s.objects if o.at is not None]
    gaps = {(a.id, b.id): poly_gap(footprint(a), footprint(b)) for a, b in itertools.combinations(ground, 2)}
    return dict(objects=out, gaps=gaps, spec=s)


def main(argv):
    files = [Path(a) for a in argv] or sorted((HERE / "scenes").glob("*.yaml"))
    for f in files:
        F = facts(f)
        print(f"== {f.name}")
        for o in sorted(F["objects"].values(), key=lambda o: o["xy"][0]):
            extra = []
            if o["stacked_on"]: extra.append(f"on {o['stacked_on']}")
            if o["inside"]: extra.append(f"in {o['inside']}")
            if o["contents"]: extra.append(f"holds {o['contents']}")
            print(f"  {o['id']:4s} {o['color']:>11s} {o['name']:7s} x={o['xy'][0]:+.3f} y={o['xy'][1]:.3f} "
                  f"top={o['top']:.3f} size={np.round(o['size'], 3).tolist()} {' '.join(extra)}")
        (a, b), g = min(F["gaps"].items(), key=lambda kv: kv[1])
        print(f"  smallest footprint gap: {g * 100:.1f} cm ({a}-{b})")
        assert g >= 0.06 - 1e-9, f"{f.name}: {a}-{b} only {g * 100:.1f} cm apart"


if __name__ == "__main__":
    main(sys.argv[1:])
