"""Session records (`--record FILE`, JSON Lines) and their replay as a dialog script (`dialog --from-record`).

One JSON object per line, each with ``"schema": 1`` and a ``kind``:

- ``{"kind": "record", "version": 1}``: the first line;
- ``{"kind": "scene", "scene": PATH}``: a scene was (re)loaded (absolute path);
- ``{"kind": "turn", "say", "reply", "ok", "grounded", "moved", "holding", "perceived": [...],
  "grounding": {...} | null, "question": {...} | null, "truth": {id: {"position", "yaw", "rests"}}}``:
  one utterance, what the robot perceived first in it, how its reference grounds, and the true
  object poses after it (``rests``: "ground", "on:ID", "in:ID" or null, as the expect keys judge).

``script_from_record`` turns a record into a ``DialogScript`` whose expectations are the recorded
outcomes: the exact reply, the grounded id, what the hand holds and where every object rests.
"""
from __future__ import annotations

import json
import logging
import re
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import IO, Any

from assistant.dialog.expect import TurnOutcome
from assistant.dialog.explain import explain, percept_json, question
from assistant.dialog.script import DialogScript, Turn
from perception.records import Percept
from assistant.dialog.errors import DialogScriptError
from robot.errors import RobotAssistantError
from robot.state import ObjectState, container_of, on_ground, on_top_of

log = logging.getLogger(__name__)
SCHEMA = 1
VERSION = 1
MAX_RECORD_BYTES = 64 * 1024 * 1024


@dataclass
class TurnRecord:
    """One utterance and everything the record keeps about it."""

    say: str
    reply: str
    ok: bool = True
    grounded: str | None = None
    moved: list[str] = field(default_factory=list)
    holding: str | None = None
    perceived: list[dict] = field(default_factory=list)
    grounding: dict | None = None
    question: dict | None = None
    truth: dict[str, dict] = field(default_factory=dict)
    ms: float = 0.0

    def to_json(self) -> dict:
        return {"schema": SCHEMA, "kind": "turn", **asdict(self)}


def rests(s: ObjectState, state: dict[str, ObjectState]) -> str | None:
    """Where an object rests, judged as the ``in`` / ``on`` / ``on_ground`` expectations judge it."""
    home = container_of(s, state)
    if home is not None:
        return f"in:{home}"
    support = next((o.id for o in state.values() if o.id != s.id and not o.container and on_top_of(s, o)), None)
    if support is not None:
        return f"on:{support}"
    return "ground" if on_ground(s) else None


def truth_json(state: dict[str, ObjectState]) -> dict[str, dict]:
    return {oid: {"position": [round(float(v), 4) for v in s.position], "yaw": round(float(s.yaw), 4),
                  "rests": rests(s, state)} for oid, s in sorted(state.items())}


def run_turn(session, text: str, catch: bool = True) -> tuple[TurnOutcome, TurnRecord, Percept | None]:
    """Answer ``text`` on ``session`` and describe the turn; returns (outcome, record, first percept).

    ``catch``: an exception of the turn becomes its one-sentence reply (as `chat` does); else it propagates.
    """
    body = session.body
    seen: list[Percept] = []
    hook = body.on_perceive

    def perceived(percept: Percept) -> None:
        seen.append(percept)
        if hook is not None:
            hook(percept)

    pending = getattr(session.manager, "pending", None)
    body.on_perceive = perceived
    t0 = time.perf_counter()
    ok = True
    try:
        outcome = session.handle(text)
        ok = bool(getattr(outcome, "ok", True))
    except RobotAssistantError as e:
        if not catch:
            raise
        outcome, ok = TurnOutcome(reply=" ".join(str(e).split())), False
    except Exception as e:  # noqa: BLE001 - one bad line must not end the session
        if not catch:
            raise
        log.debug("turn %r raised", text, exc_info=True)
        outcome, ok = TurnOutcome(reply=f"Sorry, something went wrong with that ({type(e).__name__}); "
                                        "please try again."), False
    finally:
        body.on_perceive = hook
    ms = (time.perf_counter() - t0) * 1e3
    first = seen[0] if seen else None
    view = (None if first is None and pending is None     # nothing perceived, nothing asked: no grounding
            else explain(text, first, session.manager.lexicon, session.config, pending))
    asked = question(session, outcome.reply)
    truth = truth_json(session.true_state()) if body.truth is not None else {}
    rec = TurnRecord(say=text, reply=outcome.reply, ok=ok, grounded=outcome.grounded, moved=list(outcome.moved),
                     holding=session.holding(), perceived=percept_json(first),
                     grounding=None if view is None else view.to_json(),
                     question=None if asked is None else asked.to_json(), truth=truth, ms=round(ms, 1))
    return outcome, rec, first


