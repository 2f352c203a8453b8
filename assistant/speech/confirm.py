"""Asking the user a yes/no question when there may be no one to answer.

``ask_yes_no`` reads one line; a closed or non-interactive input (EOFError, e.g. `chat < file`
at its end or stdin closed) or an interrupted read is treated as "no": the robot never acts on a
doubtful recognition that nobody confirmed.
"""
from __future__ import annotations

from collections.abc import Callable

YES = ("y", "yes", "yeah", "yep", "sure", "ok", "okay", "correct", "right")


def ask_yes_no(question: str, read: Callable[[str], str] = input, say: Callable[[str], None] = print,
               prompt: str = "you> ") -> bool:
    """Print ``question``, read the answer; True only for an explicit yes."""
    say(question)
    try:
        answer = read(prompt)
    except (EOFError, KeyboardInterrupt, OSError):
        say("")
        return False
    words = str(answer).strip().lower().strip(".!").split()
    return bool(words) and words[0] in YES
