"""Session records (`--record FILE`) and their replay (`dialog --from-record FILE`), assistant/dialog/record.py."""
from __future__ import annotations

import json

import pytest

from assistant.dialog.record import expectations, read_record, script_from_record
from robot.config import REPO_ROOT
from assistant.dialog.errors import DialogScriptError



def write(path, *lines) -> None:
    path.write_text("".join(json.dumps(x) + "\n" if isinstance(x, dict) else x + "\n" for x in lines))


def test_expectations_are_the_recorded_outcome():
    turn = {"reply": "OK, I put the red object (o1) on it.", "grounded": "o1", "holding": None,
            "truth": {"o1": {"rests": "on:o2"}, "o2": {"rests": "ground"}, "o3": {"rests": "in:b1"},
                      "b1": {"rests": "ground"}, "o4": {"rests": None}}}
    e = expectations(turn)
    assert e["reply"] == r"^OK,\ I\ put\ the\ red\ object\ \(o1\)\ on\ it\.$"
    assert e["grounded"] == "o1" and e["holding"] is None
    assert e["on"] == [["o1", "o2"]] and e["in"] == [["o3", "b1"]] and e["on_ground"] == ["b1", "o2"]


def test_a_record_becomes_a_script(tmp_path):
    scene = REPO_ROOT / "assistant/dialog/demos/scene_figure11.yaml"
    rec = tmp_path / "r.jsonl"
    turn = {"schema": 1, "kind": "turn", "say": "pick up the red object", "reply": "OK.", "grounded": "o1",
            "holding": "o1", "truth": {}}
    write(rec, {"schema": 1, "kind": "record", "version": 1}, {"schema": 1, "kind": "scene", "scene": str(scene)},
          turn, {"schema": 1, "kind": "scene", "scene": str(scene)}, turn)
    script = script_from_record(rec)
    assert script.scene == scene and [t.say for t in script.turns] == [turn["say"], None, turn["say"]]
    assert script.turns[1].scene == scene and script.turns[2].expect["holding"] == "o1"


@pytest.mark.parametrize("lines, words", [
    ([], "not a record file"),
    (['{"schema": 1, "kind": "scene", "scene": "x"}'], "not a record file"),
    (['{"schema": 1, "kind": "record", "version": 1}', "{oops"], "line 2 is not JSON"),
    (['{"schema": 1, "kind": "record", "version": 1}', '{"kind": "dance"}'], "line 2 is not a record line"),
    (['{"schema": 1, "kind": "record", "version": 1}'], "has no scene"),
    (['{"schema": 1, "kind": "record", "version": 1}', '{"kind": "turn", "say": "hi"}'], "before any scene"),
    (['{"schema": 1, "kind": "record", "version": 1}', '{"kind": "scene", "scene": "/no/such.yaml"}'], "missing"),
])
def test_bad_records_are_refused_naming_the_file(tmp_path, lines, words):
    rec = tmp_path / "bad.jsonl"
    write(rec, *lines)
    with pytest.raises(DialogScriptError, match=words):
        script_from_record(rec)
    with pytest.raises(DialogScriptError, match="no such record"):
        read_record(tmp_path / "none.jsonl")


@pytest.mark.slow
def test_chat_records_and_the_record_replays(tmp_path, capsys, monkeypatch):
    """`chat --record` from a pipe; the record replays (the served Fig. 11 session: tests/assistant/web)."""
    import io

    from assistant.cli import main

    rec = tmp_path / "chat.jsonl"
    monkeypatch.setattr("sys.stdin", io.StringIO("where is the blue block\nwhat is glorp\n"))
    assert main(["chat", "--scene", str(REPO_ROOT / "assistant/dialog/demos/scene_figure11.yaml"),
                 "--record", str(rec), "--tasks", str(tmp_path / "tasks.yaml")]) == 0
    turns = [json.loads(x) for x in rec.read_text().splitlines()][2:]
    assert [t["say"] for t in turns] == ["where is the blue block", "what is glorp"]
    assert turns[0]["grounded"] == "o5" and turns[0]["grounding"]["target"] == "o5" and turns[0]["perceived"]
    capsys.readouterr()
    assert main(["dialog", "--from-record", str(rec), "--tasks", str(tmp_path / "tasks.yaml")]) == 0
    assert "PASS" in capsys.readouterr().out
