"""Write expressions.yaml of the tuning corpus and check every hand-written answer.

Each entry below is written by hand (sentence + expected answer). Next to most answers sits a
check computed from the scene geometry (checks.py over scene_facts.py); the build stops when
the two disagree or when the layout makes the answer a near tie. Run from the repository root:

    .venv/bin/python tests/data/language/tune/build_corpus.py

Nothing here reads or runs the parser.
"""
from __future__ import annotations

import collections
import json
import re
import sys
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from checks import (REFUSE, Amb, Any, amb, any_of, between, first, inside, middle, nearest, nth,  # noqa: E402
                    on_top_of, one, order, robot_dist, sel, stack_of)
from scene_facts import facts  # noqa: E402

SCENES = {p.stem: facts(p)["objects"] for p in sorted((HERE / "scenes").glob("*.yaml"))}
R, ST, BX, PR, CL, CO, GR, KI = (SCENES[k] for k in
                                 ("rows", "stacks", "boxes", "pairs", "clutter", "column", "groups", "kitchen"))
ENTRIES: list[dict] = []
UNSET = object()


def norm(a):
    if isinstance(a, Any):
        return ("any", tuple(sorted(a)), a.count)
    if isinstance(a, Amb):
        return ("amb", tuple(sorted(a)))
    if isinstance(a, (list, set)):
        return ("set", tuple(sorted(a)))
    return ("one", a)


def e(scene, construction, say, answer, chk=UNSET, previous=None):
    S = SCENES[scene]
    ids = [answer] if isinstance(answer, str) and answer != REFUSE else list(answer) if answer != REFUSE else []
    for i in ids + ([previous] if previous else []):
        assert i in S, (scene, say, i)
    if chk is not UNSET:
        assert norm(chk) == norm(answer), f"{scene}: {say!r}: written {answer!r}, geometry says {chk!r}"
    ENTRIES.append(dict(scene=scene, construction=construction, say=say, answer=answer, checked=chk is not UNSET,
                        previous=previous))


def blocks(S, **kw):
    return sel(S, "block", **kw)


def row(S, lo, hi, ids=None, floor=True):
    return [i for i in (ids if ids is not None else sel(S, floor=floor)) if lo <= S[i]["xy"][1] <= hi]


def left_of(S, x, ids):
    return [i for i in ids if S[i]["xy"][0] < x]


def right_of(S, x, ids):
    return [i for i in ids if S[i]["xy"][0] > x]


FRUIT = ("apple", "banana", "pear", "orange")
R_FRONT, R_BACK = row(R, 0.5, 0.7), row(R, 0.7, 0.95)
R_RED = blocks(R, color="red")
CO_B = blocks(CO)
GR_L, GR_R = left_of(GR, -0.05, blocks(GR)), right_of(GR, 0.05, blocks(GR))
CL_FRONT, CL_MID, CL_BACK = row(CL, 0.5, 0.6), row(CL, 0.65, 0.78), row(CL, 0.82, 0.95)
KI_FRONT, KI_BACK = row(KI, 0.5, 0.65), row(KI, 0.75, 0.95)
PR_MID = row(PR, 0.65, 0.78)
ST_TALL = stack_of(ST, "a1")
ST_BASES = [i for i in blocks(ST, floor=True) if ST[i]["under"]]


def tops_of(S, ids):
    return [on_top_of(S, i) for i in ids if on_top_of(S, i)]


def unders_of(S, ids):
    return [S[i]["stacked_on"] for i in ids if S[i]["stacked_on"]]


def near_point(S, ids, x, y):
    import numpy as np
    d = sorted((float(np.hypot(S[i]["xy"][0] - x, S[i]["xy"][1] - y)), i) for i in ids)
    assert d[1][0] - d[0][0] >= 0.025, d[:2]
    return d[0][1]


# ----------------------------------------------------------------------------------- ordinal
c = "ordinal"
e("rows", c, "pick up the second block from the left", "k1", nth(R, blocks(R), "left", 2))
e("rows", c, "the third block from the right", "f3", nth(R, blocks(R), "right", 3))
e("rows", c, "grab the second block from the left in the front row", "f2", nth(R, R_FRONT, "left", 2))
e("rows", c, "pick up the second block in the back row", "k2", nth(R, R_BACK, "left", 2))
e("rows", c, "take the last block on the right in the front row", "f4", nth(R, R_FRONT, "left", -1))
e("rows", c, "the second red block from the right", "k2", nth(R, R_RED, "right", 2))
e("rows", c, "pick up the block third from the left", "f2", nth(R, blocks(R), "left", 3))
e("rows", c, "grab the 2nd blue block from the left", "f2", nth(R, blocks(R, color="blue"), "left", 2))
e("rows", c, "grab the fourth block from the left", "k2", nth(R, blocks(R), "left", 4))
e("rows", c, "the first block in the front row", "f1", nth(R, R_FRONT, "left", 1))
e("rows", c, "hand me the fifth block counting from the left", "f3", nth(R, blocks(R), "left", 5))
e("rows", c, "the eighth block from the left", REFUSE, nth(R, blocks(R), "left", 8))
e("rows", c, "in the back row, the third block from the right", "k1", nth(R, R_BACK, "right", 3))
e("column", c, "give me the third nearest block", "c3", nth(CO, CO_B, "near", 3))
e("column", c, "pick up the second nearest block", "c2", nth(CO, CO_B, "near", 2))
e("column", c, "the last block in the column", "c4", nth(CO, CO_B, "near", -1))
e("column", c, "grab the first block of the column", "c1", nth(CO, CO_B, "near", 1))
e("column", c, "take the second green block counting from you", "c3", nth(CO, blocks(CO, color="green"), "near", 2))
e("column", c, "hand me the second farthest block", "c3", nth(CO, CO_B, "far", 2))
e("column", c, "the fifth nearest block", REFUSE, nth(CO, CO_B, "near", 5))
e("pairs", c, "get me the 2nd largest box", "x2", nth(PR, sel(PR, "box"), "big", 2))
e("pairs", c, "pick up the second tallest block", "k1", nth(PR, blocks(PR), "tall", 2))
e("pairs", c, "the second biggest cup", "c2", nth(PR, sel(PR, "cup"), "big", 2))
e("clutter", c, "bring me the second object from the left in the back row", "o10", nth(CL, CL_BACK, "left", 2))
e("clutter", c, "grab the third thing from the left in the front row", "o3", nth(CL, CL_FRONT, "left", 3))
e("clutter", c, "the second fruit from the right", "o6", nth(CL, sel(CL, FRUIT), "right", 2))
e("stacks", c, "lift the second block from the top of the tall stack", "a2", nth(ST, ST_TALL, "high", 2))
e("stacks", c, "take the third block from the bottom of the tall stack", "a3", nth(ST, ST_TALL, "low", 3))
e("kitchen", c, "the second mug from the right", "m1", nth(KI, sel(KI, "mug"), "right", 2))

