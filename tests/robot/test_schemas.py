"""The JSON Schemas of robot/schemas hold for every shipped example, and the loaders agree with them."""
from __future__ import annotations

from pathlib import Path

import pytest

from robot.config import REPO_ROOT
from tasks.errors import TaskLibraryError
from robot.errors import SceneError
from robot.schemas import NAMES, first_error, validator
from robot.scene import load_scene, parse_scene
from robot.yamlio import read_yaml_file
from tasks.definition import ContainerRef, MappingEntry, ObjectFilter, TaskDefinition
from tasks.library import TaskLibrary

SCENES = sorted(REPO_ROOT.glob("scenes/*.yaml")) + sorted((REPO_ROOT / "tests").glob("dialogs/scenes/*.yaml")) \
    + sorted((REPO_ROOT / "tests" / "data").glob("**/scenes/*.yaml"))
DIALOGS = sorted((REPO_ROOT / "tests" / "dialogs").glob("*.yaml"))
LEXICON = REPO_ROOT / "assistant" / "language" / "lexicon.yaml"


def _rel(p: Path) -> str:
    return str(p.relative_to(REPO_ROOT))


@pytest.mark.parametrize("name", NAMES)
def test_schemas_are_valid_draft_2020_12(name):
    validator(name)          # raises SchemaError if not


@pytest.mark.parametrize("path", SCENES, ids=_rel)
def test_every_shipped_scene_meets_the_schema_and_loads(path):
    assert SCENES and first_error(read_yaml_file(path, SceneError), "scene") is None
    load_scene(path)


@pytest.mark.parametrize("path", DIALOGS, ids=_rel)
def test_every_shipped_dialog_script_meets_the_schema(path):
    from assistant.dialog.script import load_script

    assert DIALOGS and first_error(read_yaml_file(path, SceneError, "dialog script"), "dialog") is None
    load_script(path)


def test_the_lexicon_meets_the_schema():
    assert first_error(read_yaml_file(LEXICON, SceneError, "lexicon", strict_bools=False), "lexicon") is None


def test_a_saved_task_library_meets_the_schema(tmp_path):
    lib = TaskLibrary(tmp_path / "tasks.yaml")
    lib.add(TaskDefinition("sort", "partition", ObjectFilter("block", {"color": "red"}), "in", "color", ("shape",),
                           "color", mapping=(MappingEntry("color", "red", ContainerRef("box", "brown")),),
                           taught_objects=4))
    lib.add(TaskDefinition("put away", "collect", ObjectFilter("cup"), container=ContainerRef("bucket", None)))
    lib.save()
    assert first_error(read_yaml_file(tmp_path / "tasks.yaml", TaskLibraryError), "tasks") is None


@pytest.mark.parametrize("data", [
    {"objects": [{"id": "o1", "name": "block", "color": "red"}]},                      # neither at nor on
    {"objects": [{"id": "o1", "name": "block", "color": "red", "at": [0, 0.7], "on": "o2"}]},
    {"objects": [{"id": "o1", "name": "block", "color": "red", "at": [0, 0.7], "colour": "red"}]},
    {"surface": "moon", "objects": []},
    {"objects": [{"id": "o1", "name": "block", "color": "red", "at": [0, "x"]}]},
])
def test_the_scene_schema_and_the_loader_refuse_the_same_files(data):
    assert first_error(data, "scene") is not None
    with pytest.raises(SceneError):
        parse_scene(data, "bad.yaml")


@pytest.mark.parametrize("data", [
    {"version": 2, "tasks": {"sort": {"word": "sort", "goal": ["partition"], "objects": {}}}, "count": 1},
    {"version": 2, "tasks": {"sort": {"word": "sort", "goal": "partition", "group_by": "color",
                                      "objects": {}, "mapping": 5}}, "count": 1},
    {"version": 2, "tasks": {"s": {"word": "s", "goal": "stack", "objects": {}, "taught_objects": "3"}}, "count": 1},
    {"version": 2, "tasks": {"s": {"word": "s", "goal": "partition", "objects": {}}}, "count": 1},
    {"version": 2, "tasks": {}},
    {"version": 3, "tasks": {}, "count": 0},
])
def test_wrongly_typed_task_libraries_are_refused_at_load(tmp_path, data):
    import yaml

    path = tmp_path / "tasks.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(TaskLibraryError) as err:
        TaskLibrary.load(path, builtins={})
    assert str(path) in str(err.value) and "\n" not in str(err.value)
