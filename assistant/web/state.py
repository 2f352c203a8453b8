"""What every tab is shown: the server's view state, changed only by the worker, read by any tab."""
from __future__ import annotations

import copy
import threading
from dataclasses import dataclass, field


@dataclass
class ViewState:
    """The session as the page shows it; ``snapshot`` is what a tab gets on connect."""

    ready: bool = False
    failed: str | None = None            # the session could not start (the page says why)
    busy: bool = False
    current: str | None = None           # the utterance being answered
    queued: int = 0
    scene: str | None = None
    scenes: list[str] = field(default_factory=list)
    tasks: list[dict] = field(default_factory=list)
    transcript: list[dict] = field(default_factory=list)    # {"who": "you" | "robot" | "heard", "text"}
    perception: dict | None = None       # views.perception_view of the last perception
    map: dict | None = None              # views.map_view (workspace, camera, fov, base)
    turn: dict | None = None             # the last turn message
    question: dict | None = None         # explain.QuestionView of an open question
    lock: threading.Lock = field(default_factory=threading.Lock, repr=False, compare=False)

    def update(self, **changes) -> None:
        with self.lock:
            for k, v in changes.items():
                setattr(self, k, v)

    def add_line(self, who: str, text: str) -> None:
        with self.lock:
            self.transcript.append({"who": who, "text": text})

    def snapshot(self) -> dict:
        with self.lock:
            return copy.deepcopy({k: v for k, v in self.__dict__.items() if k != "lock"})

    def transcript_markdown(self) -> str:
        """The conversation so far as the download the page offers."""
        with self.lock:
            lines = [f"# robot-assistant session ({self.scene or 'no scene'})", ""]
            for line in self.transcript:
                lines.append(f"- **{line['who']}>** {line['text']}")
        return "\n".join(lines) + "\n"
