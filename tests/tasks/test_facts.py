"""Perceived relations from hand-built objects: in(container), on(object), ground."""
from __future__ import annotations

from task_helpers import block, box, key_of

from tasks.facts import Location, facts_from_percept
from tasks.symbolic import SymbolicWorld


def _facts(items):
    return facts_from_percept(SymbolicWorld(items).percept())


def test_top_labels_and_container_flag():
    f = _facts([block("a", "red", 0.0), box("b", "brown", 0.2)])
    a, b = f.get(key_of(f, "a")), f.get(key_of(f, "b"))
    assert a.labels == {"name": "block", "color": "red", "shape": "cuboid", "material": "wood",
                        "size": "medium"}              # one block: no size class to split (tasks.sizes)
    assert a.confidence["color"] == 0.9 and not a.container and b.container
    assert a.describe() == "the red block"


def test_block_inside_box_is_in_it_and_next_to_it_is_not():
    f = _facts([box("b", "brown", 0.0, 0.7), block("in", "red", 0.03, 0.7, z0=0.01),
                block("out", "green", 0.15, 0.7)])
    assert f.location(key_of(f, "in")) == Location("in", key_of(f, "b"))
    assert f.location(key_of(f, "out")) == Location("ground")
    assert f.inside(key_of(f, "b")) == [key_of(f, "in")]


def test_a_block_beside_a_turned_box_is_not_in_it():
    import dataclasses

    import numpy as np

    p = SymbolicWorld([box("b", "brown", 0.0, 0.7), block("beside", "red", 0.12, 0.58)]).percept()
    turned = []
    for o in p.objects:
        if o.id == "b":     # the box turned 45 degrees about its centre: its corners reach out
            c, s = np.cos(np.pi / 4), np.sin(np.pi / 4)
            d = o.points[:, :2] - o.centroid[:2]
            pts = o.points.copy()
            pts[:, :2] = o.centroid[:2] + d @ np.array([[c, s], [-s, c]])
            o = dataclasses.replace(o, points=pts)
        turned.append(o)
    f = facts_from_percept(dataclasses.replace(p, objects=turned))
    box_facts, beside = f.get(key_of(f, "b")), f.get(key_of(f, "beside"))
    x0, y0, x1, y1 = box_facts.footprint
    assert x0 <= beside.position[0] <= x1 and y0 <= beside.position[1] <= y1   # inside the axis-aligned bounds
    assert f.location(key_of(f, "beside")) == Location("ground")


def test_stack_gives_direct_support_only():
    f = _facts([block("a", "red", 0.0), block("b", "green", 0.0, z0=0.05), block("c", "blue", 0.0, z0=0.10),
                block("d", "red", 0.07)])
    a, b, c, d = (key_of(f, i) for i in "abcd")
    assert f.location(b) == Location("on", a) and f.location(c) == Location("on", b)
    assert f.location(a) == Location("ground") and f.location(d) == Location("ground")
    assert f.above(a) == [b] and f.support(c) == b


def test_perceived_object_recovered_from_key():
    w = SymbolicWorld([block("a", "red", 0.0), block("b", "red", 0.1)], seed=3)
    p = w.percept()
    f = facts_from_percept(p)
    k = key_of(f, "b")
    assert f.perceived(k).id == "b"
    assert f.nearest((0.1, 0.62)) == k and f.nearest((0.1, 0.9)) is None


def test_membership_by_probability_tolerates_misread_names():
    from tasks.definition import ObjectFilter
    w = SymbolicWorld([block("a", "green", 0.0), block("cup", "white", 0.15)])
    p = w.percept()
    for o in p.objects:
        o.labels["name"] = {"can": 0.61, "block": 0.37} if o.id == "a" else {"cup": 0.97, "block": 0.01}
    f = facts_from_percept(p)
    a, cup = f.get(key_of(f, "a")), f.get(key_of(f, "cup"))
    blocks = ObjectFilter("block")
    assert a.labels["name"] == "can" and not blocks.matches(a)
    assert blocks.matches(a, 0.25) and not blocks.matches(cup, 0.25)
    assert ObjectFilter("block", {"color": "green"}).matches(a, 0.25)
    assert not ObjectFilter("block", {"color": "red"}).matches(a, 0.25)


