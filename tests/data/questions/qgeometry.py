"""Scene facts and geometric checks shared by the question corpora (tune/ and heldout/).

Each corpus's build_corpus.py writes its questions by hand and, next to every expected answer,
calls one of the functions below on the scene file's coordinates; the build stops when the two
disagree or when the layout makes the answer a near tie (an AssertionError naming the objects).
Only robot/scene.py and robot/catalogue.py are used (positions, sizes, supports, contents); the
question answering code is never read nor run.

Conventions (robot frame unless a function says ``frame="speaker"``): x to the robot's right,
y away from the robot. "left" = smaller x, "right" = larger x, "in front of" = smaller y,
"behind" = larger y. The speaker stands across the table facing the robot, so "my left" = larger
x and "closer to me" = larger y. Size = volume (x * y * z extents).

Run ``.venv/bin/python tests/data/questions/qgeometry.py SCENE.yaml...`` to print a scene's facts.
"""
from __future__ import annotations

import itertools
import math
import sys
from pathlib import Path

import numpy as np

from robot.catalogue import NAMES
from robot.scene import footprint, load_scene, placements

REFUSE = "REFUSE"
FRUIT = ("apple", "banana", "orange", "pear")
MIN_FLOOR_GAP = 0.06            # m between footprint edges on the floor
ROBOT_XY = np.array([0.0, 0.0])         # robot base (world frame); the workspace is y 0.5 .. 0.92
SPEAKER_XY = np.array([0.0, 1.30])      # a person standing across the table, facing the robot

# directional relations ("left of", "behind" ...): angle from the direction's axis
REL_MAX_DEG = 60.0              # within 60 degrees and >= 4 cm along the axis: counts
REL_BAND_DEG = 72.0             # 60..72 degrees: disputable, the build refuses the question
REL_MIN_ALONG = 0.04
REL_BAND_ALONG = 0.015
REL_STRICT_DEG = 35.0           # at least one candidate this close to the axis (a strict reader agrees)
NEXT_GAP = 0.13                 # "next to": footprint gap <= 13 cm
NEXT_BAND = 0.17                # 13..17 cm: disputable
# "directly / right in front of ...": a narrower cone
DIRECT_MAX_DEG, DIRECT_BAND_DEG, DIRECT_STRICT_DEG = 30.0, 45.0, 20.0
VOLUME_RATIO = 1.4              # "bigger"/"smaller" need a 1.4x volume ratio
HEIGHT_DIFF = 0.015             # "taller"/"shorter" need 1.5 cm of own height
CLOSER_DY = 0.05                # "closer to me/you": 5 cm in y and 4 cm in distance
CLOSER_DD = 0.04


# --------------------------------------------------------------------------------- facts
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
    """id -> dict of an object's facts; also checks the corpus layout rules of the scene."""
    s = load_scene(path)
    pl = placements(s)
    ids = {o.id: o for o in s.objects}
    out = {}
    for o in s.objects:
        material, shape, size = o.resolved()
        pos = np.array(pl[o.id].position)
        base = ids[o.on] if o.on else None
        out[o.id] = dict(
            id=o.id, name=o.name, color=o.color, material=material, shape=shape, size=np.array(size),
            pos=pos, xy=pos[:2], height=float(size[2]), top=float(pos[2] + size[2] - s.surface_z),
            on=o.on, inside=o.on if base is not None and NAMES[base.name].container else None,
            stacked_on=o.on if base is not None and not NAMES[base.name].container else None,
            floor=o.at is not None, container=NAMES[o.name].container, volume=float(np.prod(size)),
            yaw_deg=o.yaw_deg)
    for o in out.values():
        o["under"] = [p["id"] for p in out.values() if p["stacked_on"] == o["id"]]   # stacked on o
        o["contents"] = [p["id"] for p in out.values() if p["inside"] == o["id"]]
        r = o
        while r["on"] is not None:
            r = out[r["on"]]
        o["root"] = r["id"]
    for o in out.values():
        o["anchor"] = np.array(out[o["root"]]["xy"])
    # layout rules of the corpus
    ground = [o for o in s.objects if o.at is not None]
    for a, b in itertools.combinations(ground, 2):
        g = poly_gap(footprint(a), footprint(b))
        assert g >= MIN_FLOOR_GAP - 1e-9, f"{path.name}: {a.id}-{b.id} only {g * 100:.1f} cm apart"
    for o in out.values():
        if o["stacked_on"]:
            assert not (o["name"] == "block" and out[o["stacked_on"]]["name"] == "block"
                        and o["color"] == out[o["stacked_on"]]["color"]), f"{path.name}: same-coloured stack {o['id']}"
        if o["contents"]:
            cols = [out[i]["color"] for i in o["contents"]]
            assert len(cols) == len(set(cols)), f"{path.name}: two same-coloured objects in {o['id']}"
    assert not s.warnings, (path.name, s.warnings)
    return out


