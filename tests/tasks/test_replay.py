"""Planning and replay on new symbolic setups: assignment, ordering, impossible goals, verification."""
from __future__ import annotations

from task_helpers import block, box, contents, fig12a, key_of, teach
from test_teaching import FIG12_STEPS

from tasks.definition import ObjectFilter, TaskDefinition
from tasks.facts import Location, facts_from_percept
from tasks.planner import Move, plan
from tasks.replay import execute
from tasks.symbolic import SymbolicWorld
from tasks.verify import verify


def _sort_task():
    return teach(fig12a(), "sort", FIG12_STEPS).close().task


def _replay(task, world, criterion=None, container=None):
    facts = facts_from_percept(world.percept())
    p = plan(task, facts, criterion, container)
    return p, execute(task, p, world.apply, world.percept)


def test_sort_replays_on_new_colors_with_three_of_one_color():
    w = SymbolicWorld([block("y1", "yellow", -0.25), block("y2", "yellow", -0.1), block("b1", "blue", 0.0),
                       block("y3", "yellow", 0.2), box("rb", "red", -0.15), box("kb", "black", 0.15)], seed=4)
    p, r = _replay(_sort_task(), w)
    assert not p.impossible and len(p.moves) == 4
    assert r.ok and r.replans == 0 and len(r.moves) == 4, r.sentence
    c = contents(w)
    assert sorted(map(sorted, c.values())) == [["b1"], ["y1", "y2", "y3"]]


def test_taught_mapping_kept_when_same_values_and_containers_appear():
    # white box nearer the red blocks: minimal travel alone would put red in white
    w = SymbolicWorld([block("r1", "red", -0.2), block("r2", "red", -0.1), block("g1", "green", 0.1),
                       box("wb", "white", -0.15), box("bb", "brown", 0.15)], seed=5)
    p, r = _replay(_sort_task(), w)
    assert r.ok
    assert contents(w) == {"bb": {"r1", "r2"}, "wb": {"g1"}}
    assert "the red blocks in the brown box" in p.sentence


def test_minimal_travel_assignment_for_new_containers():
    w = SymbolicWorld([block("r1", "red", -0.25), block("r2", "red", -0.15), block("g1", "green", 0.2),
                       box("pb", "pink", -0.18), box("ob", "orange", 0.18)], seed=6)
    _, r = _replay(_sort_task(), w)
    assert r.ok and contents(w) == {"pb": {"r1", "r2"}, "ob": {"g1"}}


def test_sort_by_shape_reuses_task_with_attribute_replaced():
    w = SymbolicWorld([block("a", "red", -0.25, shape="cuboid"), block("b", "green", -0.1, shape="triangular"),
                       block("c", "green", 0.05, shape="cuboid"), block("d", "red", 0.2, shape="triangular"),
                       box("bb", "brown", -0.15), box("wb", "white", 0.15)], seed=7)
    task = _sort_task()
    _, r = _replay(task, w, criterion="shape")
    assert r.ok, r.sentence
    assert sorted(map(sorted, contents(w).values())) == [["a", "c"], ["b", "d"]]
    assert verify(task, w.percept(), "shape").ok and not verify(task, w.percept()).ok


def test_impossible_goals_give_a_sentence_and_no_motion():
    task = _sort_task()
    w = SymbolicWorld([block("a", "red", -0.2), block("b", "green", 0.0), block("c", "blue", 0.2),
                       box("bb", "brown", -0.15), box("wb", "white", 0.15)])
    p, r = _replay(task, w)
    assert p.impossible and p.moves == []
    assert p.sentence == "I can't sort the blocks by color: there are 3 colors but only 2 containers."
    assert not r.ok and w.moves == 0
    empty = SymbolicWorld([box("bb", "brown", -0.15)])
    p2 = plan(task, facts_from_percept(empty.percept()))
    assert p2.impossible and p2.sentence == "I see no blocks to sort."
    nobox = SymbolicWorld([block("a", "red", 0.0)])
    assert plan(task, facts_from_percept(nobox.percept())).sentence == "I can't sort the blocks: I see no containers."


def test_objects_already_in_place_are_skipped():
    w = SymbolicWorld([box("bb", "brown", -0.15), box("wb", "white", 0.15),
                       block("r1", "red", -0.15, 0.82, z0=0.01), block("r2", "red", 0.0), block("g1", "green", 0.2)])
    p, r = _replay(_sort_task(), w)
    assert len(p.moves) == 2 and r.ok and contents(w) == {"bb": {"r1", "r2"}, "wb": {"g1"}}


def test_what_is_stacked_on_an_object_moves_first():
    w = SymbolicWorld([block("r1", "red", -0.1), block("g1", "green", -0.1, z0=0.05), block("r2", "red", 0.1),
                       box("bb", "brown", -0.15), box("wb", "white", 0.15)], seed=8)
    facts = facts_from_percept(w.percept())
    p = plan(_sort_task(), facts)
    order = [facts.get(m.obj).scene_id for m in p.moves]
    assert order.index("g1") < order.index("r1")
    _, r = _replay(_sort_task(), w)
    assert r.ok


