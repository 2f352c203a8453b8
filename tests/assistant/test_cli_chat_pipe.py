"""`robot-assistant chat` reading a pipe: replies only, a raising line never ends it, exit 1 on a failure."""
from __future__ import annotations

import io

import pytest

from assistant.commands import chat
from assistant.dialog.expect import TurnOutcome
from robot.errors import UnreachableError


class FakeSession:
    def __init__(self) -> None:
        self.heard: list[str] = []

    def handle(self, text: str) -> TurnOutcome:
        self.heard.append(text)
        if text == "crash":
            raise AttributeError("'NoneType' object has no attribute 'anaphora'")
        if text == "refuse":
            raise UnreachableError("My hand is empty.")
        return TurnOutcome(reply=f"OK: {text}.")


def converse(text: str) -> tuple[int, str, FakeSession]:
    session, out = FakeSession(), io.StringIO()
    code = chat.converse(session, interactive=False, stdin=io.StringIO(text), stdout=out)
    return code, out.getvalue(), session


def test_a_pipe_gets_only_the_replies():
    code, out, _ = converse("pick up the red block\n\nput it down\n")
    assert code == 0 and out == "OK: pick up the red block.\nOK: put it down.\n"


def test_a_line_that_raises_is_one_sentence_and_the_session_goes_on():
    code, out, session = converse("crash\nrefuse\npick up the cup\nquit\nnever read\n")
    lines = out.splitlines()
    assert code == 1 and len(lines) == 4
    assert lines[0].startswith("Sorry, something went wrong") and "anaphora" not in lines[0]
    assert lines[1] == "My hand is empty." and lines[2] == "OK: pick up the cup." and lines[3] == "Goodbye."
    assert session.heard == ["crash", "refuse", "pick up the cup"]


def test_a_question_with_a_closed_stdin_is_no(monkeypatch, capsys):
    def closed(prompt=""):
        raise EOFError

    monkeypatch.setattr("builtins.input", closed)
    assert chat._ask_yes("Is that right?") is False


@pytest.mark.slow
def test_piped_chat_through_the_cli_prints_replies_only():
    import subprocess
    import sys

    from robot.config import REPO_ROOT

    r = subprocess.run([sys.executable, "-m", "assistant.cli", "chat", "--scene", "figure2"], cwd=REPO_ROOT,
                       input="Pick up the glorpy block.\n\nquit\n", capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.splitlines() == ["I don't know the word 'glorpy'.", "Goodbye."]
