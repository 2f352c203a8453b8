"""The session's history of moves, and undoing them.

Every completed pick-and-put is a ``MoveRecord`` (what, from where, to where, as the robot saw
it); the body reports picks and puts here (``picked`` / ``put`` / ``returned``), whichever part of
the dialog moved the arm (a command, a task replay, a correction). ``undo`` takes the newest
move back: it perceives, finds the object where it was put (the highest one there, as a later
move may not sit on it), picks it up and sets it down on its old spot, then looks again to
check it stands there; moves made while undoing are not recorded.
"""
from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Iterator, Protocol

import numpy as np

from assistant.dialog.naming import short_name
from perception.records import PerceivedObject, Percept

FIND_RADIUS = 0.07        # m: the moved object is looked for this close to where it was put
RESTORED = 0.03           # m: after an undo the object must stand this close to its old spot ...
PLACED = 0.01             # m: ... and farther than this is said (an apple rolls as it is set down;
                          # perception puts a loose object's centre within a few millimetres)


@dataclass
class MoveRecord:
    """One completed move: the object as seen before it, and its bottom-centre spots (world xyz)."""

    name: str                     # "the red block" (the words used at the time)
    width: float
    height: float
    origin: np.ndarray            # where it stood (bottom centre) before the move
    spot: np.ndarray              # where it was put (bottom centre)
    phrase: str = ""              # "in the brown box"
    turn: int = 0
    before: list[tuple[str, np.ndarray]] = field(default_factory=list)   # every object seen before it: look, xy

    def describe(self) -> str:
        return f"I put {self.name} {self.phrase}".rstrip() + "."


class UndoBody(Protocol):
    held: PerceivedObject | None

    def perceive(self) -> Percept: ...
    def pick(self, obj: PerceivedObject, percept: Percept, label: str | None = None): ...
    def put_at(self, xyz: np.ndarray, percept: Percept): ...
    def put_back(self, percept: Percept | None = None): ...


@dataclass
class UndoResult:
    ok: bool
    sentence: str
    moved: list[str] = field(default_factory=list)


