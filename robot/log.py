"""Logging set-up for the CLI, and terminal-aware progress bars.

Library code logs through ``logging.getLogger(__name__)`` and never prints; the CLI calls
:func:`setup_logging` once (``-v``: debug, ``-q``: warnings and errors only). Progress bars are
tqdm bars on stderr, drawn only when stderr is a terminal (a pipe or a log file gets nothing).
"""
from __future__ import annotations

import logging
import sys
from typing import Any

LOGGER = "robot_assistant"      # not a module: the root the CLI configures is the whole process's


class _StderrHandler(logging.StreamHandler):
    """Writes to whatever ``sys.stderr`` is at the time of the message (tests swap it)."""

    @property  # type: ignore[override]
    def stream(self):
        return sys.stderr

    @stream.setter
    def stream(self, value) -> None:
        pass


def setup_logging(verbosity: int = 0, stream: Any = None) -> None:
    """Messages of level INFO and above (DEBUG with ``verbosity > 0``, WARNING with ``< 0``) to stderr."""
    level = logging.DEBUG if verbosity > 0 else logging.WARNING if verbosity < 0 else logging.INFO
    handler = logging.StreamHandler(stream) if stream is not None else _StderrHandler()
    handler.setFormatter(logging.Formatter("%(message)s" if verbosity <= 0 else "%(levelname)s %(name)s: %(message)s"))
    root = logging.getLogger()
    for h in list(root.handlers):
        if getattr(h, "_robot_assistant", False):
            root.removeHandler(h)
    handler._robot_assistant = True          # type: ignore[attr-defined]
    root.addHandler(handler)
    root.setLevel(level)
    for noisy in ("matplotlib", "PIL", "numba", "urllib3"):
        logging.getLogger(noisy).setLevel(max(level, logging.WARNING))


def progress_enabled(stream: Any = None) -> bool:
    """True when progress may be drawn: the stream is a terminal and logging is not quieted."""
    s = stream or sys.stderr
    try:
        tty = bool(s.isatty())
    except (AttributeError, ValueError):
        tty = False
    return tty and logging.getLogger().getEffectiveLevel() <= logging.INFO


def progress_bar(total: int, desc: str, enabled: bool = True, stream: Any = None):
    """A tqdm bar on stderr, disabled (draws nothing) when not a terminal or not ``enabled``."""
    from tqdm import tqdm

    s = stream or sys.stderr
    return tqdm(total=total, desc=desc, file=s, disable=not (enabled and progress_enabled(s)),
                dynamic_ncols=True, leave=True)


class ProgressBar:
    """A ``(done, total)`` callback drawing a tqdm bar (see :func:`progress_bar`)."""

    def __init__(self, title: str, enabled: bool = True, stream: Any = None) -> None:
        self.title, self.enabled, self.stream = title, enabled, stream
        self._bar = None

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled:
            return
        if self._bar is None:
            self._bar = progress_bar(total, self.title, stream=self.stream)
        self._bar.total = total
        self._bar.update(done - self._bar.n)
        if done >= total:
            self._bar.close()
            self._bar = None
