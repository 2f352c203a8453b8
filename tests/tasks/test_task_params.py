"""Task parameters and composition on hand-built symbolic scenes: sort by size / material,
criteria with nothing to split on, tasks made of tasks, "clear the table" replayed on new objects."""
from __future__ import annotations

import pytest
from task_helpers import block, box, contents, fig12a, teach
from test_teaching import FIG12_STEPS

from tasks.composite import compose, leaves, run_sequence
from tasks.definition import SEQUENCE, ObjectFilter, TaskDefinition, TaskStep
from tasks.errors import TaskCompositionError, TaskLibraryError
from tasks.facts import facts_from_percept
from tasks.goals import describe
from tasks.library import TaskLibrary
from tasks.planner import plan
from tasks.replay import execute
from tasks.sizes import size_distribution, split_width
from tasks.symbolic import Item, SymbolicWorld
from tasks.verify import verify

SMALL, LARGE = (0.03, 0.03, 0.03), (0.065, 0.065, 0.06)


def _sort():
    return teach(fig12a(), "sort", FIG12_STEPS).close().task


def _sized_world(sizes, seed=3):
    colors = ["red", "green", "blue", "yellow"]
    xs = [-0.25, -0.1, 0.05, 0.2]
    return SymbolicWorld([block(f"b{i}", colors[i], xs[i], size=s) for i, s in enumerate(sizes)]
                         + [box("bb", "brown", -0.14), box("wb", "white", 0.14)], seed=seed)


def test_size_classes_split_at_the_widest_ratio_only_when_it_is_wide():
    assert split_width([0.03, 0.031, 0.065, 0.066]) == pytest.approx((0.031 * 0.065) ** 0.5)
    assert split_width([0.049, 0.05, 0.052]) is None                    # all about one size
    assert size_distribution(0.03, 0.045)["small"] > 0.99
    assert size_distribution(0.05, None) == {"medium": 1.0}
    f = facts_from_percept(_sized_world([SMALL, LARGE, SMALL, LARGE]).percept())
    sizes = {o.scene_id: o.labels.get("size") for o in f.objects.values()}
    assert sizes == {"b0": "small", "b1": "large", "b2": "small", "b3": "large", "bb": None, "wb": None}


def test_sort_by_size_after_a_colour_sort():
    task = _sort()
    w = _sized_world([SMALL, LARGE, LARGE, SMALL])
    p = plan(task, facts_from_percept(w.percept()), "size")
    assert not p.impossible and "the small blocks in" in p.sentence and "the large blocks in" in p.sentence
    r = execute(task, p, w.apply, w.percept)
    assert r.ok, r.sentence
    groups = sorted(map(sorted, contents(w).values()))
    assert groups == [["b0", "b3"], ["b1", "b2"]]
    assert verify(task, w.percept(), "size").ok
    assert describe(TaskDefinition("sort", "partition", ObjectFilter("block"), group_by="size")) == \
        "Put the blocks into containers so that each container holds one size."


def test_sort_by_material():
    items = [Item("p1", "block", "red", "cuboid", "plastic", xy=(-0.25, 0.62)),
             Item("w1", "block", "red", "cuboid", "wood", xy=(-0.1, 0.62)),
             Item("p2", "block", "green", "cuboid", "plastic", xy=(0.05, 0.62)),
             Item("f1", "block", "blue", "cuboid", "foam", xy=(0.2, 0.62)),
             box("bb", "brown", -0.2), box("wb", "white", 0.0), box("kb", "black", 0.2)]
    items[-3:] = [Item(b.id, b.name, b.color, b.shape, b.material, (0.15, 0.14, 0.06), (x, 0.80))
                  for b, x in zip(items[-3:], (-0.21, 0.0, 0.21))]
    w = SymbolicWorld(items, seed=5)
    task = _sort()
    p, = [plan(task, facts_from_percept(w.percept()), "material")]
    r = execute(task, p, w.apply, w.percept)
    assert r.ok, r.sentence
    assert sorted(map(sorted, contents(w).values())) == [["f1"], ["p1", "p2"], ["w1"]]


@pytest.mark.parametrize("criterion, sizes, words", [
    ("size", [(0.05, 0.05, 0.05), (0.051, 0.051, 0.05), (0.049, 0.049, 0.05)], "all about the same size (4.9-5.1 cm wide)"),
    ("material", [(0.05, 0.05, 0.05)] * 3, "they all have the same material (wood)"),
])
def test_a_criterion_with_nothing_to_split_on_is_refused(criterion, sizes, words):
    w = _sized_world(sizes)
    p = plan(_sort(), facts_from_percept(w.percept()), criterion)
    assert p.impossible and not p.moves and words in p.sentence, p.sentence
    assert w.moves == 0


def test_the_taught_criterion_still_sorts_one_colour_into_one_box():
    w = SymbolicWorld([block("y1", "yellow", -0.2), block("y2", "yellow", 0.1), box("bb", "brown", -0.14),
                       box("wb", "white", 0.14)], seed=2)
    p = plan(_sort(), facts_from_percept(w.percept()))
    assert not p.impossible and len(p.moves) == 2


# ---------------------------------------------------------------- composition
PUT_AWAY = TaskDefinition("put away", "collect", ObjectFilter("block"))
STACK = TaskDefinition("stack", "stack", ObjectFilter("block"), "on")
TIDY = [TaskStep("put away", ObjectFilter("block")), TaskStep("stack", ObjectFilter("cup"))]


