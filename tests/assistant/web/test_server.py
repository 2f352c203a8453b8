"""The server through FastAPI's TestClient, driving the real Session (pybullet, Kinect, perception).

Every message type, bad messages (nothing changes), two tabs at once, a command while busy, a
tab closed mid-action, the origin and token checks, the transcript and the record.
"""
from __future__ import annotations

import base64
import json

import pytest
from starlette.websockets import WebSocketDisconnect

from assistant.web.messages import MAX_MESSAGE_BYTES
from web_helpers import TWO_RED, Reader, make_service

pytestmark = pytest.mark.slow


def fresh(ws) -> Reader:
    """A reader on a freshly loaded two-red-blocks scene, the session idle."""
    r = Reader(ws)
    r.ready()
    ws.send_json({"type": "scene", "name": TWO_RED.name})
    r.until("state", lambda m: m["state"]["scene"] == TWO_RED.name and not m["state"]["question"])
    r.idle()
    return r


def test_connect_say_and_see_the_grounding(served):
    client, service = served
    with client.websocket_connect("/ws") as ws:
        r = fresh(ws)
        state = service.state.snapshot()
        assert state["perception"]["objects"] and state["map"]["fov"] and state["scenes"][0] == TWO_RED.name
        ws.send_json({"type": "say", "text": "where is the green block in front", "ref": "a"})
        assert r.until("queued")["ref"] == "a"
        assert r.until("busy")["busy"] is True
        view = r.until("perception")["perception"]
        assert view["image"].startswith("data:image/jpeg;base64,") and all(o["outline"] for o in view["objects"])
        turn = r.until("turn")
        assert turn["ref"] == "a" and turn["grounded"] == "g1" and turn["view"] == view["seq"]
        g = turn["grounding"]
        assert g["target"] == "g1" and g["annotation"] and g["candidates"][0]["id"] == "g1"
        assert 0 < g["candidates"][0]["probability"] <= 1
        r.idle()


def test_ambiguity_is_a_question_and_a_click_answers_it(served):
    client, service = served
    with client.websocket_connect("/ws") as ws:
        r = fresh(ws)
        ws.send_json({"type": "say", "text": "pick up the red block"})
        turn = r.until("turn")
        q = turn["question"]
        assert q and {o["id"] for o in q["options"]} == {"r1", "r2"} and turn["holding"] is None
        right = next(o for o in q["options"] if o["id"] == "r2")
        r.idle()
        ws.send_json({"type": "answer", "segment": right["segment"], "ref": "click"})
        said = r.until("said")
        assert said["text"] == right["answer"]
        frames = []
        turn = r.until("turn")
        frames = [m for m in r.seen if m["type"] == "frame"]
        assert turn["ref"] == "click" and turn["grounded"] == "r2" and turn["holding"] == "r2"
        assert turn["question"] is None and service.session.holding() == "r2"
        # streamed while the arm moved (a pick takes 1-3 s of wall time; 6 fps is the cap, and renders
        # slow down when the test workers share the two cores)
        assert len(frames) >= 5 and turn["fps"] >= 3.0
        r.idle()
        ws.send_json({"type": "answer", "segment": right["segment"]})   # no question open now
        assert "no question is open" in r.until("error")["message"]


def test_bad_messages_get_an_error_and_change_nothing(served):
    client, service = served
    with client.websocket_connect("/ws") as ws:
        r = Reader(ws)
        r.ready()
        before = service.state.snapshot()
        holding = service.session.holding()
        bad = ["{oops", "[]", json.dumps({"type": "fly"}), json.dumps({"type": "say", "text": 3}),
               json.dumps({"type": "say"}), json.dumps({"type": "audio", "wav": "A" * (MAX_MESSAGE_BYTES + 10)})]
        for raw in bad:
            ws.send_text(raw)
            assert r.until("error")["kind"] == "bad_message"
        ws.send_bytes(b"\x00\xff")
        assert r.until("error")["kind"] == "bad_message"
        ws.send_json({"type": "scene", "name": "../../etc/passwd"})
        assert "no scene" in r.until("error")["message"]
        ws.send_json({"type": "forget", "task": "fly"})
        assert "can't forget" in r.until("error")["message"]
        ws.send_json({"type": "audio", "wav": "not base64!"})
        assert "base64" in r.until("error")["message"]
        ws.send_json({"type": "audio", "wav": base64.b64encode(b"hello world, not a wave file at all....").decode()})
        assert "not a WAV" in r.until("error")["message"]
        r.idle()
        after = service.state.snapshot()
        assert after["transcript"] == before["transcript"] and after["scene"] == before["scene"]
        assert after["turn"] == before["turn"] and service.session.holding() == holding


def test_two_tabs_share_the_session_and_a_command_while_busy_waits_its_turn(served):
    client, service = served
    with client.websocket_connect("/ws") as a, client.websocket_connect("/ws") as b:
        ra, rb = fresh(a), Reader(b)
        rb.ready()
        a.send_json({"type": "say", "text": "pick up the red block on the left", "ref": "first"})
        ra.until("busy", lambda m: m["busy"])
        b.send_json({"type": "say", "text": "where is the green block in front", "ref": "second"})
        assert rb.until("queued")["ahead"] >= 1
        turns = [rb.until("turn"), rb.until("turn")]             # tab b sees both, in order
        assert [t["ref"] for t in turns] == ["first", "second"]
        assert turns[0]["holding"] == "r1" and turns[1]["grounded"] == "g1"
        assert [t["ref"] for t in (ra.until("turn"), ra.until("turn"))] == ["first", "second"]
        assert {"busy", "said", "perception", "frame"} <= {m["type"] for m in rb.seen}


