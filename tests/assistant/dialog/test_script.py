"""Dialog-script loading: the contract's keys, paths relative to the script, clear errors."""
from __future__ import annotations

import pytest

from assistant.dialog.script import load_script
from assistant.dialog.errors import DialogScriptError

SCENE = "surface: ground\nobjects:\n  - {id: o1, name: block, color: red, at: [0.0, 0.7]}\n"


def write(tmp_path, text):
    (tmp_path / "s.yaml").write_text(SCENE)
    f = tmp_path / "d.yaml"
    f.write_text(text)
    return f


def test_loads_turns_and_resolves_scenes(tmp_path):
    f = write(tmp_path, "name: t\nscene: s.yaml\nturns:\n  - say: pick up the red block\n"
                        "    expect: {holding: o1}\n  - scene: s.yaml\n")
    s = load_script(f)
    assert s.name == "t" and s.scene == (tmp_path / "s.yaml").resolve()
    assert s.turns[0].say == "pick up the red block" and s.turns[0].expect == {"holding": "o1"}
    assert s.turns[1].scene == (tmp_path / "s.yaml").resolve() and s.turns[1].say is None


@pytest.mark.parametrize("text, match", [
    ("scene: s.yaml\nturns:\n  - sey: hi\n", r"turn 1: unknown key 'sey'"),
    ("scene: nope.yaml\nturns: []\n", r"'nope.yaml' not found"),
    ("scene: s.yaml\nturns:\n  - say: hi\n    expect: {holdin: o1}\n", r"unknown expect key 'holdin'"),
    ("scene: s.yaml\nturns:\n  - expect: {holding: o1}\n", r"needs 'say' or 'scene'"),
    ("turns: []\n", r"needs 'scene'"),
    ("scene: s.yaml\nturns: [\n", r"not valid YAML"),
])
def test_errors_name_file_and_turn(tmp_path, text, match):
    with pytest.raises(DialogScriptError, match=match):
        load_script(write(tmp_path, text))
