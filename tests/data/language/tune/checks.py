"""Geometric helpers used by build_corpus.py to check each hand-written answer against the scene.

Every function works on the facts of one scene (scene_facts.facts()["objects"]) and raises
AssertionError when the layout would make the answer a near tie, so a corpus entry is only
written when the scene supports it clearly. Robot frame throughout: x to the robot's right,
y away from the robot; the speaker's left is +x and "closest to the speaker" is largest y.
"""
from __future__ import annotations

import numpy as np

GAP = 0.08          # m, minimum gap along the direction an ordinal / superlative counts
NEAR_MARGIN = 0.025  # m, the nearest candidate must beat the runner-up by this much


class Amb(tuple):
    """An ambiguous answer: a person would ask which of these."""


class Any(tuple):
    """An indefinite answer: any ``count`` of these."""

    count = 1


def amb(*ids):
    return Amb(sorted(ids))


def any_of(ids, count=1):
    a = Any(sorted(ids))
    a.count = count
    return a


REFUSE = "REFUSE"


def sel(S, name=None, color=None, where=None, floor=None):
    """Ids of objects matching name (str or tuple), color, a predicate and floor-ness."""
    out = []
    for i, o in S.items():
        if name is not None and o["name"] not in ((name,) if isinstance(name, str) else name):
            continue
        if color is not None and o["color"] != color:
            continue
        if floor is not None and o["floor"] != floor:
            continue
        if where is not None and not where(o):
            continue
        out.append(i)
    return out


KEYS = {
    "left": (lambda o: o["xy"][0], False, "pos"),       # robot's left first
    "right": (lambda o: o["xy"][0], True, "pos"),
    "near": (lambda o: o["xy"][1], False, "pos"),       # nearest the robot first
    "far": (lambda o: o["xy"][1], True, "pos"),
    "tall": (lambda o: o["top"], True, "height"),
    "short": (lambda o: o["top"], False, "height"),
    "big": (lambda o: o["volume"], True, "volume"),
    "small": (lambda o: o["volume"], False, "volume"),
    "wide": (lambda o: max(o["size"][0], o["size"][1]), True, "height"),
    "high": (lambda o: o["pos"][2], True, "height"),    # bottom height: higher up a stack
    "low": (lambda o: o["pos"][2], False, "height"),
}


def _separated(a, b, kind):
    if kind == "pos":
        return abs(a - b) >= GAP - 1e-9
    if kind == "height":
        return abs(a - b) >= 0.015 - 1e-9
    return max(a, b) / min(a, b) >= 1.4


def order(S, ids, key):
    f, rev, _ = KEYS[key]
    return sorted(ids, key=lambda i: f(S[i]), reverse=rev)


def nth(S, ids, key, k):
    """The k-th (1-based, negative from the end) of ids in the key's order, clearly separated."""
    f, _, kind = KEYS[key]
    L = order(S, ids, key)
    if k < 0:
        k = len(L) + 1 + k
    if not 1 <= k <= len(L):
        return REFUSE
    v = [f(S[i]) for i in L]
    j = k - 1
    if j > 0:
        assert _separated(v[j], v[j - 1], kind), (key, L[j], L[j - 1])
    if j + 1 < len(L):
        assert _separated(v[j], v[j + 1], kind), (key, L[j], L[j + 1])
    return L[j]


def first(S, ids, key):
    return nth(S, ids, key, 1)


def middle(S, ids, key="left"):
    """Middle of an odd row (clear gaps either side), or the two middle ones of an even row."""
    f, _, kind = KEYS[key]
    L = order(S, ids, key)
    n = len(L)
    if n % 2 == 1:
        return nth(S, ids, key, n // 2 + 1)
    return amb(L[n // 2 - 1], L[n // 2])


def between(S, a, b, ids=None, width=0.06):
    """Objects whose centre lies between a and b: projection 15-85 % along a-b, at most
    ``width`` off the line. Returns one id, an Amb of several, or REFUSE."""
    pa, pb = S[a]["xy"], S[b]["xy"]
    d = pb - pa
    L = np.linalg.norm(d)
    out = []
    for i in (ids if ids is not None else S):
        if i in (a, b):
            continue
        q = S[i]["xy"] - pa
        t = float(np.dot(q, d) / L**2)
        off = abs(float(d[0] * q[1] - d[1] * q[0]) / L)
        if 0.15 < t < 0.85 and off <= width:
            out.append(i)
    # near-misses would make the answer disputable
    for i in (ids if ids is not None else S):
        if i in (a, b) or i in out:
            continue
        q = S[i]["xy"] - pa
        t = float(np.dot(q, d) / L**2)
        off = abs(float(d[0] * q[1] - d[1] * q[0]) / L)
        assert not (0.05 < t < 0.95 and off <= width + 0.04), ("near miss between", a, b, i)
    if not out:
        return REFUSE
    return out[0] if len(out) == 1 else amb(*out)


def dist(S, a, b):
    return float(np.linalg.norm(S[a]["xy"] - S[b]["xy"]))


def nearest(S, ref, ids, far=False):
    """Candidate nearest to (or farthest from) ref, beating the runner-up by NEAR_MARGIN."""
    c = [i for i in ids if i != ref]
    c.sort(key=lambda i: dist(S, ref, i), reverse=far)
    if len(c) > 1:
        assert abs(dist(S, ref, c[0]) - dist(S, ref, c[1])) >= NEAR_MARGIN, (ref, c[0], c[1])
    return c[0]


def robot_dist(S, i):
    return float(np.linalg.norm(S[i]["xy"]))


def on_top_of(S, i):
    """What is stacked directly on i (None if nothing)."""
    u = S[i]["under"]
    return u[0] if u else None


def below(S, i):
    return S[i]["stacked_on"]


def inside(S, c):
    return S[c]["contents"]


def stack_of(S, i):
    """All blocks of the stack i belongs to, bottom first."""
    b = i
    while S[b]["stacked_on"]:
        b = S[b]["stacked_on"]
    out = [b]
    while S[out[-1]]["under"]:
        out.append(S[out[-1]]["under"][0])
    return out


def one(ids):
    """The unique id of a list, an Amb of several, or REFUSE for none."""
    ids = list(ids)
    if not ids:
        return REFUSE
    return ids[0] if len(ids) == 1 else amb(*ids)