def test_foreign_object_on_a_block_is_cleared_to_the_ground():
    from tasks.symbolic import Item
    cup = Item("cup", "cup", "white", "cylinder", "ceramic", (0.04, 0.04, 0.06), (-0.1, 0.62), 0.05)
    w = SymbolicWorld([block("r1", "red", -0.1), cup, block("g1", "green", 0.1),
                       box("bb", "brown", -0.15), box("wb", "white", 0.15)], seed=9)
    facts = facts_from_percept(w.percept())
    p = plan(_sort_task(), facts)
    assert p.moves[0] == Move(key_of(facts, "cup"), "ground", key_of(facts, "r1"), "clear")
    _, r = _replay(_sort_task(), w)
    assert r.ok and len(r.moves) == 3


def test_put_away_replays_with_another_container():
    w = SymbolicWorld([block("a", "red", -0.2), block("b", "green", 0.0), box("bb", "brown", 0.15)])
    task = teach(w, "put away", [("a", "in", "bb"), ("b", "in", "bb")]).close().task
    w2 = SymbolicWorld([block("x", "blue", -0.2), block("y", "yellow", -0.05), block("z", "blue", 0.05),
                        box("bk", "black", 0.18, name="bucket")], seed=10)
    p, r = _replay(task, w2)
    assert r.ok and contents(w2) == {"bk": {"x", "y", "z"}} and "black bucket" in p.sentence
    # two containers: the one named by the caller wins; otherwise one looking like the taught box
    w3 = SymbolicWorld([block("x", "blue", -0.2), box("bk", "black", 0.18, name="bucket"),
                        box("wb", "white", -0.1)], seed=11)
    f3 = facts_from_percept(w3.percept())
    assert plan(task, f3).moves[0].dest == key_of(f3, "wb")
    assert plan(task, f3, container=key_of(f3, "bk")).moves[0].dest == key_of(f3, "bk")


def _stack_task(sizes=None):
    sizes = sizes or [(0.05, 0.05, 0.05)] * 3
    w = SymbolicWorld([block("a", "red", -0.2, size=sizes[0]), block("b", "green", 0.0, size=sizes[1]),
                       block("c", "blue", 0.15, size=sizes[2])])
    return teach(w, "stack", [("b", "on", "a"), ("c", "on", "b")]).close().task


def _tower(world):
    f = facts_from_percept(world.percept())
    from tasks.goals.stack import towers
    return [[f.get(k).scene_id for k in t] for t in towers(f, [k for k in f.keys() if not f.get(k).container])]


def test_stack_taught_on_three_replays_on_four():
    task = _stack_task()
    w = SymbolicWorld([block("p", "red", -0.2), block("q", "yellow", -0.05), block("r", "green", 0.1),
                       block("s", "blue", 0.25)], seed=12)
    p, r = _replay(task, w)
    assert r.ok and len(r.moves) == 3 and r.planned_moves == 3, r.sentence
    assert len(_tower(w)) == 1 and len(_tower(w)[0]) == 4


def test_stack_keeps_an_existing_tower_and_orders_by_size():
    task = _stack_task([(0.07, 0.07, 0.05), (0.055, 0.055, 0.05), (0.04, 0.04, 0.04)])
    assert task.order == "largest_bottom"
    # a wrong two-level tower (small under big) must be rebuilt big-first
    w = SymbolicWorld([block("s", "red", -0.2, size=(0.04, 0.04, 0.04)),
                       block("b", "green", -0.2, size=(0.07, 0.07, 0.05), z0=0.04),
                       block("m", "blue", 0.1, size=(0.055, 0.055, 0.05)),
                       block("h", "pink", 0.25, size=(0.065, 0.065, 0.05))], seed=13)
    _, r = _replay(task, w)
    assert r.ok, r.sentence
    assert _tower(w) == [["b", "h", "m", "s"]]


def test_tower_rebuild_breaks_the_dependency_cycle():
    task = TaskDefinition("stack", "stack", ObjectFilter("block"), relation="on", order="largest_bottom")
    # a(big) b(mid) c(small) stacked the wrong way: c bottom, a top -> needs a trip to the ground
    w = SymbolicWorld([block("c", "red", 0.0, size=(0.04, 0.04, 0.04)),
                       block("b", "green", 0.0, size=(0.055, 0.055, 0.05), z0=0.04),
                       block("a", "blue", 0.0, size=(0.07, 0.07, 0.05), z0=0.09)], seed=14)
    facts = facts_from_percept(w.percept())
    p = plan(task, facts)
    assert not p.impossible
    assert [(facts.get(m.obj).scene_id, m.dest_kind) for m in p.moves][0] == ("a", "ground")
    _, r = _replay(task, w)
    assert r.ok and _tower(w) == [["a", "b", "c"]]