def test_a_tab_closed_mid_action_leaves_the_session_consistent(served):
    client, service = served
    with client.websocket_connect("/ws") as ws:
        r = fresh(ws)
        ws.send_json({"type": "say", "text": "pick up the red block on the right"})
        r.until("busy", lambda m: m["busy"])
    with client.websocket_connect("/ws") as ws:                   # the first tab is gone mid-pick
        r = Reader(ws)
        r.ready()
        if service.state.snapshot()["busy"]:
            r.idle()
        assert service.session.holding() == "r2"
        ws.send_json({"type": "say", "text": "put it down on the green block in front"})
        turn = r.until("turn")
        assert turn["holding"] is None and "green block" in turn["reply"]
        assert service.session.true_state()["r2"].supported_by == ("g1",)


def test_scene_picker_tasks_and_transcript(served):
    client, service = served
    with client.websocket_connect("/ws") as ws:
        r = Reader(ws)
        state = r.ready()
        assert "figure2.yaml" in state["scenes"]
        ws.send_json({"type": "hello", "ref": "h"})
        assert r.until("state", lambda m: m.get("ref") == "h")["state"]["ready"]
        ws.send_json({"type": "scene", "name": "figure2.yaml"})
        state = r.until("state", lambda m: m["state"]["scene"] == "figure2.yaml")["state"]
        assert len(state["perception"]["objects"]) >= 3 and service.session.holding() is None
        library = service.session.desk.library
        from tasks.definition import TaskDefinition

        word = next(iter(library.builtins), None)
        if word is not None:
            ws.send_json({"type": "forget", "task": word})
            assert "built in" in r.until("error")["message"]
        task = TaskDefinition.from_dict({"word": "tidy", "goal": "collect", "objects": {"name": "block", "attributes": {}},
                                         "relation": "in", "container": {"name": "box", "color": "white"},
                                         "taught_objects": 2}, "test")
        library.add(task)
        ws.send_json({"type": "say", "text": "what is tidy"})
        tasks = r.until("tasks")["tasks"]
        tidy = next(t for t in tasks if t["word"] == "tidy")
        assert tidy["description"] and not tidy["builtin"]
        ws.send_json({"type": "forget", "task": "tidy"})
        msg = r.until("tasks", lambda m: m.get("note"))
        assert "tidy" not in {t["word"] for t in msg["tasks"]} and "tidy" not in library
    text = client.get("/transcript")
    assert text.status_code == 200 and "attachment" in text.headers["content-disposition"]
    assert "**you>** pick up the red block" in text.text and "I forgot how to tidy." in text.text
    lines = [json.loads(x) for x in service.recorder.path.read_text().splitlines()]
    assert lines[0]["kind"] == "record" and {"scene", "turn"} <= {x["kind"] for x in lines}


def test_speech_goes_to_the_recogniser(served, tmp_path):
    from assistant.speech.synth import VOICES, available, synthesize

    voice = VOICES["en-us-140"]
    if not available(voice):
        pytest.skip("espeak-ng is not installed (make test installs it)")
    wav = synthesize("pick up the red block", voice, tmp_path / "say.wav")
    client, _ = served
    with client.websocket_connect("/ws") as ws:
        r = Reader(ws)
        r.ready()
        ws.send_json({"type": "audio", "wav": base64.b64encode(wav.read_bytes()).decode(), "ref": "mic"})
        heard = r.until("heard")
        assert heard["ref"] == "mic" and (heard["text"] or heard["reply"])
        if heard["text"] and not heard["confirm"]:
            assert r.until("turn")["say"] == heard["text"]


def test_other_origins_and_missing_tokens_are_refused(tmp_path):
    from fastapi.testclient import TestClient

    from assistant.web.app import create_app
    from assistant.web.security import Guard

    service = make_service(TWO_RED, tmp_path)
    service.start = lambda: None               # the gate is checked before any session is needed
    service.stop = lambda timeout=0: None
    with TestClient(create_app(service, Guard(token="s3cret"))) as client:
        with pytest.raises(WebSocketDisconnect) as e:
            with client.websocket_connect("/ws?token=s3cret", headers={"origin": "http://evil.example"}):
                pass
        assert e.value.code == 1008
        with pytest.raises(WebSocketDisconnect):
            with client.websocket_connect("/ws"):
                pass
        with client.websocket_connect("/ws?token=s3cret", headers={"origin": "http://testserver"}) as ws:
            assert ws.receive_json()["type"] == "state"
            ws.send_json({"type": "say", "text": "hello"})
            assert ws.receive_json()["kind"] == "not_ready"
        assert client.get("/transcript").status_code == 403
        assert client.get("/transcript?token=s3cret").status_code == 200
        assert client.get("/").status_code == 200 and "robot-assistant" in client.get("/").text
        assert client.get("/static/app.js").status_code == 200
