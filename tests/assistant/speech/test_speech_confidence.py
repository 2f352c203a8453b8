"""The n-best frame posterior that decides whether a hypothesis is executed or asked about."""
from __future__ import annotations

import pytest

from assistant.speech.confidence import frame_posterior

FRAMES = {"pick up the red block": "pick red", "pick up a red block": "pick red",
          "pick up the bed block": None, "pick up the red box": "pick red box"}


def _key(text):
    return FRAMES.get(text)


def _accepts(text):
    return text in FRAMES


def test_agreeing_readings_give_full_confidence():
    nbest = [("pick up the red block", 0.50), ("pick up a red block", 0.49), ("pick up the red blok", 0.49)]
    assert frame_posterior(nbest, "pick up the red block", _key, _accepts, 100.0) == pytest.approx(1.0)


def test_a_competing_command_lowers_confidence_by_its_weight():
    even = [("pick up the red block", 0.5), ("pick up the red box", 0.5)]
    assert frame_posterior(even, "pick up the red block", _key, _accepts, 100.0) == pytest.approx(0.5)
    worse = [("pick up the red block", 0.5), ("pick up the red box", 0.45)]
    sharp = frame_posterior(worse, "pick up the red block", _key, _accepts, 100.0)
    flat = frame_posterior(worse, "pick up the red block", _key, _accepts, 1.0)
    assert 0.99 < sharp <= 1.0 and 0.5 < flat < 0.6        # the scale sharpens the score ratio


def test_unparsed_entries_are_ignored_and_unparsed_choice_is_zero():
    nbest = [("pick up the bed block", 0.9), ("pick up the red block", 0.5)]
    assert frame_posterior(nbest, "pick up the red block", _key, _accepts, 100.0) == pytest.approx(1.0)
    assert frame_posterior(nbest, "pick up the bed block", _key, _accepts, 100.0) == 0.0
    assert frame_posterior([], "pick up the red block", _key, _accepts, 100.0) == 1.0
    with pytest.raises(ValueError):
        frame_posterior(nbest, "pick up the red block", _key, _accepts, 0.0)
