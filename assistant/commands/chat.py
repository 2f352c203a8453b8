"""`robot-assistant chat`: a typed (or spoken) conversation with the simulated robot."""
from __future__ import annotations

import sys
from pathlib import Path

from assistant.dialog.session import Session
from robot.config import REPO_ROOT, Config
from robot.errors import RobotAssistantError

DEFAULT_SCENE = REPO_ROOT / "scenes" / "figure10b.yaml"
QUIT = {"quit", "exit", "bye", "goodbye"}


def run(args, config: Config) -> int:
    scene = Path(args.scene) if args.scene else DEFAULT_SCENE
    with Session(config, scene=scene, tasks_path=args.tasks, gui=args.gui) as session:
        for warning in session.warnings:
            print(f"warning: {warning}", file=sys.stderr)
        print(f"robot> Hello. I see the scene {scene.name}. Tell me what to do (\"quit\" to stop).")
        if args.speech:
            return _speech_loop(session, config, args.speech, args.profile)
        while True:
            try:
                text = input("you> ").strip()
            except EOFError:
                print()
                return 0
            if not text:
                continue
            if text.lower().strip(".!") in QUIT:
                print("robot> Goodbye.")
                return 0
            _say(session, text)


def _say(session: Session, text: str) -> None:
    try:
        print(f"robot> {session.handle(text).reply}")
    except RobotAssistantError as e:     # a failed command never ends the conversation
        print(f"robot> {e}")


def _speech_loop(session: Session, config: Config, source: str, profile: str | None = None) -> int:
    """Recognise a WAV file (or the microphone), confirm doubtful hypotheses, then act."""
    from assistant.speech.adapt import with_profile
    from assistant.speech.base import make_recognizer

    if profile:                 # a user's path: relative to where they run the command
        config = with_profile(config, Path(profile).resolve())
    recognizer = make_recognizer(config)
    while True:
        if source == "mic":
            from assistant.speech.audio import listen

            print("robot> (listening...)")
            hyp = recognizer.recognize(listen(rate=config.speech.sample_rate, min_level_db=config.speech.silence_db))
        else:
            hyp = recognizer.recognize_file(source)
        if not hyp.text:
            print("robot> I heard nothing.")
        elif hyp.needs_confirmation:
            print(f"robot> I heard \"{hyp.text}\". Is that right? (yes/no)")
            answer = input("you> ").strip().lower()
            if answer.startswith("y"):
                _say(session, hyp.text)
            else:
                print("robot> OK, please say it again or type it.")
        else:
            print(f"you (heard)> {hyp.text}")
            _say(session, hyp.text)
        if source != "mic":
            return 0