class Recorder:
    """Writes a record file line by line (flushed after each line, so a killed session keeps its turns)."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        try:
            self._out: IO[str] | None = open(self.path, "w", encoding="utf-8")
        except OSError as e:
            raise DialogScriptError(f"{self.path}: cannot write the record ({e.strerror}); "
                                    "choose a writable --record path") from None
        self._write({"schema": SCHEMA, "kind": "record", "version": VERSION})

    def _write(self, obj: dict) -> None:
        if self._out is not None:
            self._out.write(json.dumps(obj) + "\n")
            self._out.flush()

    def scene(self, path: str | Path) -> None:
        self._write({"schema": SCHEMA, "kind": "scene", "scene": str(Path(path).resolve())})

    def turn(self, record: TurnRecord) -> None:
        self._write(record.to_json())

    def close(self) -> None:
        if self._out is not None:
            self._out.close()
            self._out = None


def recorder_for(args) -> Recorder | None:
    """The recorder a command's ``--record FILE`` asks for, or None."""
    path = getattr(args, "record", None)
    return Recorder(path) if path else None


class RecordingSession:
    """A Session that records every scene load and turn (what `chat`/`dialog --record` drive)."""

    def __init__(self, session, recorder: Recorder) -> None:
        self.session = session
        self.recorder = recorder

    def __getattr__(self, name: str) -> Any:
        return getattr(self.session, name)

    def load_scene(self, path: Path) -> None:
        self.session.load_scene(path)
        self.recorder.scene(path)

    def handle(self, text: str) -> TurnOutcome:
        outcome, rec, _ = run_turn(self.session, text, catch=False)
        self.recorder.turn(rec)
        return outcome


def read_record(path: str | Path) -> list[dict]:
    """The lines of a record file; a malformed one is an error naming the file and the line."""
    p = Path(path)
    try:
        if p.stat().st_size > MAX_RECORD_BYTES:
            raise DialogScriptError(f"{p}: a record is at most {MAX_RECORD_BYTES // 2**20} MiB")
        lines = p.read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise DialogScriptError(f"{p}: no such record file; record one with --record FILE") from None
    except (OSError, UnicodeDecodeError) as e:
        raise DialogScriptError(f"{p}: cannot read the record ({e})") from None
    out = []
    for i, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            obj = json.loads(line)
        except json.JSONDecodeError as e:
            raise DialogScriptError(f"{p}: line {i} is not JSON ({e.msg}); a record has one JSON object per line") from None
        if not isinstance(obj, dict) or obj.get("kind") not in ("record", "scene", "turn"):
            raise DialogScriptError(f"{p}: line {i} is not a record line (kind record, scene or turn)")
        out.append(obj)
    if not out or out[0].get("kind") != "record":
        raise DialogScriptError(f"{p}: not a record file (its first line must be kind 'record'; "
                                "write one with --record FILE)")
    return out


def expectations(turn: dict) -> dict[str, Any]:
    """The recorded outcome of a turn as ``expect`` keys."""
    expect: dict[str, Any] = {"reply": "^" + re.escape(str(turn.get("reply", ""))) + "$",
                              "grounded": turn.get("grounded"), "holding": turn.get("holding")}
    ground, on, inside = [], [], []
    for oid, s in sorted((turn.get("truth") or {}).items()):
        where = s.get("rests")
        if where == "ground":
            ground.append(oid)
        elif isinstance(where, str) and where.startswith("on:"):
            on.append([oid, where[3:]])
        elif isinstance(where, str) and where.startswith("in:"):
            inside.append([oid, where[3:]])
    if ground:
        expect["on_ground"] = ground
    if on:
        expect["on"] = on
    if inside:
        expect["in"] = inside
    return expect


def script_from_record(path: str | Path) -> DialogScript:
    """A dialog script that replays the record with its recorded outcomes as expectations."""
    p = Path(path)
    lines = read_record(p)
    turns: list[Turn] = []
    scene: Path | None = None
    for obj in lines[1:]:
        if obj["kind"] == "scene":
            where = Path(str(obj.get("scene", "")))
            if not where.is_file():
                raise DialogScriptError(f"{p}: the recorded scene {where} is missing; replay where it was recorded")
            if scene is None and not turns:
                scene = where
            else:
                turns.append(Turn(index=len(turns) + 1, scene=where))
        else:
            if scene is None:
                raise DialogScriptError(f"{p}: a turn comes before any scene line")
            turns.append(Turn(index=len(turns) + 1, say=str(obj.get("say", "")), expect=expectations(obj)))
    if scene is None:
        raise DialogScriptError(f"{p}: the record has no scene; nothing to replay")
    return DialogScript(name=f"replay of {p.name}", path=p, scene=scene, turns=turns)
