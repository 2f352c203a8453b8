"""Undo on hand-built percepts (assistant/dialog/history.py): a body that sets objects down where
it is told, give or take a drift, so the check after the undo has a known answer."""
from __future__ import annotations

import numpy as np
import pytest

from assistant.dialog.history import History
from assistant.dialog.manager import ActResult
from tests.assistant.dialog.test_manager import obj
from perception.records import Percept


class DriftingBody:
    """Puts what it holds at the asked spot plus ``drift`` (an apple rolling as it is let go)."""

    def __init__(self, objects, drift: float) -> None:
        self.objects, self.drift, self.held = objects, drift, None

    def perceive(self) -> Percept:
        return Percept([o for o in self.objects if o is not self.held])

    def pick(self, o, percept, label=None):
        self.held = o
        return ActResult(True, "")

    def put_at(self, xyz, percept):
        self.held.centroid = np.array([xyz[0] + self.drift, xyz[1], self.held.centroid[2]])
        self.held = None
        return ActResult(True, "")

    def put_back(self, percept=None):
        self.held = None
        return ActResult(True, "")


def _moved(drift: float) -> tuple[History, DriftingBody]:
    apple = obj(0, 0.0, 0.6, "red", name="apple")
    body = DriftingBody([apple, obj(1, -0.2, 0.7, "green")], drift)
    history = History()
    history.picked("the red apple", apple, np.array([0.0, 0.6, 0.0]), body.perceive())
    apple.centroid = np.array([0.2, 0.7, apple.centroid[2]])          # where the move put it
    history.put(np.array([0.2, 0.7, 0.0]), "on the ground")
    return history, body


@pytest.mark.parametrize("drift, said", [(0.004, None), (0.02, "2.0 cm from its old spot")])
def test_undo_says_when_the_object_came_to_rest_off_its_old_spot(drift, said):
    history, body = _moved(drift)
    res = history.undo(body)
    assert res.ok and not history.moves
    assert res.sentence.startswith("OK, I put the red apple back where it was."), res.sentence
    assert (said in res.sentence) if said else ("But" not in res.sentence), res.sentence


def test_undo_fails_when_the_object_is_not_near_its_old_spot():
    history, body = _moved(0.05)
    res = history.undo(body)
    assert not res.ok and "can't see it on its old spot" in res.sentence, res.sentence