class History:
    """The moves of this scene, oldest first (a new scene starts a new history)."""

    def __init__(self) -> None:
        self.moves: list[MoveRecord] = []
        self._picked: tuple | None = None      # the pick of a move in progress
        self._paused = False
        self.turn = 0

    def clear(self) -> None:
        self.moves.clear()
        self._picked = None

    # -- what the body reports ---------------------------------------------------------------
    def picked(self, name: str, obj: PerceivedObject, origin: np.ndarray | None, percept: Percept | None = None) -> None:
        if not self._paused and origin is not None:
            seen = [(short_name(o), np.asarray(o.centroid, float)[:2].copy()) for o in (percept.objects if percept else [])]
            self._picked = (name, float(obj.width), float(obj.height), np.asarray(origin, float), seen)

    def put(self, spot: np.ndarray | None, phrase: str = "") -> None:
        if self._paused or self._picked is None or spot is None:
            self._picked = None
            return
        name, width, height, origin, seen = self._picked
        self._picked = None
        self.moves.append(MoveRecord(name, width, height, origin, np.asarray(spot, float), phrase, self.turn, seen))

    def returned(self) -> None:
        """The held object went back where it came from: no move happened."""
        self._picked = None

    @contextmanager
    def paused(self) -> Iterator[None]:
        was, self._paused = self._paused, True
        try:
            yield
        finally:
            self._paused = was

    # -- reading it back ---------------------------------------------------------------------
    def summary(self, holding: str | None = None) -> str:
        if not self.moves and holding is None:
            return "I haven't moved anything yet in this scene."
        lines = [f"{i + 1}. {m.describe()}" for i, m in enumerate(self.moves)]
        if holding:
            lines.append(f"{len(lines) + 1}. I picked up {holding} and I'm still holding it.")
        return "Here is what I did: " + " ".join(lines)

    # -- undo ----------------------------------------------------------------------------------
    def undo(self, body: UndoBody, n: int = 1) -> UndoResult:
        """Take back the newest ``n`` moves (n < 0: all), newest first; stops at the first that fails."""
        if body.held is not None:          # the newest action is a pick: put it back first
            with self.paused():
                back = body.put_back()
            self._picked = None
            if not back.ok:
                return UndoResult(False, f"I couldn't put back what I'm holding: {back.sentence}")
            n = n - 1 if n > 0 else n
            if n == 0 or not self.moves:
                return UndoResult(True, "OK, I put it back where it was.")
        if not self.moves:
            return UndoResult(False, "There is nothing to undo: I haven't moved anything in this scene.")
        todo = len(self.moves) if n < 0 else n
        if todo > len(self.moves):
            n = len(self.moves)
            return UndoResult(False, f"I have made only {n} move{'s' if n != 1 else ''} in this scene, so I can't "
                                     f"undo {todo}; say \"undo\"" + (f" or \"undo the last {n} moves\"." if n > 1 else "."))
        done: list[str] = []
        moved: list[str] = []
        warnings: list[str] = []
        for _ in range(todo):
            rec = self.moves[-1]
            ok, why = self._undo_one(body, rec, moved)
            if not ok:
                head = f"I put back {len(done)} of {todo}; " if done else ""
                return UndoResult(False, f"{head}I couldn't put {rec.name} back: {why}", moved)
            if why:
                warnings.append(why)
            self.moves.pop()
            done.append(rec.name)
        what = done[0] if len(done) == 1 else f"{len(done)} objects"
        tail = f" But {warnings[0]}." if warnings else ""
        return UndoResult(True, f"OK, I put {what} back where {'it was' if len(done) == 1 else 'they were'}.{tail}",
                          moved)

    def _undo_one(self, body: UndoBody, rec: MoveRecord, moved: list[str]) -> tuple[bool, str]:
        with self.paused():
            percept = body.perceive()
            obj = find_moved(percept, rec)
            if obj is None:
                return False, f"I can't see it where I put it {rec.phrase}".rstrip() + "."
            res = body.pick(obj, percept, rec.name)
            if not res.ok:
                return False, res.sentence
            if obj.id:
                moved.append(obj.id)            # scoring only (the simulator's id)
            res = body.put_at(rec.origin, percept)
            if not res.ok:
                with_back = body.put_back(None) if body.held is not None else None
                tail = "" if with_back is None or with_back.ok else " It is still in my hand."
                return False, res.sentence + tail
            after = body.perceive()
        off = min((float(np.linalg.norm(o.centroid[:2] - rec.origin[:2])) for o in after.objects), default=np.inf)
        if off >= RESTORED:
            return False, "I set it down, but I can't see it on its old spot."
        if off > PLACED:
            return True, (f"{rec.name} stands {100 * off:.1f} cm from its old spot "
                          "(it may have rolled or slid as I set it down)")
        missing = [look for look, xy in rec.before
                   if not any(_alike(short_name(o), look) and np.linalg.norm(o.centroid[:2] - xy) < RESTORED
                              for o in after.objects)]
        if missing:                              # said, but the undo goes on
            return True, (f"the {missing[0]} is not where it was before that move "
                          "(it may have been knocked, or I took a look-alike)")
        return True, ""


def _alike(a: str, b: str) -> bool:
    """Two looks ("black block", "black object") share a colour or a name: perception's top label
    of one kind may flip between frames without the object having moved."""
    return bool((set(a.split()) & set(b.split())) - {"object"})


def find_moved(percept: Percept, rec: MoveRecord) -> PerceivedObject | None:
    """The perceived object standing where ``rec`` put something: near the spot, alike in width,
    the highest there (what was put on a stack is its top)."""
    best, cost = None, float("inf")
    for o in percept.objects:
        d = float(np.linalg.norm(np.asarray(o.centroid, float)[:2] - rec.spot[:2]))
        if d > FIND_RADIUS or abs(float(o.width) - rec.width) > 0.04:
            continue
        c = d - 5.0 * float(o.centroid[2])
        if c < cost:
            best, cost = o, c
    return best