def load_scenes(folder: Path) -> dict:
    return {p.name: facts(p) for p in sorted(folder.glob("*.yaml"))}


# ------------------------------------------------------------------------------ selection
def sel(S, name=None, color=None, material=None, shape=None, where=None):
    """Ids matching every given label (name may be a tuple of names) and predicate."""
    out = []
    for i, o in S.items():
        if name is not None and o["name"] not in ((name,) if isinstance(name, str) else name):
            continue
        if color is not None and o["color"] != color:
            continue
        if material is not None and o["material"] != material:
            continue
        if shape is not None and o["shape"] != shape:
            continue
        if where is not None and not where(o):
            continue
        out.append(i)
    return out


def the(S, *args, **kw):
    """The one object fitting the description (AssertionError if none or several)."""
    ids = sel(S, *args, **kw)
    assert len(ids) == 1, ("not unique", args, kw, ids)
    return ids[0]


def none_of(S, *args, **kw):
    """REFUSE: checks that nothing in the scene fits the description."""
    ids = sel(S, *args, **kw)
    assert not ids, ("expected no such object", args, kw, ids)
    return REFUSE


def extreme(S, ids, key, biggest=True):
    """The id with the largest (or smallest) key, clearly ahead of the runner-up."""
    f = {"volume": lambda o: o["volume"], "height": lambda o: o["height"], "x": lambda o: o["anchor"][0],
         "y": lambda o: o["anchor"][1]}[key]
    L = sorted(ids, key=lambda i: f(S[i]), reverse=biggest)
    if len(L) > 1:
        a, b = f(S[L[0]]), f(S[L[1]])
        if key == "volume":
            assert max(a, b) / min(a, b) >= VOLUME_RATIO, ("volume tie", L[:2])
        elif key == "height":
            assert abs(a - b) >= HEIGHT_DIFF, ("height tie", L[:2])
        else:
            assert abs(a - b) >= 0.08, ("position tie", L[:2])
    return L[0]


# ------------------------------------------------------------------------------- answers
def contents(S, c):
    assert S[c]["container"], (c, "is not a container")
    return sorted(S[c]["contents"])


def on_top(S, i):
    """What rests directly on i (a list of at most one)."""
    return list(S[i]["under"])


def stack(S, i):
    """The stack i belongs to, bottom first."""
    b = S[i]["root"]
    out = [b]
    while S[out[-1]]["under"]:
        out.append(S[out[-1]]["under"][0])
    return out


def top_of_stack(S, i):
    st = stack(S, i)
    assert len(st) >= 2, (i, "is not in a stack")
    return st[-1]


def stacks(S):
    """Bottoms of stacks of two or more objects."""
    return [i for i, o in S.items() if o["floor"] and o["under"]]


def container_of(S, i):
    c = S[i]["inside"]
    assert c is not None, (i, "is not in a container")
    return c


def attribute(S, i, kind):
    if kind == "size":
        same = [j for j in sel(S, S[i]["name"]) if j != i]
        assert same, (i, "size needs another object of the same name")
        v = S[i]["volume"]
        if all(v / S[j]["volume"] >= VOLUME_RATIO for j in same):
            return "big"
        if all(S[j]["volume"] / v >= VOLUME_RATIO for j in same):
            return "small"
        raise AssertionError(("size not clear", i, same))
    return S[i][kind]


def everything(S):
    return sorted(S)


