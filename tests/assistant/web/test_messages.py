"""The WebSocket message contract (assistant/web/messages.py): every type parses, every bad message is refused."""
from __future__ import annotations

import json

import pytest

from assistant.web.messages import (MAX_MESSAGE_BYTES, MAX_TEXT_CHARS, MESSAGES, Answer, Audio, Forget, Hello,
                                    LoadScene, MessageError, Say, parse_client)


@pytest.mark.parametrize("raw, cls", [
    ({"type": "hello"}, Hello),
    ({"type": "say", "text": "pick up the red block", "ref": "r1"}, Say),
    ({"type": "answer", "segment": 2}, Answer),
    ({"type": "audio", "wav": "UklGRg=="}, Audio),
    ({"type": "scene", "name": "figure2.yaml"}, LoadScene),
    ({"type": "forget", "task": "sort"}, Forget),
])
def test_every_type_parses(raw, cls):
    msg = parse_client(json.dumps(raw))
    assert type(msg) is cls and msg.type == raw["type"]
    assert msg.ref == raw.get("ref")


def test_every_registered_type_is_covered():
    assert set(MESSAGES) == {"hello", "say", "answer", "audio", "scene", "forget"}


@pytest.mark.parametrize("raw, words", [
    ("{not json", "not JSON"),
    ("[1, 2]", "JSON object"),
    ('"say"', "JSON object"),
    ('{"text": "hi"}', "unknown message type"),
    ('{"type": "launch"}', "unknown message type 'launch'"),
    ('{"type": 3}', "unknown message type"),
    ('{"type": "say"}', "needs the field 'text'"),
    ('{"type": "say", "text": 5}', "must be str"),
    ('{"type": "say", "text": "   "}', "empty"),
    ('{"type": "answer", "segment": "1"}', "must be int"),
    ('{"type": "answer", "segment": true}', "must be int"),
    ('{"type": "say", "text": "hi", "extra": 1}', "no field 'extra'"),
    ('{"type": "say", "text": "hi", "ref": 7}', "must be str"),
    (json.dumps({"type": "say", "text": "x" * (MAX_TEXT_CHARS + 1)}), "at most"),
    (b"\xff\xfe", "not JSON"),
])
def test_bad_messages_are_refused_with_a_reason(raw, words):
    with pytest.raises(MessageError, match=words):
        parse_client(raw)


def test_size_limit_is_checked_before_decoding():
    raw = '{"type": "audio", "wav": "' + "A" * MAX_MESSAGE_BYTES + '"}'
    with pytest.raises(MessageError, match="over the limit"):
        parse_client(raw)


def test_server_messages_may_carry_a_kind():
    from assistant.web.messages import error, server

    assert error("no", "r1", "not_ready") == {"type": "error", "message": "no", "kind": "not_ready", "ref": "r1"}
    assert server("x", kind="k", type_="t")["kind"] == "k"
