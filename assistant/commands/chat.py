"""`robot-assistant chat`: a typed (or spoken) conversation with the simulated robot.

At a terminal it greets and prompts (``you>`` / ``robot>``). Reading a pipe or a file (stdin not
a terminal) it prints only the replies, one line per input line, and exits 1 when a turn failed
(a line that raised, or a turn the dialog marks as not ok), else 0. A line that raises never ends
the conversation: the reply is one sentence and the next line is read.
"""
from __future__ import annotations

import logging
import sys
from pathlib import Path

from assistant.commands.output import note_model_training
from assistant.dialog.record import RecordingSession, recorder_for
from assistant.dialog.session import Session
from robot.config import Config
from robot.errors import RobotAssistantError
from robot.paths import SCENES, scene_file

log = logging.getLogger(__name__)

DEFAULT_SCENE = SCENES / "figure10b.yaml"
QUIT = {"quit", "exit", "bye", "goodbye"}


def _interactive() -> bool:
    try:
        return sys.stdin.isatty()
    except (AttributeError, ValueError):
        return False


def run(args, config: Config) -> int:
    scene = scene_file(args.scene) if args.scene else DEFAULT_SCENE
    interactive = _interactive()
    note_model_training(config)
    recorder = recorder_for(args)
    with Session(config, tasks_path=args.tasks, gui=args.gui) as base:
        session = base if recorder is None else RecordingSession(base, recorder)
        session.load_scene(scene)
        for warning in session.warnings:
            log.warning("warning: %s", warning)
        greeting = f"robot> Hello. I see the scene {scene.name}. Tell me what to do (\"quit\" to stop)."
        if args.speech:
            print(greeting)
            return _speech_loop(session, config, args.speech, args.profile)
        if interactive:
            print(greeting)
        try:
            return converse(session, interactive)
        finally:
            if recorder is not None:
                recorder.close()


def converse(session, interactive: bool = True, stdin=None, stdout=None) -> int:
    """Read lines until EOF or "quit"; 0 when every turn succeeded, 1 when one failed."""
    src, out = stdin or sys.stdin, stdout or sys.stdout
    prefix = "robot> " if interactive else ""
    failed = False
    while True:
        if interactive:
            try:
                text = input("you> ")
            except EOFError:
                print(file=out)
                break
        else:
            line = src.readline()
            if not line:
                break
            text = line
        text = text.strip()
        if not text:
            continue
        if text.lower().strip(".!") in QUIT:
            print(f"{prefix}Goodbye.", file=out, flush=True)
            break
        reply, ok = say(session, text)
        failed |= not ok
        print(f"{prefix}{reply}", file=out, flush=True)
    return 1 if failed else 0


def say(session, text: str) -> tuple[str, bool]:
    """The reply to one line and whether the turn succeeded; nothing it raises escapes."""
    try:
        outcome = session.handle(text)
    except RobotAssistantError as e:             # a failed command never ends the conversation
        return " ".join(str(e).split()), False
    except Exception as e:  # noqa: BLE001 - one bad line must not end the session
        log.debug("turn %r raised", text, exc_info=True)
        return f"Sorry, something went wrong with that ({type(e).__name__}); please try again.", False
    return outcome.reply, bool(getattr(outcome, "ok", True))


def _say(session, text: str) -> None:
    reply, _ = say(session, text)
    print(f"robot> {reply}", flush=True)


def _ask_yes(question: str) -> bool:
    """Ask at the terminal (assistant/speech/confirm.py); a closed or empty stdin is "no"."""
    from assistant.speech.confirm import ask_yes_no

    return ask_yes_no(f"robot> {question}", say=lambda text: print(text, flush=True))


def _speech_loop(session: Session, config: Config, source: str, profile: str | None = None) -> int:
    """Recognise a WAV file (or the microphone), confirm doubtful hypotheses, then act; the
    grammar follows the words taught in the conversation (assistant/speech/listening.py)."""
    from assistant.speech.adapt import with_profile
    from assistant.speech.listening import SpeechSession

    if profile:                 # a user's path: relative to where they run the command
        config = with_profile(config, Path(profile).resolve())
    speech = SpeechSession(session, config=config)
    while True:
        if source == "mic":
            from assistant.speech.audio import listen

            print("robot> (listening...)", flush=True)
            hyp = speech.hear(listen(rate=config.speech.sample_rate, min_level_db=config.speech.silence_db),
                              act=False).hypothesis
        else:
            hyp = speech.hear_file(source, act=False).hypothesis
        if not hyp.text:
            print("robot> I heard nothing.")
        elif hyp.needs_confirmation:
            if _ask_yes(f"I heard \"{hyp.text}\". Is that right? (yes/no)"):
                _say(speech, hyp.text)
            else:
                print("robot> OK, please say it again or type it.")
        else:
            print(f"you (heard)> {hyp.text}")
            _say(speech, hyp.text)
        if source != "mic":
            return 0
