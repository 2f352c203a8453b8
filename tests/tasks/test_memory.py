"""Remembered placements fill in container contents the frame cannot tell apart."""
from __future__ import annotations

from task_helpers import block, box, key_of

from tasks.settings import TasksConfig
from tasks.definition import ObjectFilter
from tasks.facts import Location, facts_from_percept
from tasks.memory import Placement, is_remembered, relabel, remember
from tasks.symbolic import SymbolicWorld

S = TasksConfig()
BLOCKS = ObjectFilter("block")


def _facts(items):
    return facts_from_percept(SymbolicWorld(items).percept())


def _member(o):
    return BLOCKS.matches(o, S.member_probability)


def test_a_placement_the_frame_does_not_show_is_added_inside_its_container():
    before = _facts([block("r", "red", -0.2), box("bb", "brown", 0.15)])
    after = _facts([box("bb", "brown", 0.15)])                       # the block vanished into the box
    placed = [Placement(before.get(key_of(before, "r")), before.get(key_of(before, "bb")))]
    f = remember(after, placed, S, _member, "block")
    extra = [k for k in f.objects if is_remembered(k)]
    assert len(extra) == 1 and f.location(extra[0]) == Location("in", key_of(after, "bb"))
    assert f.get(extra[0]).labels["color"] == "red" and _member(f.get(extra[0]))


def test_a_perceived_twin_inside_accounts_for_the_placement():
    before = _facts([block("r", "red", -0.2), box("bb", "brown", 0.15)])
    after = _facts([box("bb", "brown", 0.15), block("r", "red", 0.15, 0.80, z0=0.01)])
    placed = [Placement(before.get(key_of(before, "r")), before.get(key_of(before, "bb")))]
    assert remember(after, placed, S, _member, "block") is after


def test_two_placements_seen_as_one_merged_object_add_only_the_missing_one():
    before = _facts([block("a", "blue", -0.2), block("b", "blue", -0.1), box("bb", "brown", 0.15)])
    after = _facts([box("bb", "brown", 0.15), block("ab", "blue", 0.15, 0.80, z0=0.01)])
    placed = [Placement(before.get(key_of(before, i)), before.get(key_of(before, "bb"))) for i in "ab"]
    f = remember(after, placed, S, _member, "block")
    assert sum(is_remembered(k) for k in f.objects) == 1
    assert len(f.inside(key_of(after, "bb"))) == 2


def test_a_container_no_longer_seen_remembers_nothing():
    before = _facts([block("r", "red", -0.2), box("bb", "brown", 0.15)])
    after = _facts([block("x", "green", -0.2)])
    placed = [Placement(before.get(key_of(before, "r")), before.get(key_of(before, "bb")))]
    assert remember(after, placed, S, _member, "block") is after


def test_a_tower_misread_after_stacking_keeps_the_labels_of_what_was_put():
    before = _facts([block("a", "red", -0.1), block("b", "green", 0.1)])
    after_world = SymbolicWorld([block("a", "red", -0.1), block("b", "green", -0.1, z0=0.05)])
    p = after_world.percept()
    for o in p.objects:                                   # both levels misread, as seen from the side
        o.labels["name"] = {"cup": 0.8, "block": 0.1, "can": 0.1}
    after = facts_from_percept(p)
    assert not any(_member(o) for o in after.objects.values())
    placed = [Placement(before.get(key_of(before, "b")), before.get(key_of(before, "a")), "on")]
    f = relabel(after, placed, S, _member, "block")
    low, high = key_of(f, "a"), key_of(f, "b")
    assert _member(f.get(low)) and _member(f.get(high)) and f.get(high).labels["color"] == "green"
    assert f.location(high) == Location("on", low)


