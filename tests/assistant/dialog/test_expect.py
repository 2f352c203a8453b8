"""Every expect key of the dialog-script contract on hand-built true states with known answers."""
from __future__ import annotations

import numpy as np
import pytest

from assistant.dialog.expect import EXPECTS, CheckContext, TurnOutcome, check_expect, validate_expect
from assistant.dialog.errors import DialogScriptError
from robot.state import ObjectState


def box(oid, name, color, xy, z0, size, shape="cuboid"):
    lo = np.array([xy[0] - size[0] / 2, xy[1] - size[1] / 2, z0])
    hi = lo + np.array(size)
    return ObjectState(oid, name, color, shape, "wood", (lo + hi) / 2, 0.0, lo, hi, tuple(size))


def scene():
    s = {
        "a": box("a", "block", "red", (-0.1, 0.7), 0.0, (0.05, 0.05, 0.05)),
        "b": box("b", "block", "red", (-0.1, 0.7), 0.05, (0.05, 0.05, 0.05)),      # on a
        "k": box("k", "box", "brown", (0.15, 0.8), 0.0, (0.16, 0.16, 0.07)),
        "c": box("c", "block", "green", (0.15, 0.8), 0.005, (0.05, 0.05, 0.05), "triangular"),  # in k
        "d": box("d", "block", "blue", (0.0, 0.6), 0.0, (0.05, 0.05, 0.05)),
    }
    return s


def ctx(after=None, before=None, reply="I put the red block on the red block.", grounded="b", holding=None):
    after = after or scene()
    return CheckContext(TurnOutcome(reply, grounded), before or scene(), after, holding, {"sort"})


@pytest.mark.parametrize("expect, ok", [
    ({"reply": "(?i)red block"}, True), ({"reply": "green"}, False),
    ({"grounded": "b"}, True), ({"grounded": "a"}, False),
    ({"holding": None}, True), ({"holding": "a"}, False),
    ({"on": ["b", "a"]}, True), ({"on": ["a", "b"]}, False),
    ({"in": ["c", "k"]}, True), ({"in": [["c", "k"], ["d", "k"]]}, False),
    ({"on_ground": "a"}, True), ({"on_ground": "b"}, False),
    ({"left_of": ["a", "d"]}, True), ({"right_of": ["a", "d"]}, False),
    ({"in_front_of": ["d", "a"]}, True), ({"behind": ["d", "a"]}, False),
    ({"behind": [["a", "d"], ["k", "d"]]}, True),
    ({"unchanged": True}, True),
    ({"task_known": "sort"}, True), ({"task_known": "stack"}, False),
    ({"all_in": {"name": "block", "container": "k"}}, False),
    ({"sorted_by": {"name": "block", "attribute": "color"}}, False),
])
def test_each_key(expect, ok):
    results = check_expect(expect, ctx())
    assert all(r.ok for r in results) is ok, [r.describe() for r in results]


def test_unchanged_detects_motion():
    after = scene()
    after["d"] = box("d", "block", "blue", (0.1, 0.6), 0.0, (0.05, 0.05, 0.05))
    (r,) = check_expect({"unchanged": True}, ctx(after=after))
    assert not r.ok and r.found == {"moved": ["d"]}


def test_sorted_by_and_all_in():
    s = {"k": box("k", "box", "brown", (-0.15, 0.8), 0.0, (0.16, 0.16, 0.07)),
         "w": box("w", "box", "white", (0.15, 0.8), 0.0, (0.16, 0.16, 0.07)),
         "r1": box("r1", "block", "red", (-0.17, 0.8), 0.005, (0.05, 0.05, 0.05)),
         "r2": box("r2", "block", "red", (-0.12, 0.8), 0.005, (0.05, 0.05, 0.05), "triangular"),
         "g1": box("g1", "block", "green", (0.15, 0.8), 0.005, (0.05, 0.05, 0.05))}
    assert all(r.ok for r in check_expect({"sorted_by": {"name": "block", "attribute": "color"}}, ctx(after=s)))
    (bad,) = check_expect({"sorted_by": {"name": "block", "attribute": "shape"}}, ctx(after=s))
    assert not bad.ok and bad.found["mixed"] == {"k": ["cuboid", "triangular"]}
    assert not check_expect({"all_in": {"name": "block", "container": "k"}}, ctx(after=s))[0].ok
    s.pop("g1")
    assert check_expect({"all_in": {"name": "block", "container": "k"}}, ctx(after=s))[0].ok


def test_sorted_by_size_splits_the_true_footprints():
    s = {"k": box("k", "box", "brown", (-0.15, 0.8), 0.0, (0.2, 0.16, 0.06)),
         "w": box("w", "box", "white", (0.15, 0.8), 0.0, (0.2, 0.16, 0.06)),
         "a": box("a", "block", "red", (-0.18, 0.8), 0.005, (0.035, 0.035, 0.035)),
         "b": box("b", "block", "blue", (-0.12, 0.8), 0.005, (0.035, 0.035, 0.035)),
         "c": box("c", "block", "red", (0.15, 0.8), 0.005, (0.06, 0.06, 0.055))}
    assert check_expect({"sorted_by": {"name": "block", "attribute": "size"}}, ctx(after=s))[0].ok
    s["b"] = box("b", "block", "blue", (-0.12, 0.8), 0.005, (0.06, 0.06, 0.055))
    (bad,) = check_expect({"sorted_by": {"name": "block", "attribute": "size"}}, ctx(after=s))
    assert not bad.ok and bad.found["mixed"] == {"k": ["large", "small"]}


def test_registry_covers_the_contract():
    assert set(EXPECTS) == {"reply", "grounded", "holding", "on", "in", "on_ground", "left_of", "right_of",
                            "in_front_of", "behind", "unchanged", "task_known", "task_unknown", "sorted_by", "all_in"}


@pytest.mark.parametrize("expect", [{"onn": ["a", "b"]}, {"on": "a"}, {"reply": "("},
                                    {"sorted_by": {"name": "block"}}, {"all_in": ["a"]}])
def test_malformed_expectations_are_rejected(expect):
    with pytest.raises(DialogScriptError):
        validate_expect(expect, "x.yaml: turn 1")
