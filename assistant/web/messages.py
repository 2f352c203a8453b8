"""The WebSocket messages of the browser view: typed dataclasses, one per ``type``, and their parser.

A client message is one JSON object with a ``type`` and that type's fields. ``parse_client``
turns raw text into a message dataclass or raises ``MessageError`` (too large, not JSON, not an
object, unknown type, a missing or wrongly typed field); the server answers such a message with
an ``error`` and changes nothing. Server messages are plain dicts built by ``server``.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, fields
from typing import Any, ClassVar

from robot.errors import RobotAssistantError

MAX_MESSAGE_BYTES = 2 * 1024 * 1024      # a 30 s, 16 kHz, 16-bit WAV in base64 is about 1.3 MB
MAX_TEXT_CHARS = 1000


class MessageError(RobotAssistantError):
    """A WebSocket message the server cannot accept (it changes nothing)."""

    kind = "bad_message"


@dataclass
class ClientMessage:
    type: ClassVar[str]
    ref: str | None = None                    # an optional client tag echoed in the answer


@dataclass
class Hello(ClientMessage):
    """Ask for the whole state again (the server sends it on connect too)."""

    type: ClassVar[str] = "hello"


@dataclass
class Say(ClientMessage):
    """A typed utterance: queued and answered in turn."""

    type: ClassVar[str] = "say"
    text: str = ""


@dataclass
class Answer(ClientMessage):
    """A click on a clarification button: the candidate's perceived segment."""

    type: ClassVar[str] = "answer"
    segment: int = -1


@dataclass
class Audio(ClientMessage):
    """A recording from the page's microphone: a WAV file in base64 (16 kHz mono from the page)."""

    type: ClassVar[str] = "audio"
    wav: str = ""


@dataclass
class LoadScene(ClientMessage):
    """Start a new scene from the picker's list (by the name the list shows)."""

    type: ClassVar[str] = "scene"
    name: str = ""


@dataclass
class Forget(ClientMessage):
    """Remove a learned task from the library."""

    type: ClassVar[str] = "forget"
    task: str = ""


MESSAGES: dict[str, type[ClientMessage]] = {m.type: m for m in (Hello, Say, Answer, Audio, LoadScene, Forget)}
_TYPES = {"str": str, "int": int, "str | None": (str, type(None))}


def parse_client(raw: str | bytes) -> ClientMessage:
    """The message in ``raw``; MessageError says what is wrong and how to send it right."""
    size = len(raw.encode("utf-8") if isinstance(raw, str) else raw)
    if size > MAX_MESSAGE_BYTES:
        raise MessageError(f"message of {size:,} bytes is over the limit of {MAX_MESSAGE_BYTES:,}; "
                           "send shorter text or a shorter recording (at most 30 s)")
    try:
        data = json.loads(raw)
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise MessageError(f"message is not JSON ({getattr(e, 'msg', e)}); send one JSON object "
                           "such as {\"type\": \"say\", \"text\": \"pick up the red block\"}") from None
    if not isinstance(data, dict):
        raise MessageError("message must be a JSON object with a \"type\"")
    kind = data.get("type")
    cls = MESSAGES.get(kind) if isinstance(kind, str) else None
    if cls is None:
        raise MessageError(f"unknown message type {str(kind)[:40]!r}; known: {', '.join(sorted(MESSAGES))}")
    values: dict[str, Any] = {}
    for f in fields(cls):
        if f.name not in data:
            if f.name != "ref":
                raise MessageError(f"a {kind!r} message needs the field {f.name!r}")
            continue
        value = data[f.name]
        want = _TYPES[str(f.type)]
        if isinstance(value, bool) or not isinstance(value, want):
            raise MessageError(f"field {f.name!r} of a {kind!r} message must be {str(f.type).replace(' | None', '')}, "
                               f"got {type(value).__name__}")
        values[f.name] = value
    unknown = set(data) - {f.name for f in fields(cls)} - {"type"}
    if unknown:
        raise MessageError(f"a {kind!r} message has no field {sorted(unknown)[0]!r}")
    msg = cls(**values)
    if isinstance(msg, Say):
        if not msg.text.strip():
            raise MessageError("say: the text is empty; type what the robot should do")
        if len(msg.text) > MAX_TEXT_CHARS:
            raise MessageError(f"say: at most {MAX_TEXT_CHARS} characters, got {len(msg.text):,}")
    return msg


def server(message_type: str, /, **payload: Any) -> dict:
    """A server message: ``{"type": message_type, ...payload}``."""
    return {"type": message_type, **payload}


def error(message: str, ref: str | None = None, kind: str = "bad_message") -> dict:
    return server("error", message=message, kind=kind, ref=ref)