def test_relabel_leaves_objects_perception_reads_as_members():
    before = _facts([block("a", "red", -0.1), block("b", "green", 0.1)])
    after = _facts([block("a", "red", -0.1), block("b", "blue", -0.1, z0=0.05)])
    placed = [Placement(before.get(key_of(before, "b")), before.get(key_of(before, "a")), "on")]
    assert relabel(after, placed, S, _member, "block") is after


def test_a_placed_member_misread_inside_keeps_the_shape_it_had_when_picked():
    before = _facts([block("c", "purple", -0.2, shape="cylinder"), box("bb", "brown", 0.15)])
    after = _facts([box("bb", "brown", 0.15), block("c", "purple", 0.15, 0.80, shape="cuboid", z0=0.01)])
    placed = [Placement(before.get(key_of(before, "c")), before.get(key_of(before, "bb")))]
    f = relabel(after, placed, S, _member, "block")
    assert f.get(key_of(after, "c")).labels["shape"] == "cylinder"


def test_a_same_coloured_object_already_in_the_container_is_not_taken_for_the_put():
    before = _facts([block("c", "purple", -0.2, shape="cylinder"), box("bb", "brown", 0.15),
                     block("old", "purple", 0.10, 0.80, shape="cuboid", z0=0.01)])
    after = _facts([box("bb", "brown", 0.15), block("old", "purple", 0.10, 0.80, shape="cuboid", z0=0.01),
                    block("c", "purple", 0.20, 0.80, shape="cuboid", z0=0.01)])
    bb = key_of(before, "bb")
    placed = [Placement(before.get(key_of(before, "c")), before.get(bb), "in",
                        tuple(before.get(k) for k in before.inside(bb)))]
    f = relabel(after, placed, S, _member, "block")
    assert f.get(key_of(after, "old")).labels["shape"] == "cuboid"
    assert f.get(key_of(after, "c")).labels["shape"] == "cylinder"


def test_the_box_is_found_again_even_with_a_wide_merged_object_nearer_its_old_centre():
    # two same-coloured blocks side by side in the box read as one wide "bag" right where the
    # box's centre was; the box itself was seen 1 cm off
    from task_helpers import Item

    small = dict(name="box", color="brown", shape="cuboid", material="paper", size=(0.15, 0.14, 0.07))
    before = _facts([block("g", "green", -0.2, shape="triangular"), Item("bb", xy=(0.15, 0.80), **small)])
    pair = Item("pp", "bag", "purple", "bag", "fabric", (0.11, 0.06, 0.05), (0.15, 0.80), 0.01)
    after = _facts([Item("bb", xy=(0.16, 0.80), **small), pair,
                    block("g", "green", 0.21, 0.80, shape="cuboid", z0=0.01)])
    placed = [Placement(before.get(key_of(before, "g")), before.get(key_of(before, "bb")))]
    f = relabel(after, placed, S, _member, "block")
    assert f.get(key_of(after, "g")).labels["shape"] == "triangular"


def test_a_placed_member_is_recalled_as_the_plan_grouped_it_not_as_it_was_read():
    # read "cuboid" when picked, grouped with the cylinders (a merged misread), put in their box
    before = _facts([block("c", "blue", -0.2, shape="cuboid"), box("bb", "brown", 0.15)])
    after = _facts([box("bb", "brown", 0.15), block("c", "blue", 0.15, 0.80, shape="cuboid", z0=0.01)])
    placed = [Placement(before.get(key_of(before, "c")), before.get(key_of(before, "bb")),
                        reading={"shape": "cylinder"})]
    f = relabel(after, placed, S, _member, "block")
    c = f.get(key_of(after, "c"))
    assert c.labels["shape"] == "cylinder" and c.recalled and c.labels["color"] == "blue"
    # the colour check that pairs the put with what is seen uses the colour as read
    recoloured = [Placement(placed[0].moved, placed[0].dest, reading={"color": "purple"})]
    g = relabel(after, recoloured, S, _member, "block")
    assert g.get(key_of(after, "c")).labels["color"] == "purple"