# ------------------------------------------------------------------------------------ middle
c = "middle"
e("rows", c, "pick up the middle block of the back row", "k2", middle(R, R_BACK))
e("rows", c, "pick up the one in the middle of the back row", "k2", middle(R, R_BACK))
e("rows", c, "the block in the middle of the front row", amb("f2", "f3"), middle(R, R_FRONT))
e("rows", c, "grab the middle red block", "k2", middle(R, R_RED))
e("rows", c, "grab the middle block", "k2", middle(R, blocks(R)))
e("rows", c, "the center block of the back row", "k2", middle(R, R_BACK))
e("rows", c, "I want the middle one of the three blocks at the back", "k2", middle(R, R_BACK))
e("column", c, "the middle block of the column", amb("c2", "c3"), middle(CO, CO_B, "near"))
e("column", c, "take the one in the middle of the column", amb("c2", "c3"), middle(CO, CO_B, "near"))
assert middle(GR, GR_L, "left") == middle(GR, GR_L, "near") == "g2"
assert middle(GR, GR_R, "left") == middle(GR, GR_R, "near") == "h2"
e("groups", c, "show me the middle block of the left group", "g2", middle(GR, GR_L))
e("groups", c, "the block in the middle of the right group", "h2", middle(GR, GR_R))
e("groups", c, "pick up the thing in the middle", "p1", middle(GR, list(GR)))
e("groups", c, "pick up the center block of the left cluster", "g2", middle(GR, GR_L, "near"))
e("groups", c, "the middle one in the right group", "h2", middle(GR, GR_R, "near"))
e("clutter", c, "grab the thing right in the center of the table", "o6", near_point(CL, list(CL), 0.0, 0.71))
e("clutter", c, "the middle object in the back row", amb("o10", "o11"), middle(CL, CL_BACK))
e("clutter", c, "hand me the middle one of the front row", amb("o2", "o3"), middle(CL, CL_FRONT))
e("kitchen", c, "the middle one in the front row", "m2", middle(KI, KI_FRONT))
e("kitchen", c, "give me the one in the middle at the back", "j1", middle(KI, KI_BACK))
e("kitchen", c, "hand me the object in the middle of the front row", "m2", middle(KI, KI_FRONT))
e("kitchen", c, "the thing in the middle of the back row", "j1", middle(KI, KI_BACK))
e("stacks", c, "take the middle block of the tall stack", "a2", middle(ST, ST_TALL, "low"))
e("stacks", c, "the block in the middle of the stack of three", "a2", middle(ST, ST_TALL, "low"))
e("stacks", c, "get me the top block of the middle stack", "d2", stack_of(ST, middle(ST, ST_BASES))[-1])
e("pairs", c, "the middle block of the row", amb("k2", "k3"), middle(PR, PR_MID))

# ----------------------------------------------------------------------------------- between
c = "between"
e("rows", c, "bring me the block between the two red blocks in the front row", "f2", between(R, "f1", "f3"))
e("rows", c, "the block between the blue block and the yellow block in the back row", "k2",
  between(R, "k1", "k3"))
e("rows", c, "grab the block between the blue block and the green block in the front row", "f3",
  between(R, "f2", "f4"))
e("groups", c, "lift the thing in between the two groups", "p1", between(GR, "g2", "h2"))
e("groups", c, "the cup between the groups", "p1", between(GR, "g2", "h2"))
e("clutter", c, "pick up the thing between the mug and the cup", "o3", between(CL, "o2", "o4"))
e("clutter", c, "pick up the object between the banana and the tape", "o6", between(CL, "o5", "o7"))
e("clutter", c, "the item between the bag and the orange", "o10", between(CL, "o9", "o11"))
e("clutter", c, "whatever is between the apple and the can", "o2", between(CL, "o1", "o3"))
e("clutter", c, "grab the fruit between the banana and the tape", "o6", between(CL, "o5", "o7", sel(CL, FRUIT)))
e("clutter", c, "the thing between the pear and the bottle", "o7", between(CL, "o6", "o8"))
e("clutter", c, "grab the thing in between the jar and the purple block", "o11", between(CL, "o10", "o12"))
e("kitchen", c, "I want the cup between the two mugs", "m2", between(KI, "m1", "m3", sel(KI, floor=True)))
e("kitchen", c, "the thing between the bowl and the bucket", "j1", between(KI, "q1", "q2", sel(KI, floor=True)))
e("kitchen", c, "what's between the mugs", "m2", between(KI, "m1", "m3", sel(KI, floor=True)))
e("boxes", c, "show me the block between the brown box and the white box", "r1", between(BX, "x1", "x2", sel(BX, floor=True)))
e("boxes", c, "pick up the block between the bowl and the blue box", "g1",
  between(BX, "w1", "x3", sel(BX, floor=True)))
e("boxes", c, "the thing between the red block and the green block", REFUSE,
  between(BX, "r1", "g1", sel(BX, floor=True)))
