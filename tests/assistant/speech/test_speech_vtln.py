"""VTLN frame vote (assistant/speech/vtln.py) on hand-built readings, and its config keys."""
from __future__ import annotations

import dataclasses

import pytest

from assistant.speech.vtln import Reading, accept_first, vote
from assistant.speech.settings import SpeechConfig
from robot.errors import ConfigError

FRAMES = {"grab the apple": "pick apple", "pick up the apple": "pick apple", "drop the apple": "drop apple",
          "grab the apples": "pick apples"}


def key(text: str) -> str | None:
    return FRAMES.get(text)


def test_the_frame_with_the_largest_confidence_total_wins():
    readings = [Reading(1.0, "drop the apple", 0.6), Reading(0.88, "grab the apple", 0.4),
                Reading(1.12, "pick up the apple", 0.5)]
    chosen, confidence, agree = vote(readings, key)
    # pick apple: 0.4 + 0.5 = 0.9 beats drop apple 0.6; the more confident of its readings is kept
    assert chosen.text == "pick up the apple" and chosen.warp == 1.12 and agree == 2
    assert confidence == pytest.approx(0.9 / 3)


def test_unanimous_readings_keep_their_mean_confidence():
    readings = [Reading(w, "grab the apple", c) for w, c in ((1.0, 0.7), (0.88, 0.8), (1.12, 0.9))]
    chosen, confidence, agree = vote(readings, key)
    assert chosen.warp == 1.12 and confidence == pytest.approx(0.8) and agree == 3


def test_readings_that_do_not_parse_do_not_vote():
    readings = [Reading(1.0, "the to the", 0.9), Reading(0.88, "", 0.0), Reading(1.12, "grab the apples", 0.3)]
    chosen, confidence, agree = vote(readings, key)
    assert chosen.text == "grab the apples" and confidence == pytest.approx(0.1) and agree == 1


def test_nothing_parses_gives_the_first_reading_with_zero_confidence():
    readings = [Reading(1.0, "the to the", 0.9), Reading(0.88, "", 0.0)]
    chosen, confidence, agree = vote(readings, key)
    assert chosen.warp == 1.0 and confidence == 0.0 and agree == 0
    with pytest.raises(ValueError):
        vote([], key)


def test_a_tie_goes_to_the_earlier_warp_of_the_grid():
    readings = [Reading(1.0, "drop the apple", 0.5), Reading(0.88, "grab the apple", 0.5)]
    assert vote(readings, key)[0].warp == 1.0


def test_a_confident_first_pass_skips_the_other_warps():
    assert accept_first(Reading(1.0, "grab the apple", 0.95), 0.9)
    assert not accept_first(Reading(1.0, "grab the apple", 0.85), 0.9)
    assert not accept_first(Reading(1.0, "", 1.0), 0.9)


def test_vtln_config_is_validated():
    base = SpeechConfig()
    assert base.vtln == "grid" and base.vtln_warps[0] == 1.0
    for bad in ({"vtln_warps": []}, {"vtln_warps": [1.0, 2.0]}, {"vtln_accept": 1.5}):
        with pytest.raises(ConfigError):
            dataclasses.replace(base, **bad)
