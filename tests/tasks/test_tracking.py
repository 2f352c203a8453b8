"""Objects that stood still between frames keep the mean of their label readings (tasks/tracking.py)."""
from __future__ import annotations

import dataclasses

from task_helpers import block, box, key_of

from tasks.settings import TasksConfig
from tasks.facts import facts_from_percept
from tasks.symbolic import SymbolicWorld
from tasks.tracking import track

S = TasksConfig()


def _frame(items, shapes: dict[str, dict[str, float]]):
    p = SymbolicWorld(items).percept()
    for o in p.objects:
        if o.id in shapes:
            o.labels["shape"] = shapes[o.id]
    return facts_from_percept(p, S)


def test_a_block_that_stayed_put_keeps_the_mean_of_its_readings():
    items = [block("a", "orange", 0.0), block("b", "red", 0.15), box("c", "brown", -0.2)]
    first = _frame(items, {"a": {"cuboid": 0.56, "arch": 0.40}})
    second = track(_frame(items, {"a": {"cuboid": 0.58, "arch": 0.38}}), first, S)
    third = track(_frame(items, {"a": {"arch": 0.54, "cuboid": 0.42}}), second, S)   # one bad capture
    a = third.get(key_of(third, "a"))
    assert a.labels["shape"] == "cuboid" and a.views == 3
    assert abs(a.probs["shape"]["cuboid"] - (0.56 + 0.58 + 0.42) / 3) < 1e-9


def test_a_moved_or_recoloured_object_reads_afresh_and_tracking_can_be_off():
    first = _frame([block("a", "orange", 0.0)], {"a": {"cuboid": 0.9, "arch": 0.1}})
    moved = _frame([block("a", "orange", 0.1)], {"a": {"arch": 0.6, "cuboid": 0.4}})
    assert track(moved, first, S) is moved
    other = _frame([block("a", "red", 0.0)], {"a": {"arch": 0.6, "cuboid": 0.4}})
    assert track(other, first, S) is other
    same = _frame([block("a", "orange", 0.0)], {"a": {"arch": 0.6, "cuboid": 0.4}})
    assert track(same, first, dataclasses.replace(S, track_within=0.0)) is same


def test_a_block_uncovered_since_the_last_frame_reads_afresh():
    below = block("a", "orange", 0.0)
    first = _frame([below, block("b", "pink", 0.0, z0=0.05), box("c", "brown", -0.2)],
                   {"a": {"cylinder": 0.95, "cuboid": 0.05}})
    a_key = key_of(first, "a")
    assert any(r.kind == "on" and r.target == a_key for r in first.relations)
    second = track(_frame([below, block("b", "pink", 0.15), box("c", "brown", -0.2)],
                          {"a": {"cuboid": 0.6, "cylinder": 0.4}}), first, S)
    a = second.get(key_of(second, "a"))
    assert a.labels["shape"] == "cuboid" and a.views == 1