e("column", c, "pick up the block between the red block and the blue block", "c3", between(CO, "c2", "c4"))
e("column", c, "the block between the two green blocks", "c2", between(CO, "c1", "c3"))
e("stacks", c, "grab the yellow block in between the cup and the blue block on the floor", "d2",
  stack_of(ST, between(ST, "w1", "e2", sel(ST, floor=True)))[-1])
e("pairs", c, "the bottle between the small cup and the short bottle", "t1", between(PR, "c2", "t2"))
e("pairs", c, "hand me the block between the little red block and the green block", "k3", between(PR, "k2", "k4"))
e("pairs", c, "the thing between the two cups", REFUSE, between(PR, "c1", "c2"))
e("pairs", c, "get the thing between the two bottles", REFUSE, between(PR, "t1", "t2"))

# ---------------------------------------------------------------------------------- negation
c = "negation"
mugs = sel(KI, "mug")
e("kitchen", c, "give me the mug that is not on the left", "m3", one([i for i in mugs if i != first(KI, mugs, "left")]))
e("kitchen", c, "the other mug", "m3", one([i for i in mugs if i != "m1"]), previous="m1")
e("kitchen", c, "no, the other one", "m1", one([i for i in mugs if i != "m3"]), previous="m3")
e("kitchen", c, "take the thing in the bowl that is not the apple", "q1b",
  one([i for i in inside(KI, "q1") if KI[i]["name"] != "apple"]))
e("kitchen", c, "the white mug that is not on my left", "m1",
  one([i for i in mugs if i != first(KI, mugs, "right")]))
e("kitchen", c, "get me the fruit that isn't in the bowl", REFUSE, one(sel(KI, FRUIT, where=lambda o: o["inside"] != "q1")))
boxes = sel(BX, "box")
e("boxes", c, "the box that isn't white", amb("x1", "x3"), one([i for i in boxes if BX[i]["color"] != "white"]))
e("boxes", c, "bring me the red block that is not in a box", "r1", one(blocks(BX, color="red", where=lambda o: not o["inside"])))
e("boxes", c, "the box that is not empty", amb("x1", "x2"), one([i for i in boxes if inside(BX, i)]))
e("boxes", c, "any block except the blue one", any_of(["x1a", "r1", "g1", "x2a"]),
  any_of(blocks(BX, where=lambda o: o["color"] != "blue")))
e("boxes", c, "lift the box that is neither white nor brown", "x3",
  one([i for i in boxes if BX[i]["color"] not in ("white", "brown")]))
e("groups", c, "the block in the left group that is not red", "g2", one([i for i in GR_L if GR[i]["color"] != "red"]))
e("groups", c, "any block except the red ones", any_of(["g2", "h1", "h3"]),
  any_of(blocks(GR, where=lambda o: o["color"] != "red")))
e("groups", c, "a block that is not in the left group", any_of(["h1", "h2", "h3"]),
  any_of([i for i in blocks(GR) if i not in GR_L]))
e("column", c, "pick up the block that is not green and not red", "c4",
  one(blocks(CO, where=lambda o: o["color"] not in ("green", "red"))))
e("column", c, "the other green block", "c3", one([i for i in blocks(CO, color="green") if i != "c1"]), previous="c1")
e("column", c, "grab the green block that isn't closest to the robot", "c3",
  one([i for i in blocks(CO, color="green") if i != min(CO_B, key=lambda j: robot_dist(CO, j))]))
e("stacks", c, "the blue block that is not on a stack", "e2",
  one(blocks(ST, color="blue", where=lambda o: not o["stacked_on"] and not o["under"])))
e("stacks", c, "I want the green block that is not under another block", "e1",
  one(blocks(ST, color="green", where=lambda o: not o["under"])))
e("clutter", c, "the red thing that isn't the apple", "o4", one(sel(CL, color="red", where=lambda o: o["name"] != "apple")))
e("clutter", c, "show me the green thing that's not a bottle", "o6",
  one(sel(CL, color="green", where=lambda o: o["name"] != "bottle")))
e("clutter", c, "the block that is not purple", REFUSE, one(blocks(CL, where=lambda o: o["color"] != "purple")))
e("pairs", c, "pick up the cup that isn't the big one", "c2", one([i for i in sel(PR, "cup") if i != first(PR, sel(PR, "cup"), "big")]))
e("pairs", c, "the bottle that is not tall", "t2",
  one([i for i in sel(PR, "bottle") if i != first(PR, sel(PR, "bottle"), "tall")]))
e("pairs", c, "grab the block that isn't red or green", "k3",
  one(blocks(PR, where=lambda o: o["color"] not in ("red", "green"))))
e("pairs", c, "the non-white cup", REFUSE, one(sel(PR, "cup", where=lambda o: o["color"] != "white")))
e("rows", c, "hand me the other blue block", "k1", one([i for i in blocks(R, color="blue") if i != "f2"]), previous="f2")
e("rows", c, "the red block in the front row that isn't on the left", "f3",
  one([i for i in R_FRONT if R[i]["color"] == "red" and i != first(R, [j for j in R_FRONT if R[j]["color"] == "red"], "left")]))
e("rows", c, "give me the non-red block in the back row that isn't yellow", "k1",
  one([i for i in R_BACK if R[i]["color"] not in ("red", "yellow")]))
e("rows", c, "the front-row block that isn't red", amb("f2", "f4"), one([i for i in R_FRONT if R[i]["color"] != "red"]))