def _lib(*tasks):
    known = {t.word: t for t in (PUT_AWAY, STACK, *tasks)}
    return known.get


def test_compose_reads_back_and_round_trips_through_the_library(tmp_path):
    tidy = compose("tidy up", TIDY, _lib())
    assert tidy.goal == SEQUENCE and describe(tidy) == "First put away the blocks, then stack the cups."
    lib = TaskLibrary(tmp_path / "tasks.yaml", builtins={})
    for t in (PUT_AWAY, STACK, tidy):
        lib.add(t)
    again = TaskLibrary.load(lib.save(), builtins={})
    assert again.get("tidy up") == tidy


def test_a_library_file_of_the_earlier_form_still_loads(tmp_path):
    path = tmp_path / "tasks.yaml"
    path.write_text("version: 2\ntasks:\n  sort: {word: sort, goal: partition, objects: {name: block, attributes: {}},"
                    " relation: in, group_by: color, taught_objects: 4}\ncount: 1\n")
    assert TaskLibrary.load(path, builtins={}).get("sort").steps == ()


def test_a_sequence_without_steps_in_the_file_is_refused(tmp_path):
    path = tmp_path / "tasks.yaml"
    path.write_text("version: 2\ntasks:\n  tidy: {word: tidy, goal: sequence, objects: {name: null, attributes: {}}}\n"
                    "count: 1\n")
    with pytest.raises(TaskLibraryError, match="steps"):
        TaskLibrary.load(path, builtins={})


def test_unknown_step_words_and_self_containment_are_refused():
    with pytest.raises(TaskCompositionError, match="I don't know how to juggle yet"):
        compose("tidy up", [TIDY[0], TaskStep("juggle", ObjectFilter("cup"))], _lib())
    with pytest.raises(TaskCompositionError, match="can't be a step of itself"):
        compose("tidy up", [TIDY[0], TaskStep("tidy up")], _lib())
    tidy = compose("tidy up", TIDY, _lib())
    clean = compose("clean", [TaskStep("tidy up")], _lib(tidy))
    with pytest.raises(TaskCompositionError, match="tidy up contains clean contains tidy up"):
        compose("tidy up", [TIDY[0], TaskStep("clean")], _lib(tidy, clean))
    assert [s.word for s in leaves(clean, _lib(tidy, clean))] == ["put away", "stack"]


def _tidy_world(cups=2, seed=7):
    items = [block("r", "red", -0.25, 0.55), block("g", "green", -0.05, 0.55), box("bb", "brown", -0.14)]
    for i in range(cups):
        items.append(Item(f"c{i}", "cup", "white", "cylinder", "ceramic", (0.058, 0.058, 0.08), (0.1 + 0.1 * i, 0.55)))
    return SymbolicWorld(items, seed=seed)


def test_a_composed_task_runs_its_steps_in_order():
    get = _lib()
    tidy = compose("tidy up", TIDY, get)
    w = _tidy_world()
    r = run_sequence(tidy, get, w.apply, w.percept)
    assert r.ok and r.failed is None, r.sentence
    assert contents(w) == {"bb": {"r", "g"}}
    assert [s.moves for s in r.reports] == [2, 1] and r.sentence.startswith("Done, tidy up in 2 steps: 1. put away")


def test_a_failed_step_stops_and_says_which_and_what_state():
    get = _lib()
    tidy = compose("tidy up", [TaskStep("stack", ObjectFilter("cup")), TIDY[0]], get)
    w = _tidy_world(cups=0)
    r = run_sequence(tidy, get, w.apply, w.percept)
    assert not r.ok and r.failed == 1 and w.moves == 0
    assert r.sentence == ("I stopped tidy up at step 1 of 2 (stack the cups): I can't stack the cups: I need at least two and I see 0. "
                          "Not started: put away the blocks.")
    tidy = compose("tidy up", TIDY, get)
    r = run_sequence(tidy, get, w.apply, w.percept)
    assert not r.ok and r.failed == 2
    assert "Step 1 (put away the blocks) is done: the blocks are all in the brown box." in r.sentence


# ---------------------------------------------------------------- clear the table
def test_clear_the_table_taught_once_replays_on_other_objects():
    taught = SymbolicWorld([block("r", "red", -0.2, 0.55),
                            Item("a", "apple", "red", "ellipsoid", "natural", (0.06, 0.06, 0.056), (0.0, 0.55)),
                            box("bb", "brown", 0.1)], seed=1)
    result = teach(taught, "clear", [("r", "in", "bb"), ("a", "in", "bb")], name=None).close()
    task = result.task
    assert task.goal == "collect" and task.objects == ObjectFilter()
    assert describe(task) == "Put all the objects into one container (I was shown the brown box)."
    new = SymbolicWorld([Item("c", "cup", "white", "cylinder", "ceramic", (0.058, 0.058, 0.08), (-0.25, 0.55)),
                         Item("t", "can", "red", "cylinder", "metal", (0.05, 0.05, 0.08), (-0.1, 0.55)),
                         block("y", "yellow", 0.05, 0.55), box("wb", "white", 0.15), ], seed=9)
    p = plan(task, facts_from_percept(new.percept()))
    r = execute(task, p, new.apply, new.percept)
    assert r.ok and len(r.moves) == 3, r.sentence
    assert contents(new) == {"wb": {"c", "t", "y"}}