def group(S, i):
    """Objects sharing i's floor position: its stack or container and their contents."""
    r = S[i]["root"]
    return [j for j in S if S[j]["root"] == r]


# -------------------------------------------------------------------------------- compare
def bigger(S, a, b):
    va, vb = S[a]["volume"], S[b]["volume"]
    assert max(va, vb) / min(va, vb) >= VOLUME_RATIO, ("volume tie", a, b, va, vb)
    return va > vb


def taller(S, a, b):
    ha, hb = S[a]["height"], S[b]["height"]
    assert abs(ha - hb) >= HEIGHT_DIFF, ("height tie", a, b, ha, hb)
    return ha > hb


def closer(S, a, b, to="speaker"):
    """Is a closer than b to the speaker (largest y) or to the robot (smallest y)?"""
    p = SPEAKER_XY if to == "speaker" else ROBOT_XY
    ya, yb = S[a]["anchor"][1], S[b]["anchor"][1]
    da, db = np.linalg.norm(S[a]["anchor"] - p), np.linalg.norm(S[b]["anchor"] - p)
    assert abs(ya - yb) >= CLOSER_DY and abs(da - db) >= CLOSER_DD, ("distance tie", a, b)
    by_y = ya > yb if to == "speaker" else ya < yb
    assert by_y == (da < db), ("y and distance disagree", a, b)
    return bool(da < db)


def same_color(S, a, b):
    return S[a]["color"] == S[b]["color"]


# ------------------------------------------------------------------------------ relations
AXES = {"left": (-1.0, 0.0), "right": (1.0, 0.0), "front": (0.0, -1.0), "behind": (0.0, 1.0)}
SPEAKER_FLIP = {"left": "right", "right": "left", "front": "behind", "behind": "front"}


def _along_angle(S, ref, i, direction):
    u = np.array(AXES[direction])
    v = S[i]["anchor"] - S[ref]["anchor"]
    along = float(v @ u)
    perp = abs(float(v[0] * u[1] - v[1] * u[0]))
    return along, math.degrees(math.atan2(perp, along))


def related(S, ref, direction, frame="robot", pool=None, direct=False):
    """Objects in ``direction`` of ref (its floor position), as a lenient list: within 60 degrees
    of the axis and >= 4 cm along it, with the stacks and contents of those. The build stops when
    an object is disputable (60-72 degrees, or 1.5-4 cm along the axis), or when no candidate
    lies within 35 degrees (a strict reader would answer "nothing"). ``direct`` ("directly /
    right behind"): within 30 degrees, 30-45 disputable, one candidate within 20 degrees."""
    if frame == "speaker":
        direction = SPEAKER_FLIP[direction]
    max_deg, band_deg, strict_deg = ((DIRECT_MAX_DEG, DIRECT_BAND_DEG, DIRECT_STRICT_DEG) if direct
                                     else (REL_MAX_DEG, REL_BAND_DEG, REL_STRICT_DEG))
    mine = set(group(S, ref))
    pool = [i for i in (pool if pool is not None else S) if i not in mine]
    out, strict = [], False
    for i in pool:
        along, ang = _along_angle(S, ref, i, direction)
        if along >= REL_MIN_ALONG and ang <= max_deg:
            out.append(i)
            strict |= ang <= strict_deg
        else:
            assert not (along > REL_BAND_ALONG and ang <= band_deg), (
                "disputable", ref, direction, i, round(along, 3), round(ang, 1))
    if out:
        assert strict, ("no candidate close to the axis", ref, direction, out)
    return sorted(out)


def nothing_in(S, ref, direction, frame="robot"):
    """[]: checks that nothing at all lies in that half-plane (>= 1.5 cm, within 80 degrees)."""
    if frame == "speaker":
        direction = SPEAKER_FLIP[direction]
    mine = set(group(S, ref))
    for i in S:
        if i in mine:
            continue
        along, ang = _along_angle(S, ref, i, direction)
        assert not (along > REL_BAND_ALONG and ang <= 80.0), ("something is there", ref, direction, i)
    return []