# ------------------------------------------------------------------------------------ groups
c = "groups"
e("rows", c, "take the back row", ["k1", "k2", "k3"], R_BACK)
e("rows", c, "pick up the row of blocks in front of the robot", ["f1", "f2", "f3", "f4"], R_FRONT)
e("rows", c, "the leftmost block in the back row", "k1", first(R, R_BACK, "left"))
e("rows", c, "get me the rightmost block of the front row", "f4", first(R, R_FRONT, "right"))
e("rows", c, "grab the red block in the back row", "k2", one([i for i in R_BACK if R[i]["color"] == "red"]))
e("rows", c, "the blue one in the front row", "f2", one([i for i in R_FRONT if R[i]["color"] == "blue"]))
e("rows", c, "bring me the far row of blocks", ["k1", "k2", "k3"], R_BACK)
e("rows", c, "the green block in the front row", "f4", one([i for i in R_FRONT if R[i]["color"] == "green"]))
e("rows", c, "lift the blue block in the back row", "k1", one([i for i in R_BACK if R[i]["color"] == "blue"]))
e("column", c, "the column of blocks", ["c1", "c2", "c3", "c4"], CO_B)
e("column", c, "pick up the nearest block in the column", "c1", first(CO, CO_B, "near"))
e("column", c, "the red block in the column", "c2", one(blocks(CO, color="red")))
e("groups", c, "grab the left group", ["g1", "g2", "g3"], GR_L)
e("groups", c, "the group on the right", ["h1", "h2", "h3"], GR_R)
e("groups", c, "I want the blue block in the left group", "g2", one([i for i in GR_L if GR[i]["color"] == "blue"]))
e("groups", c, "the blue block in the right group", "h3", one([i for i in GR_R if GR[i]["color"] == "blue"]))
e("groups", c, "show me the front block of the right group", "h1", first(GR, GR_R, "near"))
e("groups", c, "the back block of the left group", "g3", first(GR, GR_L, "far"))
e("groups", c, "pick up the red block in the right group", "h2", one([i for i in GR_R if GR[i]["color"] == "red"]))
e("groups", c, "the right cluster", ["h1", "h2", "h3"], GR_R)
e("groups", c, "grab the group of blocks on the left", ["g1", "g2", "g3"], GR_L)
e("clutter", c, "grab the back row", ["o9", "o10", "o11", "o12"], CL_BACK)
e("clutter", c, "the leftmost thing in the middle row", "o5", first(CL, CL_MID, "left"))
e("clutter", c, "hand me the rightmost object in the front row", "o4", first(CL, CL_FRONT, "right"))
e("clutter", c, "the front row", ["o1", "o2", "o3", "o4"], CL_FRONT)
e("clutter", c, "give me the fruit in the back row", "o11", one([i for i in CL_BACK if CL[i]["name"] in FRUIT]))
e("kitchen", c, "the row of things in front", ["m1", "m2", "m3"], KI_FRONT)
e("pairs", c, "take the row of blocks", ["k1", "k2", "k3", "k4"], blocks(PR))
e("pairs", c, "the back row", ["x1", "x2"], row(PR, 0.8, 0.95))
e("pairs", c, "get me the bottle at the right end of the front row", "t2", first(PR, row(PR, 0.5, 0.62), "right"))

# --------------------------------------------------------------------------------- viewpoint
c = "viewpoint"      # speaker: "my left" = robot's right (+x), "near me" = far from the robot (+y)
e("kitchen", c, "the mug on your left", "m1", first(KI, mugs, "left"))
e("kitchen", c, "bring me the mug on my left", "m3", first(KI, mugs, "right"))
e("kitchen", c, "pick up the mug on my right", "m1", first(KI, mugs, "left"))
e("kitchen", c, "the mug on your right", "m3", first(KI, mugs, "right"))
e("kitchen", c, "lift the mug on the left side of the table", "m1", one([i for i in mugs if KI[i]["xy"][0] < 0]))
e("groups", c, "the group on my left", ["h1", "h2", "h3"], GR_R)
e("groups", c, "pick up the red block on my left", "h2", one([i for i in blocks(GR, color="red") if GR[i]["xy"][0] > 0]))
e("groups", c, "the blue block on your right", "h3", first(GR, blocks(GR, color="blue"), "right"))
e("groups", c, "grab the blue block on my right", "g2", first(GR, blocks(GR, color="blue"), "left"))
e("groups", c, "grab the blocks on the left side of the table", ["g1", "g2", "g3"], [i for i in blocks(GR) if GR[i]["xy"][0] < 0])
e("column", c, "the block closest to you", "c1", min(CO_B, key=lambda i: robot_dist(CO, i)))
e("column", c, "I want the block nearest to me", "c4", first(CO, CO_B, "far"))
e("column", c, "the block farthest from you", "c4", max(CO_B, key=lambda i: robot_dist(CO, i)))
e("column", c, "hand me the block farthest from me", "c1", first(CO, CO_B, "near"))
e("column", c, "show me the green block closest to me", "c3", first(CO, blocks(CO, color="green"), "far"))
e("column", c, "the thing on your left at the back", "u3", first(CO, left_of(CO, -0.1, list(CO)), "far"))
e("column", c, "pick up the block right in front of the robot", "c1", first(CO, CO_B, "near"))
e("rows", c, "the blue block closest to you", "f2", first(R, blocks(R, color="blue"), "near"))
e("rows", c, "grab the blue block nearest to me", "k1", first(R, blocks(R, color="blue"), "far"))
e("rows", c, "the red block on my left", "f3", first(R, R_RED, "right"))
e("clutter", c, "hand me the thing on your far left in the back", "o9", first(CL, CL_BACK, "left"))
e("clutter", c, "the object on my far left in the back row", "o12", first(CL, CL_BACK, "right"))
e("clutter", c, "give me the red thing on my left", "o4", first(CL, sel(CL, color="red"), "right"))
e("clutter", c, "the green thing on your right", "o8", first(CL, sel(CL, color="green"), "right"))
e("clutter", c, "take the green thing on my right", "o6", first(CL, sel(CL, color="green"), "left"))
e("column", c, "the thing on my right closest to you", "u1",
  min(left_of(CO, -0.05, list(CO)), key=lambda i: robot_dist(CO, i)))