def test_already_done_is_nothing_to_do():
    task = _stack_task()
    w = SymbolicWorld([block("a", "red", 0.0), block("b", "green", 0.0, z0=0.05)])
    p = plan(task, facts_from_percept(w.percept()))
    assert p.moves == [] and p.sentence.startswith("Nothing to do")


def test_failed_moves_are_capped_and_reported():
    task = _sort_task()
    w = SymbolicWorld([block("r1", "red", -0.2), box("bb", "brown", -0.15)])
    facts = facts_from_percept(w.percept())
    from tasks.replay import StepOutcome
    r = execute(task, plan(task, facts), lambda m, f: StepOutcome(False, "the block slipped"), w.percept)
    assert not r.ok and r.replans == 4 and len(r.moves) == 4
    assert "the block slipped" in r.sentence and w.moves == 0
    assert Location("ground") == facts.location(key_of(facts, "r1"))


def test_quantified_objects_can_be_replaced_at_replay():
    from tasks.symbolic import Item
    cups = [Item(f"u{i}", "cup", c, "cylinder", "ceramic", (0.058, 0.058, 0.08), (x, 0.6))
            for i, (c, x) in enumerate([("red", -0.2), ("blue", 0.0), ("red", 0.2)])]
    w = SymbolicWorld(cups + [block("k", "green", 0.1, 0.52), box("bb", "brown", -0.15), box("wb", "white", 0.15)])
    p, r = _replay_objects(_sort_task(), w, ObjectFilter("cup"))
    assert r.ok and "the red cups" in p.sentence
    assert sorted(map(sorted, contents(w).values())) == [["u0", "u2"], ["u1"]]


def _replay_objects(task, world, objects):
    p = plan(task, facts_from_percept(world.percept()), objects=objects)
    return p, execute(task, p, world.apply, world.percept)


def test_objects_vanishing_into_containers_are_remembered_and_said_so():
    class Hiding(SymbolicWorld):
        def percept(self):
            p = super().percept()
            p.objects = [o for o in p.objects if self.items[o.id].container or self.items[o.id].z0 == 0.0]
            for i, o in enumerate(p.objects):
                o.segment = i
            return p

    w = Hiding([block("r1", "red", -0.2), block("g1", "green", 0.1), box("bb", "brown", -0.15), box("wb", "white", 0.15)])
    p, r = _replay(_sort_task(), w)
    assert r.ok and len(r.moves) == 2 and "2 of them I can't make out" in r.sentence, r.sentence
    assert contents(SymbolicWorld(list(w.items.values()))) == {"bb": {"r1"}, "wb": {"g1"}}


def test_replay_keeps_a_bound_container_that_turns_unrecognisable():
    class Misread(SymbolicWorld):
        """Once it holds something, the brown box reads as a red bag (merged with its contents)."""

        def percept(self):
            p = super().percept()
            full = any(self.items[o.id].z0 > 0 and abs(self.items[o.id].xy[0] + 0.15) < 0.1 for o in p.objects)
            for o in p.objects:
                if o.id == "bb" and full:
                    o.labels["name"] = {"bag": 0.6, "box": 0.3}
                    o.labels["color"] = {"red": 0.7, "brown": 0.3}
            return p

    w = Misread([block("r1", "red", -0.2), block("r2", "red", 0.0), block("g1", "green", 0.1),
                 box("bb", "brown", -0.15), box("wb", "white", 0.15)], seed=15)
    p, r = _replay(_sort_task(), w)
    assert r.ok and len(r.moves) == 3 and r.replans == 0, r.sentence
    assert contents(SymbolicWorld(list(w.items.values()))) == {"bb": {"r1", "r2"}, "wb": {"g1"}}


def test_a_misread_shape_does_not_make_sorting_by_shape_impossible():
    w = SymbolicWorld([block("a", "red", -0.2, shape="cuboid"), block("b", "green", 0.0, shape="triangular"),
                       block("c", "blue", 0.2, shape="cuboid"), box("bb", "brown", -0.15), box("wb", "white", 0.15)])
    p0 = w.percept()
    for o in p0.objects:
        if o.id == "c":
            o.labels["shape"] = {"arch": 0.5, "cuboid": 0.4, "triangular": 0.1}
    task = _sort_task()
    p = plan(task, facts_from_percept(p0), "shape")
    assert not p.impossible, p.sentence
    facts = facts_from_percept(p0)
    dest = {facts.get(m.obj).scene_id: m.dest for m in p.moves}
    assert dest["a"] == dest["c"] != dest["b"]
    assert p.readings[key_of(facts, "c")] == {"shape": "cuboid"}      # what a put of c is recalled as
