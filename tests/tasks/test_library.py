"""Task library: exact round trip, atomic writes, corrupt files reported and survived."""
from __future__ import annotations

import pytest
from task_helpers import fig12a, teach
from test_teaching import FIG12_STEPS

from tasks.errors import TaskLibraryError
from tasks.definition import ContainerRef, MappingEntry, ObjectFilter, TaskDefinition
from tasks.library import TaskLibrary

TASKS = [
    TaskDefinition("sort", "partition", ObjectFilter("block"), "in", "color", ("shape",), "color",
                   mapping=(MappingEntry("color", "red", ContainerRef("box", "brown")),
                            MappingEntry("color", "green", ContainerRef("box", "white"))), taught_objects=4),
    TaskDefinition("put away", "collect", ObjectFilter("cup", {"color": "red"}), container=ContainerRef("bucket", None),
                   taught_objects=2),
    TaskDefinition("stack", "stack", ObjectFilter("block"), "on", order="largest_bottom", taught_objects=3),
]


def test_round_trip_is_exact(tmp_path):
    lib = TaskLibrary(tmp_path / "tasks.yaml")
    for t in TASKS:
        lib.add(t)
    lib.add(teach(fig12a(), "sorting", FIG12_STEPS).close().task)
    path = lib.save()
    again = TaskLibrary.load(path, builtins={})
    assert again == TaskLibrary(path, lib.tasks, {}) and again.get("stack") == TASKS[2]
    assert again.names() == ["put away", "sort", "sorting", "stack"]
    again.save()
    assert TaskLibrary.load(path, builtins={}) == again
    assert [p.name for p in tmp_path.iterdir() if not p.name.endswith(".lock")] == ["tasks.yaml"]   # no temps


def test_missing_and_empty_files_are_empty_libraries(tmp_path):
    assert TaskLibrary.load(tmp_path / "none.yaml", builtins={}).names() == []
    (tmp_path / "empty.yaml").write_text("")
    assert TaskLibrary.load(tmp_path / "empty.yaml", builtins={}).names() == []


@pytest.mark.parametrize("text, fragment", [
    ("tasks: [unclosed", "not valid YAML"),
    ("- a list\n", "must be a mapping"),
    ("version: 1\ntasks:\n  sort: {word: sort, goal: juggle, objects: {name: block}}\n", "goal is 'juggle'"),
    ("version: 1\ntasks:\n  sort: {word: sort, goal: partition, objects: {name: block}, colour: red}\n", "unknown key"),
    ("version: 1\ntasks:\n  sort: {word: stack, goal: stack, objects: {name: block}}\n", "must agree"),
])
def test_corrupt_file_names_the_file(tmp_path, text, fragment):
    path = tmp_path / "tasks.yaml"
    path.write_text(text)
    with pytest.raises(TaskLibraryError) as err:
        TaskLibrary.load(path, builtins={})
    assert str(path) in str(err.value) and fragment in str(err.value)


def test_app_starts_with_builtins_and_keeps_the_corrupt_file(tmp_path):
    path = tmp_path / "tasks.yaml"
    path.write_text("tasks: [unclosed")
    lib, warning = TaskLibrary.load_or_empty(path, builtins={"stack": TASKS[2]})
    assert warning and str(path) in warning and lib.names() == ["stack"] and lib.corrupt
    lib.add(TASKS[0])
    lib.save()
    assert (tmp_path / "tasks.yaml.corrupt").read_text() == "tasks: [unclosed"
    assert TaskLibrary.load(path, builtins={}).names() == ["sort"]
    ok, none = TaskLibrary.load_or_empty(path, builtins={})
    assert none is None and ok.get("sort") == TASKS[0]


def test_unwritable_target_is_a_library_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(TaskLibraryError):
        TaskLibrary(blocker / "tasks.yaml").save()


def test_tasks_learned_from_numpy_labels_serialise(tmp_path):
    import numpy as np

    from tasks.facts import facts_from_percept
    from tasks.symbolic import SymbolicWorld
    from task_helpers import block, box

    w = SymbolicWorld([block("a", "red", -0.2), box("bb", "brown", 0.15)])
    p = w.percept()
    for o in p.objects:
        o.labels = {k: {np.str_(lab): np.float64(v) for lab, v in d.items()} for k, d in o.labels.items()}
    f = facts_from_percept(p)
    assert all(type(v) is str for o in f.objects.values() for v in o.labels.values())
    from tasks.episode import TeachingEpisode
    from task_helpers import key_of
    from tasks.planner import Move
    ep = TeachingEpisode("put away", ObjectFilter("block"))
    m = Move(key_of(f, "a"), "in", key_of(f, "bb"))
    w.apply(m, f)
    ep.record("put", m.obj, "in", m.dest, p, w.percept())
    lib = TaskLibrary(tmp_path / "t.yaml")
    lib.add(ep.close().task)
    assert TaskLibrary.load(lib.save(), builtins={}) == TaskLibrary(tmp_path / "t.yaml", lib.tasks, {})