e("stacks", c, "get me the blue block on your right", "e2", first(ST, blocks(ST, color="blue"), "right"))
e("stacks", c, "the blue block on my right", "a3", first(ST, blocks(ST, color="blue"), "left"))
e("pairs", c, "bring me the cup on my left", "c2", first(PR, sel(PR, "cup"), "right"))
e("pairs", c, "the bottle on your left", "t1", first(PR, sel(PR, "bottle"), "left"))
e("boxes", c, "lift the box closest to me", "x3", first(BX, boxes, "far"))
e("boxes", c, "the red block on my left", "x2a", first(BX, blocks(BX, color="red"), "right"))
e("boxes", c, "pick up the box in front of you on your right", "x2", first(BX, row(BX, 0.5, 0.7, boxes), "right"))

# ---------------------------------------------------------------------------------- distance
c = "distance"
e("clutter", c, "the thing next to the pear", "o7", nearest(CL, "o6", list(CL)))
e("clutter", c, "grab the fruit near the bag", "o5", nearest(CL, "o9", sel(CL, FRUIT)))
e("clutter", c, "the purple block by the orange", "o12", nearest(CL, "o11", blocks(CL, color="purple")))
e("clutter", c, "I want the object closest to the bottle", "o7", nearest(CL, "o8", list(CL)))
e("clutter", c, "the red thing close to the can", "o4", nearest(CL, "o3", sel(CL, color="red")))
e("clutter", c, "show me the red thing far from the can", "o1", nearest(CL, "o3", sel(CL, color="red"), far=True))
e("clutter", c, "grab the object farthest from the apple", "o12", nearest(CL, "o1", list(CL), far=True))
e("clutter", c, "the fruit closest to the can", "o6", nearest(CL, "o3", sel(CL, FRUIT)))
e("kitchen", c, "pick up the mug next to the bucket", "m3", nearest(KI, "q2", mugs))
e("kitchen", c, "the mug near the bowl", "m1", nearest(KI, "q1", mugs))
e("kitchen", c, "grab the white mug far from the bowl", "m3", nearest(KI, "q1", mugs, far=True))
e("column", c, "the block next to the cup", "c2", nearest(CO, "u1", CO_B))
e("column", c, "pick up the block beside the can", "c1", nearest(CO, "u2", CO_B))
e("column", c, "hand me the block near the mug", "c4", nearest(CO, "u3", CO_B))
e("column", c, "the block close to the bowl", "c3", nearest(CO, "u4", CO_B))
e("column", c, "give me the block far from the can", "c4", nearest(CO, "u2", CO_B, far=True))
e("column", c, "the block farthest from the mug", "c1", nearest(CO, "u3", CO_B, far=True))
e("pairs", c, "take the block next to the small cup", "k2", nearest(PR, "c2", blocks(PR)))
e("pairs", c, "the cup near the big red block", "c1", nearest(PR, "k1", sel(PR, "cup")))
e("pairs", c, "get me the box closest to the green block", "x1", nearest(PR, "k4", sel(PR, "box")))
e("stacks", c, "the yellow block next to the cup", "d2", nearest(ST, "w1", blocks(ST, color="yellow")))
e("stacks", c, "bring me the green block near the cup", "d1", nearest(ST, "w1", blocks(ST, color="green")))
e("stacks", c, "the blue block farthest from the cup", "e2", nearest(ST, "w1", blocks(ST, color="blue"), far=True))
e("boxes", c, "lift the block next to the bowl", "g1", nearest(BX, "w1", blocks(BX)))
e("boxes", c, "the box closest to the bowl", "x1", nearest(BX, "w1", boxes))
e("rows", c, "pick up the block next to the yellow block", "k2", nearest(R, "k3", blocks(R)))
e("rows", c, "the red block close to the green block", "f3", nearest(R, "f4", R_RED))
e("rows", c, "grab the red block farthest from the green block", "f1", nearest(R, "f4", R_RED, far=True))
e("groups", c, "the block nearest the cup", "h1", nearest(GR, "p1", blocks(GR)))

# ----------------------------------------------------------------------------------- support
c = "support"
e("stacks", c, "I want the block on top of the yellow block", "b2", one(tops_of(ST, blocks(ST, color="yellow"))))
e("stacks", c, "the block on top of the green block", amb("a3", "d2"), one(tops_of(ST, blocks(ST, color="green"))))
e("stacks", c, "show me the block under the red one", "b1", one(unders_of(ST, blocks(ST, color="red"))))
e("stacks", c, "take the block underneath the blue block", "a2", one(unders_of(ST, blocks(ST, color="blue"))))
e("stacks", c, "the block sitting on the red block", "a2", one(tops_of(ST, blocks(ST, color="red"))))
e("stacks", c, "pick up the red block under the green block", "a1",
  one([i for i in unders_of(ST, blocks(ST, color="green")) if ST[i]["color"] == "red"]))
e("stacks", c, "the top block of the tall stack", "a3", ST_TALL[-1])
e("stacks", c, "grab the block at the bottom of the tall stack", "a1", ST_TALL[0])
e("stacks", c, "the blue block on the floor", "e2", one(blocks(ST, color="blue", floor=True)))
e("stacks", c, "hand me the green block with nothing on it", "e1", one(blocks(ST, color="green", where=lambda o: not o["under"])))
e("stacks", c, "the yellow block on top of a green block", "d2",
  one([i for i in tops_of(ST, blocks(ST, color="green")) if ST[i]["color"] == "yellow"]))
e("stacks", c, "give me the thing on top of the cup", REFUSE, one(tops_of(ST, ["w1"])))
e("boxes", c, "the red block in the brown box", "x1a", one([i for i in inside(BX, "x1") if BX[i]["color"] == "red"]))
e("boxes", c, "take the red block in the box", amb("x1a", "x2a"), one(blocks(BX, color="red", where=lambda o: o["inside"])))
e("boxes", c, "the empty box", "x3", one([i for i in boxes if not inside(BX, i)]))
e("boxes", c, "get me the box with the blue block in it", "x1",
  one([i for i in boxes if any(BX[j]["color"] == "blue" for j in inside(BX, i))]))