def is_related(S, a, ref, direction, frame="robot"):
    """Yes/no: is a in ``direction`` of ref? Clear yes (within 60 degrees) or clear no (the
    opposite half-plane or more than 75 degrees off), else the build stops."""
    if frame == "speaker":
        direction = SPEAKER_FLIP[direction]
    along, ang = _along_angle(S, ref, a, direction)
    if along >= REL_MIN_ALONG and ang <= REL_MAX_DEG:
        return True
    assert along <= -REL_MIN_ALONG or ang >= 75.0, ("disputable", a, ref, direction, round(along, 3), round(ang, 1))
    return False


def next_to(S, ref, pool=None):
    """Objects whose floor footprint is within 10 cm of ref's (with their stacks and contents);
    nothing may sit 10-15 cm away."""
    mine = set(group(S, ref))
    fp = {}
    r = S[ref]["root"]
    out = []
    for i in (pool if pool is not None else S):
        if i in mine:
            continue
        g = _root_gap(S, r, S[i]["root"], fp)
        if g <= NEXT_GAP:
            out.append(i)
        else:
            assert g >= NEXT_BAND, ("disputable next to", ref, i, round(g, 3))
    assert out, ("nothing next to", ref)
    return sorted(out)


def _root_gap(S, a, b, cache):
    key = (a, b)
    if key not in cache:
        cache[key] = poly_gap(_fp(S, a), _fp(S, b))
    return cache[key]


def _fp(S, i):
    """Footprint polygon of a floor object from its facts."""
    o = S[i]
    from robot.scene import ObjectSpec
    spec = ObjectSpec(id=i, name=o["name"], color=o["color"], material=o["material"], shape=o["shape"],
                      size=tuple(o["size"]), at=tuple(o["xy"]), yaw_deg=o.get("yaw_deg", 0.0))
    return footprint(spec)


def between(S, a, b, width=0.06):
    """Floor objects (with their stacks/contents) whose position lies between a and b: projection
    15-85 % along a-b and at most ``width`` off the line; near misses stop the build."""
    pa, pb = S[a]["anchor"], S[b]["anchor"]
    d = pb - pa
    L = np.linalg.norm(d)
    skip = set(group(S, a)) | set(group(S, b))
    out = []
    for i in S:
        if i in skip:
            continue
        q = S[i]["anchor"] - pa
        t = float(np.dot(q, d) / L ** 2)
        off = abs(float(d[0] * q[1] - d[1] * q[0]) / L)
        if 0.15 < t < 0.85 and off <= width:
            out.append(i)
        else:
            assert not (0.05 < t < 0.95 and off <= width + 0.04), ("near miss between", a, b, i)
    return sorted(out)


# --------------------------------------------------------------------------------- holding
def holdable(S, i):
    """The robot can be holding i: a floor object with nothing on it, or the top of a stack,
    and not a container with something inside."""
    o = S[i]
    ok = not o["under"] and not o["contents"] and (o["floor"] or o["stacked_on"])
    assert ok, (i, "cannot be the held object")
    return i


def describe(path: Path) -> None:
    S = facts(path)
    print(f"== {path.name}")
    for o in sorted(S.values(), key=lambda o: (o["root"] != o["id"], o["anchor"][0])):
        extra = []
        if o["stacked_on"]:
            extra.append(f"on {o['stacked_on']}")
        if o["inside"]:
            extra.append(f"in {o['inside']}")
        if o["contents"]:
            extra.append(f"holds {o['contents']}")
        print(f"  {o['id']:4s} {o['color']:>11s} {o['material']:8s} {o['shape']:10s} {o['name']:7s} "
              f"x={o['xy'][0]:+.3f} y={o['xy'][1]:.3f} h={o['height']:.3f} top={o['top']:.3f} "
              f"vol={o['volume'] * 1e6:.0f}cm3 {' '.join(extra)}")
    floor = [i for i in S if S[i]["floor"]]
    gaps = sorted((poly_gap(_fp(S, a), _fp(S, b)), a, b) for a, b in itertools.combinations(floor, 2))
    print("  smallest gaps:", ", ".join(f"{a}-{b} {g * 100:.1f}" for g, a, b in gaps[:4]))


if __name__ == "__main__":
    for arg in sys.argv[1:]:
        describe(Path(arg))
