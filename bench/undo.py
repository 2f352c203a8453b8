"""Undo restores the world: random sequences of moves, then "undo" as many times, scored on the truth.

Each sequence builds a random scene, makes 1-5 random moves with the robot's skills (an object
picked as perceived and put on the ground, into an empty container or onto a loose object with
nothing on it: one thing per container and towers of two, what today's perception separates;
a move the robot refuses is drawn again), then says "undo" once per move through the dialog. It is
*restored* when every object stands within ``TOLERANCE`` of its start (the simulator's truth),
*explained* when not, but an undo reply said which it could not put back and why, and a *silent
failure* otherwise.

    python -m bench.undo --sequences 50 --out out/undo.md
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from bench.report import emit
from robot.config import Config, load_config

TOLERANCE = 0.01          # m
NAMES = ("block", "block", "block", "cup", "can", "box", "bowl", "apple", "tape")


@dataclass
class UndoScore:
    restored: int = 0
    explained: int = 0
    silent: int = 0
    moves: int = 0
    worst_cm: list[float] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    @property
    def total(self) -> int:
        return self.restored + self.explained + self.silent


def _moves(session, rng: np.random.Generator, n: int) -> int:
    from assistant.dialog.manager import Place
    from assistant.dialog.naming import Layout
    from skills.rules import is_container

    done = tries = 0
    while done < n and tries < 4 * n:
        tries += 1
        percept = session.body.perceive()
        movable = [o for o in percept.objects if not is_container(o)]
        if not movable:
            break
        obj = movable[int(rng.integers(len(movable)))]
        lay = Layout(percept)
        others = [o for o in percept.objects if o.segment != obj.segment]
        kind = rng.choice(["ground", "in", "on"])
        boxes = [o for o in others if is_container(o) and not lay.contents(o)]         # one thing per container
        flat = [o for o in others if not is_container(o) and lay.loose(o) and not lay.on_it(o)]   # towers of two
        if kind == "in" and boxes:
            place = Place("in", landmark=boxes[int(rng.integers(len(boxes)))])
        elif kind == "on" and flat:
            place = Place("on", landmark=flat[int(rng.integers(len(flat)))])
        else:
            place = Place("ground", region=str(rng.choice(["leftmost", "rightmost", "foremost", "backmost"])))
        if not session.body.check_move(obj, place, percept).ok:
            continue
        if not session.body.pick(obj, percept).ok:
            continue
        if session.body.put(place, session.body.perceive()).ok:
            done += 1
        elif session.body.held is not None:
            session.body.put_back()
    return done


def run(config: Config, sequences: int = 50, seed: int = 0, progress=None) -> UndoScore:
    from assistant.dialog.session import Session
    from robot.scene_gen import random_scene

    out = UndoScore()
    rng = np.random.default_rng(seed)
    with tempfile.TemporaryDirectory() as tmp, Session(config, tasks_path=Path(tmp) / "tasks.yaml") as s:
        for i in range(sequences):
            s.load_spec(random_scene(5, seed * 10_000 + i, names=list(NAMES)))
            start = {k: np.asarray(v.position, float) for k, v in s.true_state().items()}
            made = _moves(s, rng, int(rng.integers(1, 6)))
            out.moves += made
            said_why = False
            for _ in range(made):
                reply = s.handle("undo").reply
                said_why |= any(w in reply for w in ("couldn't", "can't", "not where it was", "from its old spot"))
            end = {k: np.asarray(v.position, float) for k, v in s.true_state().items()}
            worst = max(float(np.linalg.norm(end[k][:2] - start[k][:2])) for k in start)
            out.worst_cm.append(100 * worst)
            if worst <= TOLERANCE:
                out.restored += 1
            elif said_why:
                out.explained += 1
                out.notes.append(f"sequence {i}: {made} moves, off by {100 * worst:.1f} cm, said why")
            else:
                out.silent += 1
                out.notes.append(f"sequence {i}: {made} moves, off by {100 * worst:.1f} cm, SILENT")
            if progress:
                progress(f"[{i + 1}/{sequences}] {made} moves, worst {100 * worst:.2f} cm")
    return out


def markdown(score: UndoScore) -> str:
    med = float(np.median(score.worst_cm)) if score.worst_cm else 0.0
    lines = ["| undo over random sequences | value |", "|---|---|",
             f"| sequences (moves) | {score.total} ({score.moves}) |",
             f"| every object back within 1 cm | {score.restored}/{score.total} |",
             f"| not restored, and the robot said which and why | {score.explained}/{score.total} |",
             f"| not restored, silently | {score.silent}/{score.total} |",
             f"| median of the worst object's error per sequence | {med:.2f} cm |"]
    if score.notes:
        lines += ["", "Not restored:", ""] + [f"- {n}" for n in score.notes]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.undo", description=__doc__.splitlines()[0])
    ap.add_argument("--sequences", type=int, default=50)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)
    score = run(load_config(), args.sequences, args.seed, progress=lambda m: print(m, file=sys.stderr))
    emit(markdown(score), args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