e("boxes", c, "the box with the red block in it", amb("x1", "x2"),
  one([i for i in boxes if any(BX[j]["color"] == "red" for j in inside(BX, i))]))
e("boxes", c, "bring me the red block on the floor", "r1", one(blocks(BX, color="red", floor=True)))
e("boxes", c, "what's in the white box", "x2a", one(inside(BX, "x2")))
e("boxes", c, "the thing in the bowl", "w1a", one(inside(BX, "w1")))
e("boxes", c, "lift the bowl with the orange in it", "w1", one([i for i in sel(BX, "bowl") if inside(BX, i)]))
e("boxes", c, "the green block in a box", REFUSE, one(blocks(BX, color="green", where=lambda o: o["inside"])))
e("boxes", c, "pick up the box that contains just one block", "x2", one([i for i in boxes if len(inside(BX, i)) == 1]))
e("boxes", c, "pick up the blue block in the brown box", "x1b", one([i for i in inside(BX, "x1") if BX[i]["color"] == "blue"]))
e("kitchen", c, "the can in the bucket", "q2a", one(inside(KI, "q2")))
e("kitchen", c, "grab the apple in the bowl", "q1a", one([i for i in inside(KI, "q1") if KI[i]["name"] == "apple"]))
e("kitchen", c, "grab whatever the can is sitting in", "q2",
  one([i for i in sel(KI, ("bowl", "bucket")) if any(KI[j]["name"] == "can" for j in inside(KI, i))]))
e("kitchen", c, "grab the orange in the blue bowl", "q1b", one([i for i in inside(KI, "q1") if KI[i]["name"] == "orange"]))
e("pairs", c, "the empty box", amb("x1", "x2"), one([i for i in sel(PR, "box") if not inside(PR, i)]))

# -------------------------------------------------------------------------------------- size
c = "size"
cups, bottles, pboxes, pblocks = sel(PR, "cup"), sel(PR, "bottle"), sel(PR, "box"), blocks(PR)
e("pairs", c, "I want the big cup", "c1", first(PR, cups, "big"))
e("pairs", c, "the little cup", "c2", first(PR, cups, "small"))
e("pairs", c, "pick up the tall bottle", "t1", first(PR, bottles, "tall"))
e("pairs", c, "show me the short bottle", "t2", first(PR, bottles, "short"))
e("pairs", c, "the small red block", "k2", first(PR, blocks(PR, color="red"), "small"))
e("pairs", c, "a big red block", "k1", first(PR, blocks(PR, color="red"), "big"))
e("pairs", c, "pick up the flat block", "k3", first(PR, pblocks, "short"))
e("pairs", c, "the tall thin block", "k4", first(PR, pblocks, "tall"))
e("pairs", c, "grab the tallest block", "k4", first(PR, pblocks, "tall"))
e("pairs", c, "grab the biggest block", "k1", first(PR, pblocks, "big"))
e("pairs", c, "the tiny block", "k2", first(PR, pblocks, "small"))
e("pairs", c, "hand me the wide box", "x1", first(PR, pboxes, "wide"))
e("pairs", c, "the smaller box", "x2", first(PR, pboxes, "small"))
e("pairs", c, "give me the block taller than the big red block", "k4",
  one([i for i in pblocks if PR[i]["top"] > PR["k1"]["top"] + 0.015]))
e("pairs", c, "the bottle taller than the green block", amb("t1", "t2"),
  one([i for i in bottles if PR[i]["top"] > PR["k4"]["top"] + 0.015]))
e("pairs", c, "take the box bigger than the small box", "x1",
  one([i for i in pboxes if PR[i]["volume"] > 1.4 * PR["x2"]["volume"]]))
e("pairs", c, "the taller cup", "c1", first(PR, cups, "tall"))
e("pairs", c, "get me the tallest thing", "t1", first(PR, list(PR), "tall"))
e("clutter", c, "the tall green thing", "o8", first(CL, sel(CL, color="green"), "tall"))
e("clutter", c, "bring me the short green thing", "o6", first(CL, sel(CL, color="green"), "short"))
e("clutter", c, "the tallest object", "o8", first(CL, list(CL), "tall"))
e("kitchen", c, "lift the tall thing at the back", "q2", first(KI, KI_BACK, "tall"))
e("kitchen", c, "the widest object at the back", "q1", first(KI, KI_BACK, "wide"))
e("pairs", c, "pick up the shortest cup", "c2", first(PR, cups, "short"))
e("groups", c, "the big red block", "g3", first(GR, blocks(GR, color="red"), "big"))
e("groups", c, "grab the little red block", "g1", first(GR, blocks(GR, color="red"), "small"))
e("groups", c, "the red block bigger than the green block", "g3",
  one([i for i in blocks(GR, color="red") if GR[i]["volume"] > 1.4 * GR["h1"]["volume"]]))
e("stacks", c, "I want the top block of the highest stack", "a3",
  stack_of(ST, first(ST, [stack_of(ST, b)[-1] for b in ST_BASES], "tall"))[-1])

