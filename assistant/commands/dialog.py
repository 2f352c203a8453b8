"""`robot-assistant dialog SCRIPT.yaml...`: run scripted dialogs and check every expectation."""
from __future__ import annotations

import json
import sys

from assistant.commands.output import SCHEMA, note_model_training
from assistant.dialog.script import format_report, load_script, report_json, run_script
from assistant.dialog.record import RecordingSession, recorder_for, script_from_record
from assistant.dialog.session import Session
from robot.config import Config
from assistant.dialog.errors import DialogScriptError


def run(args, config: Config) -> int:
    scripts = [load_script(p) for p in args.scripts]      # validate all before running any
    scripts += [script_from_record(p) for p in getattr(args, "from_record", None) or []]
    if not scripts:
        raise DialogScriptError("robot-assistant dialog: name a SCRIPT.yaml or --from-record FILE to run")
    reports = []
    note_model_training(config)
    recorder = recorder_for(args)
    with Session(config, tasks_path=args.tasks) as base:
        session = base if recorder is None else RecordingSession(base, recorder)
        for warning in session.warnings:
            print(f"warning: {warning}", file=sys.stderr)
        for script in scripts:
            echo = None if args.json else _echo
            report = run_script(script, session, echo=echo)
            reports.append(report)
            if args.json:
                print(json.dumps({"schema": SCHEMA, **report_json(report)}), flush=True)
            else:
                print(format_report(report))
    if recorder is not None:
        recorder.close()
    return 0 if all(r.ok for r in reports) else 1


def _echo(turn_report) -> None:
    t = turn_report.turn
    if t.say is not None:
        print(f"  > {t.say}\n    {turn_report.reply}")
    else:
        print(f"  [scene {t.scene.name}]")
