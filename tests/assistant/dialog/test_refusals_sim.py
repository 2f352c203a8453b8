"""Refusals leave the world untouched: over 100 commands across the shipped scenes, the dialog
tests' scenes and seeded random scenes, through pybullet with the robot's full perception.

The commands are made from what the robot perceives (assistant/dialog/commands.py), so each is
one the robot must refuse (or ask about) by its rules; before and after each, the simulator's
truth must agree within 1 mm and the hand must hold the same object.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from assistant.dialog import commands
from assistant.dialog.session import Session
from robot.scene import load_scene
from robot.scene_gen import random_scene

ROOT = Path(__file__).resolve().parents[3]
SHIPPED = sorted((ROOT / "scenes").glob("*.yaml")) + sorted((ROOT / "tests" / "dialogs" / "scenes").glob("*.yaml"))
PER_SCENE = 9           # refusals with an empty hand per scene
HOLDING = 5             # refusals while holding, in the scenes where a pick is made


@pytest.fixture
def session(config, tmp_path):
    with Session(config, tasks_path=tmp_path / "tasks.yaml") as s:
        yield s


def _refuse_all(session, rng, holding: bool, k: int, tally: dict) -> None:
    things = commands.things_from_percept(session.body.perceive())
    for text in commands.refusals(things, holding, rng, k):
        before = {sid: s.position.copy() for sid, s in session.true_state().items()}
        held = session.holding()
        reply = session.handle(text).reply
        after = session.true_state()
        shift = max(float(np.linalg.norm(after[sid].position - pos)) for sid, pos in before.items())
        tally["tried"] += 1
        ok = not reply.startswith("OK") and shift <= 0.001 and session.holding() == held
        assert ok, f"{text!r} -> {reply!r}: moved {shift * 1000:.1f} mm, holding {held} -> {session.holding()}"
        tally["asked" if reply.rstrip().endswith("?") else "refused"] += 1
        assert reply.strip() and len(reply) < 400 and "\n" not in reply
        if session.manager.pending is not None:
            session.handle("never mind")


def _pick_something(session) -> bool:
    things = commands.things_from_percept(session.body.perceive())
    for t in commands._unique(things):
        if t.graspable and not t.container and t.name == "block":
            if session.handle(f"pick up the {t.words}").reply.startswith("OK"):
                return True
    return False


def _run(session, specs, seed: int, pick_every: int) -> dict:
    rng = np.random.default_rng(seed)
    tally = {"tried": 0, "refused": 0, "asked": 0}
    for i, spec in enumerate(specs):
        session.load_spec(spec)
        _refuse_all(session, rng, False, PER_SCENE, tally)
        if i % pick_every == 0 and _pick_something(session):
            _refuse_all(session, rng, True, HOLDING, tally)
    return tally


@pytest.mark.slow
def test_refusals_in_the_shipped_scenes_move_nothing(session):
    tally = _run(session, [load_scene(f) for f in SHIPPED], seed=20, pick_every=3)
    print("shipped scenes:", tally)
    assert tally["tried"] >= 60, tally


@pytest.mark.slow
def test_refusals_in_random_scenes_move_nothing(session):
    specs = [random_scene(6, seed=s) for s in (3, 11, 19, 27, 35)]
    tally = _run(session, specs, seed=21, pick_every=2)
    print("random scenes:", tally)
    assert tally["tried"] >= 45, tally


def test_the_issue_examples_refuse_before_moving(session):
    """The reported cases: they used to pick up first, then refuse with the object in the hand."""
    session.load_scene(ROOT / "scenes" / "ten_objects.yaml")
    cases = {"put the orange in the tape": "The tape is not a container",
             "move the bottle into the can": "can is not a container",
             "put the red block on the banana": "I won't put anything on the banana",
             "grab": "What should I grab?", "pick up": "What should I pick up?", "move": "What should I move?"}
    for text, words in cases.items():
        before = {sid: s.position.copy() for sid, s in session.true_state().items()}
        reply = session.handle(text).reply
        assert words in reply, (text, reply)
        assert all(np.linalg.norm(session.true_state()[k].position - v) <= 1e-3 for k, v in before.items())
        assert session.holding() is None