# ---------------------------------------------------------------------------------- counting
c = "counting"
e("rows", c, "the two red blocks in the front row", ["f1", "f3"], [i for i in R_FRONT if R[i]["color"] == "red"])
e("rows", c, "all the red blocks", ["f1", "f3", "k2"], R_RED)
e("rows", c, "pick up the three red blocks", ["f1", "f3", "k2"], R_RED)
e("rows", c, "show me the four red blocks", REFUSE, REFUSE if len(R_RED) != 4 else R_RED)
e("rows", c, "both blue blocks", ["f2", "k1"], blocks(R, color="blue"))
e("rows", c, "the two green blocks", REFUSE, REFUSE if len(blocks(R, color="green")) != 2 else None)
e("rows", c, "every block but the red ones", ["f2", "f4", "k1", "k3"], blocks(R, where=lambda o: o["color"] != "red"))
e("rows", c, "three blocks", any_of(blocks(R), 3), any_of(blocks(R), 3))
e("rows", c, "a red block", any_of(["f1", "f3", "k2"]), any_of(R_RED))
e("rows", c, "grab two blocks from the back row", any_of(["k1", "k2", "k3"], 2), any_of(R_BACK, 2))
e("kitchen", c, "both mugs", ["m1", "m3"], mugs)
e("kitchen", c, "pick up the two fruits in the bowl", ["q1a", "q1b"], inside(KI, "q1"))
e("kitchen", c, "both bowls", REFUSE, REFUSE if len(sel(KI, "bowl")) != 2 else None)
e("boxes", c, "all the blocks in the brown box", ["x1a", "x1b"], inside(BX, "x1"))
e("boxes", c, "all the blocks in boxes", ["x1a", "x1b", "x2a"], blocks(BX, where=lambda o: o["inside"]))
e("boxes", c, "the two blocks on the floor", ["g1", "r1"], blocks(BX, floor=True))
e("boxes", c, "every block but the blue one", ["g1", "r1", "x1a", "x2a"], blocks(BX, where=lambda o: o["color"] != "blue"))
e("boxes", c, "grab the three boxes", ["x1", "x2", "x3"], boxes)
e("boxes", c, "the two boxes", REFUSE, REFUSE if len(boxes) != 2 else None)
e("pairs", c, "both cups", ["c1", "c2"], cups)
e("pairs", c, "hand me the two bottles", ["t1", "t2"], bottles)
e("pairs", c, "hand me the red blocks", ["k1", "k2"], blocks(PR, color="red"))
e("pairs", c, "the blocks shorter than the green block", ["k1", "k2", "k3"],
  [i for i in pblocks if PR[i]["top"] < PR["k4"]["top"] - 0.015])
e("groups", c, "give me the two red blocks on the left", ["g1", "g3"], [i for i in GR_L if GR[i]["color"] == "red"])
e("groups", c, "the three blocks on the right", ["h1", "h2", "h3"], GR_R)
e("groups", c, "two blue blocks", ["g2", "h3"], blocks(GR, color="blue"))
e("groups", c, "four blocks on the left", REFUSE, REFUSE if len(GR_L) < 4 else None)
e("stacks", c, "all the blocks in the tall stack", ["a1", "a2", "a3"], ST_TALL)
e("stacks", c, "both yellow blocks", ["b1", "d2"], blocks(ST, color="yellow"))
e("stacks", c, "take the three green blocks", ["a2", "d1", "e1"], blocks(ST, color="green"))
e("column", c, "the two green blocks", ["c1", "c3"], blocks(CO, color="green"))
e("column", c, "all four blocks", ["c1", "c2", "c3", "c4"], CO_B)
e("column", c, "five blocks", REFUSE, REFUSE if len(CO_B) < 5 else None)
e("clutter", c, "get me the two red things", ["o1", "o4"], sel(CL, color="red"))
e("clutter", c, "the two green things", ["o6", "o8"], sel(CL, color="green"))

# ------------------------------------------------------------------------------------- typos
c = "typos"
e("rows", c, "bring me the secnd block from the left", "k1", nth(R, blocks(R), "left", 2))
e("rows", c, "the rd block in the back row", "k2", one([i for i in R_BACK if R[i]["color"] == "red"]))
e("rows", c, "pick up the blok in the midle of the back row", "k2", middle(R, R_BACK))
e("rows", c, "lift the bleu block in the front row", "f2", one([i for i in R_FRONT if R[i]["color"] == "blue"]))
e("rows", c, "teh green blcok", "f4", one(blocks(R, color="green")))
e("stacks", c, "the blcok on top of the yelow block", "b2", one(tops_of(ST, blocks(ST, color="yellow"))))
e("stacks", c, "pick up the block undr the red one", "b1", one(unders_of(ST, blocks(ST, color="red"))))
e("boxes", c, "the emtpy box", "x3", one([i for i in boxes if not inside(BX, i)]))
e("boxes", c, "grab the red blok in the brwn box", "x1a", one([i for i in inside(BX, "x1") if BX[i]["color"] == "red"]))
e("clutter", c, "the cupp", "o4", one(sel(CL, "cup")))
e("clutter", c, "hand me the bananna", "o5", one(sel(CL, "banana")))
e("clutter", c, "I want the bottel next to the tape", "o8", one(sel(CL, "bottle")))
e("clutter", c, "grab the pare", "o6", one(sel(CL, "pear")))
e("clutter", c, "the thing betwen the mug and the cup", "o3", between(CL, "o2", "o4"))
e("clutter", c, "show me the purpel block", "o12", one(blocks(CL, color="purple")))
e("clutter", c, "the jarr", "o10", one(sel(CL, "jar")))
e("kitchen", c, "pick up the mugg on the left", "m1", first(KI, mugs, "left"))
e("kitchen", c, "the buckett", "q2", one(sel(KI, "bucket")))
e("kitchen", c, "grab the aple in the bowl", "q1a", one([i for i in inside(KI, "q1") if KI[i]["name"] == "apple"]))
e("kitchen", c, "the cup betwen the mugs", "m2", between(KI, "m1", "m3", sel(KI, floor=True)))
e("pairs", c, "hand me the tall botle", "t1", first(PR, bottles, "tall"))
e("pairs", c, "the smal cup", "c2", first(PR, cups, "small"))
e("pairs", c, "give me the bigest box", "x1", first(PR, pboxes, "big"))
e("column", c, "the thrid nearest block", "c3", nth(CO, CO_B, "near", 3))
e("column", c, "take the farthest blokc", "c4", first(CO, CO_B, "far"))
e("column", c, "the cupp left of the bowl", "u1", one([i for i in sel(CO, "cup") if CO[i]["xy"][0] < CO["u4"]["xy"][0]]))
e("groups", c, "get me the left gruop", ["g1", "g2", "g3"], GR_L)
e("groups", c, "the bule block in the right group", "h3", one([i for i in GR_R if GR[i]["color"] == "blue"]))