def test_resting_on_the_rim_or_above_a_full_box_is_not_in_it():
    f = _facts([box("b", "brown", 0.0, 0.7), block("rim", "red", 0.0, 0.7, z0=0.06),
                block("low", "green", 0.06, 0.7, z0=0.01)])
    assert f.location(key_of(f, "rim")).kind != "in"
    assert f.location(key_of(f, "low")) == Location("in", key_of(f, "b"))


def test_an_object_as_tall_as_the_box_inside_is_in_it():
    """A 6 cm cup on a 1 cm floor of a 7 cm box: the camera sees none of it below the rim."""
    from dataclasses import replace

    from tasks.facts import facts_from_objects

    f = _facts([box("b", "brown", 0.0, 0.7), block("cup", "blue", 0.0, 0.7, z0=0.01, size=(0.05, 0.05, 0.055))])
    cup, b = key_of(f, "cup"), key_of(f, "b")
    seen = replace(f.get(cup), bottom=f.get(b).height + 0.002)      # its lowest visible point: at the rim
    again = facts_from_objects([seen, f.get(b)])
    assert again.location(cup) == Location("in", b)


def test_a_lone_misread_value_joins_a_shared_one_it_gives_enough_probability():
    from tasks.goals.partition import merge_singletons

    values = {"a": "cuboid", "b": "cuboid", "c": "arch", "d": "triangular", "e": "triangular", "f": "cylinder"}
    dists = {"a": {"cuboid": 0.9}, "b": {"cuboid": 0.8}, "c": {"arch": 0.55, "cuboid": 0.4},
             "d": {"triangular": 0.9}, "e": {"triangular": 0.9}, "f": {"cylinder": 0.9, "cuboid": 0.1}}
    out = merge_singletons(values, dists, 0.25)
    assert out["c"] == "cuboid" and out["f"] == "cylinder"       # f is sure of itself: kept apart
    assert {k: v for k, v in out.items() if k != "c"} == {k: v for k, v in values.items() if k != "c"}
    lone = merge_singletons({"p": "arch", "q": "cuboid"}, {"p": {"arch": 0.79, "cuboid": 0.2},
                                                          "q": {"cuboid": 0.69, "arch": 0.14}}, 0.15)
    assert lone == {"p": "cuboid", "q": "cuboid"}                # two lone misreads of one shape
    recalled = merge_singletons({"p": "arch", "q": "cuboid"}, {"p": {"arch": 0.79, "cuboid": 0.2},
                                                              "q": {"cuboid": 0.69, "arch": 0.14}}, 0.15,
                                fixed=frozenset({"p"}))
    assert recalled == {"p": "arch", "q": "cuboid"}              # p's label is from memory: kept


def test_value_groups_the_classifier_cannot_tell_apart_are_one_group():
    from tasks.goals.partition import merge_overlapping

    cubes = {"a": {"cuboid": 0.74, "arch": 0.26}, "b": {"arch": 0.77, "cuboid": 0.22},
             "c": {"cuboid": 0.51, "arch": 0.48}, "d": {"arch": 0.6, "cuboid": 0.38}}
    cyl = {"e": {"cylinder": 0.78, "cuboid": 0.15, "arch": 0.05}, "f": {"triangular": 0.99, "arch": 0.01}}
    dists = {**cubes, **cyl}
    values = {k: max(d, key=d.get) for k, d in dists.items()}
    out = merge_overlapping(values, dists, 0.9)
    assert len({out[k] for k in cubes}) == 1                   # half read as arch: still one group
    assert out["e"] == "cylinder" and out["f"] == "triangular"  # told apart: kept
    clear = {"p": {"red": 0.98, "orange": 0.02}, "q": {"orange": 0.97, "red": 0.03}}
    assert merge_overlapping({"p": "red", "q": "orange"}, clear, 0.9) == {"p": "red", "q": "orange"}
    # cylinders and cubes that both give "arch" a share are still told apart (seen in a replay)
    both_arch = {"g": {"cylinder": 0.5, "cuboid": 0.23, "arch": 0.21}, "h": {"cylinder": 0.86, "arch": 0.08, "cuboid": 0.05},
                 "i": {"cuboid": 0.52, "arch": 0.46}, "j": {"cuboid": 0.49, "arch": 0.28, "cylinder": 0.22}}
    kept = {k: max(d, key=d.get) for k, d in both_arch.items()}
    assert merge_overlapping(kept, both_arch, 0.9) == kept
