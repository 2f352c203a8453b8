"""A Fig. 11 session played in the browser view and recorded (`serve --record`) replays as a passing
dialog (`dialog --from-record`), every turn held to its recorded reply, grounding, hand and resting places."""
from __future__ import annotations

import json

import pytest
from web_helpers import FIGURE11, Reader, make_service

from assistant.dialog.script import load_script
from robot.config import REPO_ROOT

pytestmark = pytest.mark.slow


def test_a_served_figure11_session_is_recorded_and_replays(tmp_path, capsys):
    from fastapi.testclient import TestClient

    from assistant.cli import main
    from assistant.web.app import create_app

    script = load_script(REPO_ROOT / "assistant/dialog/demos/figure11.yaml")
    rec = tmp_path / "figure11.jsonl"
    with TestClient(create_app(make_service(FIGURE11, tmp_path, record=rec))) as client:
        with client.websocket_connect("/ws") as ws:
            r = Reader(ws)
            r.ready()
            for turn in script.turns:
                ws.send_json({"type": "say", "text": turn.say})
                assert r.until("turn")["ok"]
    lines = [json.loads(x) for x in rec.read_text().splitlines()]
    turns = [x for x in lines if x["kind"] == "turn"]
    assert [x["kind"] for x in lines[:2]] == ["record", "scene"] and len(turns) == 6
    first = turns[0]
    assert first["grounded"] == "o1" and first["holding"] == "o1" and len(first["perceived"]) == 5
    assert first["grounding"]["target"] == "o1" and first["grounding"]["candidates"]
    assert first["truth"]["o2"]["rests"] == "ground" and len(first["truth"]["o2"]["position"]) == 3
    assert turns[1]["truth"]["o1"]["rests"] == "on:o2" and turns[5]["truth"]["o5"]["rests"] == "on:o4"
    capsys.readouterr()
    assert main(["dialog", "--from-record", str(rec), "--tasks", str(tmp_path / "tasks.yaml")]) == 0
    assert "PASS" in capsys.readouterr().out