# ------------------------------------------------------------------------------------ polite
c = "polite"
e("clutter", c, "could you please grab the red cup next to the can for me", "o4", one(sel(CL, "cup", color="red")))
e("kitchen", c, "would you mind handing me the mug on the right", "m3", first(KI, mugs, "right"))
e("rows", c, "I'd like the yellow block", "k3", one(blocks(R, color="yellow")))
e("column", c, "fetch me the block nearest to you, please", "c1", min(CO_B, key=lambda i: robot_dist(CO, i)))
e("clutter", c, "give me the banana please", "o5", one(sel(CL, "banana")))
e("pairs", c, "can you pass me the little cup?", "c2", first(PR, cups, "small"))
e("stacks", c, "please could you take the blue block off the top of the tall stack", "a3", ST_TALL[-1])
e("boxes", c, "would you be so kind as to get me the red block out of the brown box", "x1a",
  one([i for i in inside(BX, "x1") if BX[i]["color"] == "red"]))
e("groups", c, "hey robot, can you pick up the blue block in the left group for me?", "g2",
  one([i for i in GR_L if GR[i]["color"] == "blue"]))
e("kitchen", c, "I'd love it if you could bring me the can in the bucket", "q2a", one(inside(KI, "q2")))
e("pairs", c, "could you hand me the tall bottle, thanks", "t1", first(PR, bottles, "tall"))
e("rows", c, "please pick up the second block from the left in the front row", "f2", nth(R, R_FRONT, "left", 2))
e("clutter", c, "would you fetch the pear for me", "o6", one(sel(CL, "pear")))
e("column", c, "can you get me the red block, please?", "c2", one(blocks(CO, color="red")))
e("boxes", c, "kindly pass me the box that has nothing in it", "x3", one([i for i in boxes if not inside(BX, i)]))
e("stacks", c, "I'd like you to grab the yellow block on top, please", "d2",
  one(blocks(ST, color="yellow", where=lambda o: o["stacked_on"] and not o["under"])))
e("kitchen", c, "could you give me the orange from the bowl?", "q1b",
  one([i for i in inside(KI, "q1") if KI[i]["name"] == "orange"]))
e("groups", c, "please hand me both red blocks on the left", ["g1", "g3"], [i for i in GR_L if GR[i]["color"] == "red"])
e("pairs", c, "I need the big red block, please", "k1", first(PR, blocks(PR, color="red"), "big"))
e("clutter", c, "would you mind grabbing the thing between the bag and the orange", "o10", between(CL, "o9", "o11"))
e("rows", c, "could I have the red block in the back row please", "k2", one([i for i in R_BACK if R[i]["color"] == "red"]))
e("column", c, "pretty please, bring me the block farthest from you", "c4", max(CO_B, key=lambda i: robot_dist(CO, i)))
e("boxes", c, "can you please take the blue block out of the box for me", "x1b", one(blocks(BX, color="blue")))
e("kitchen", c, "be a dear and pass me the jar", "j1", one(sel(KI, "jar")))
e("clutter", c, "could you please grab the little purple thing next to the orange for me", "o12",
  one(sel(CL, color="purple")))
e("groups", c, "robot, would you please give me any block that isn't red", any_of(["g2", "h1", "h3"]),
  any_of(blocks(GR, where=lambda o: o["color"] != "red")))
e("pairs", c, "could you get me a red block?", any_of(["k1", "k2"]), any_of(blocks(PR, color="red")))
e("kitchen", c, "please give me the green apple", "q1a", one(sel(KI, "apple", color="green")))
e("kitchen", c, "could you please hand me the green cup", REFUSE, one(sel(KI, "cup", color="green")))


# ------------------------------------------------------------------------------------ output
def scalar(s: str) -> str:
    plain = yaml.safe_load(f"k: {s}")
    if isinstance(plain, dict) and plain.get("k") == s and not re.search(r"[:#'\"\[\]{},&*!|>%@`?]", s):
        return s
    return json.dumps(s)


def flow(ids) -> str:
    return "[" + ", ".join(ids) + "]"


def dump() -> str:
    lines = ["# Tuning corpus of referring expressions (see README.md). One entry per sentence;",
             "# scene files are in scenes/. Answers are scene object ids.", ""]
    for n, x in enumerate(ENTRIES, 1):
        x["id"] = f"t{n:04d}"
        lines += [f"- id: {x['id']}", f"  scene: {x['scene']}.yaml", f"  construction: {x['construction']}",
                  f"  say: {scalar(x['say'])}"]
        if x["previous"]:
            lines.append(f"  previous: {x['previous']}")
        a = x["answer"]
        if a == REFUSE:
            lines.append("  refuse: true")
        elif isinstance(a, Any):
            lines += [f"  any_of: {flow(a)}", f"  count: {a.count}"]
        elif isinstance(a, Amb):
            lines.append(f"  ambiguous: {flow(a)}")
        elif isinstance(a, (list, tuple)):
            lines.append(f"  targets: {flow(sorted(a))}")
        else:
            lines.append(f"  target: {a}")
    return "\n".join(lines) + "\n"


def main():
    text = dump()
    back = yaml.safe_load(text)
    assert len(back) == len(ENTRIES) and all(b["say"] == x["say"] for b, x in zip(back, ENTRIES))
    says = collections.Counter((x["scene"], x["say"]) for x in ENTRIES)
    dup = [k for k, v in says.items() if v > 1]
    assert not dup, dup
    (HERE / "expressions.yaml").write_text(text)
    counts = collections.Counter(x["construction"] for x in ENTRIES)
    unchecked = [x["id"] for x in ENTRIES if not x["checked"]]
    print(f"{len(ENTRIES)} expressions, {len(SCENES)} scenes; unchecked: {unchecked or 'none'}")
    for k, v in counts.items():
        print(f"  {k:10s} {v}")
    print("  per scene:", dict(collections.Counter(x["scene"] for x in ENTRIES)))


if __name__ == "__main__":
    main()
