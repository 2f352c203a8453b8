"""Dialog scripts (the contract in docs/CONTRACTS.md): load, validate, run against a Session, report."""
from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from assistant.dialog.expect import CheckContext, CheckResult, TurnOutcome, check_expect, validate_expect
from assistant.dialog.usage import Usage
from assistant.dialog.errors import DialogScriptError
from robot.scene import read_contract_file
from robot.state import ObjectState

SCRIPT_KEYS = {"name", "scene", "turns"}
TURN_KEYS = {"say", "scene", "expect"}


@dataclass
class Turn:
    index: int
    say: str | None = None
    scene: Path | None = None
    expect: dict[str, Any] = field(default_factory=dict)


@dataclass
class DialogScript:
    name: str
    path: Path
    scene: Path
    turns: list[Turn]


class ScriptSession(Protocol):
    """What a script needs from the dialog manager."""

    def load_scene(self, path: Path) -> None: ...
    def handle(self, text: str) -> TurnOutcome: ...
    def true_state(self) -> dict[str, ObjectState]: ...
    def holding(self) -> str | None: ...
    def known_tasks(self) -> set[str]: ...
    def usage(self) -> Usage: ...


@dataclass
class TurnReport:
    turn: Turn
    reply: str | None
    results: list[CheckResult]
    usage: Usage = field(default_factory=Usage)     # what answering the turn cost

    @property
    def ok(self) -> bool:
        return all(r.ok for r in self.results)


@dataclass
class ScriptReport:
    script: DialogScript
    turns: list[TurnReport]
    error: str | None = None

    @property
    def ok(self) -> bool:
        return self.error is None and all(t.ok for t in self.turns)


def load_script(path: str | Path) -> DialogScript:
    """Parse and validate a script file; every error names the file and the turn."""
    p = Path(path)
    data = read_contract_file(p, DialogScriptError, "dialog script")
    if not isinstance(data, dict):
        raise DialogScriptError(f"{p}: a dialog script is a mapping with name, scene and turns")
    unknown = set(data) - SCRIPT_KEYS
    if unknown:
        raise DialogScriptError(f"{p}: unknown key '{sorted(unknown)[0]}' (known: name, scene, turns)")
    if "scene" not in data or not isinstance(data.get("turns"), list):
        raise DialogScriptError(f"{p}: a dialog script needs 'scene' (a scene file) and 'turns' (a list)")
    scene = _scene_path(p, data["scene"], f"{p}: scene")
    turns = []
    for i, t in enumerate(data["turns"], 1):
        where = f"{p}: turn {i}"
        if not isinstance(t, dict) or not t:
            raise DialogScriptError(f"{where}: a turn is a mapping with say, scene and/or expect")
        bad = set(t) - TURN_KEYS
        if bad:
            raise DialogScriptError(f"{where}: unknown key '{sorted(bad)[0]}' (known: say, scene, expect)")
        if "say" not in t and "scene" not in t:
            raise DialogScriptError(f"{where}: a turn needs 'say' or 'scene'")
        expect = t.get("expect") or {}
        validate_expect(expect, where)
        turns.append(Turn(index=i, say=None if t.get("say") is None else str(t["say"]),
                          scene=_scene_path(p, t["scene"], f"{where}: scene") if "scene" in t else None,
                          expect=expect))
    return DialogScript(name=str(data.get("name", p.stem)), path=p, scene=scene, turns=turns)


def _scene_path(script: Path, value: Any, where: str) -> Path:
    if not isinstance(value, str):
        raise DialogScriptError(f"{where} must be a path to a scene file, got {value!r}")
    path = (script.parent / value).resolve()
    if not path.exists():
        raise DialogScriptError(f"{where}: '{value}' not found (paths are relative to the script)")
    return path


def run_script(script: DialogScript, session: ScriptSession, echo=None) -> ScriptReport:
    """Play every turn; check its expectations on the true state right after it."""
    session.load_scene(script.scene)
    reports: list[TurnReport] = []
    for turn in script.turns:
        before = session.true_state()
        outcome = TurnOutcome(reply="")
        if turn.scene is not None:
            session.load_scene(turn.scene)
            before = session.true_state()
        reply = None
        used = Usage()
        if turn.say is not None:
            start, t0 = session.usage(), time.perf_counter()
            outcome = session.handle(turn.say)
            used = session.usage().since(start, time.perf_counter() - t0)
            reply = outcome.reply
        ctx = CheckContext(outcome=outcome, before=before, after=session.true_state(),
                           holding=session.holding(), known_tasks=session.known_tasks())
        report = TurnReport(turn=turn, reply=reply, results=check_expect(turn.expect, ctx), usage=used)
        reports.append(report)
        if echo is not None:
            echo(report)
    return ScriptReport(script=script, turns=reports)


def format_report(report: ScriptReport) -> str:
    """Human-readable summary: one line per script, details for each failing turn."""
    lines = [f"{'PASS' if report.ok else 'FAIL'} {report.script.path} ({report.script.name})"]
    if report.error:
        lines.append(f"  error: {report.error}")
    for t in report.turns:
        if t.ok:
            continue
        what = f"say {t.turn.say!r}" if t.turn.say is not None else f"scene {t.turn.scene}"
        lines.append(f"  turn {t.turn.index} ({what}) -> reply {t.reply!r}")
        lines.extend(f"    {r.describe()}" for r in t.results if not r.ok)
    said = [t.usage for t in report.turns if t.turn.say is not None]
    if said:
        lines.append("  " + Usage.summary(said))
    return "\n".join(lines)


def report_json(report: ScriptReport) -> dict:
    return {"script": str(report.script.path), "name": report.script.name, "ok": report.ok,
            "error": report.error,
            "turns": [{"turn": t.turn.index, "say": t.turn.say, "reply": t.reply, "ok": t.ok,
                       "usage": dataclasses.asdict(t.usage),
                       "failures": [{"key": r.key, "expected": r.expected, "found": r.found}
                                    for r in t.results if not r.ok]} for t in report.turns]}


