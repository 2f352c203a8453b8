"""Session cepstral mean (speech.cmn: session): the carried state, the front-end set-up, its config key."""
from __future__ import annotations

import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest

from assistant.speech.base import make_recognizer
from assistant.speech.confidence import CALIBRATION, calibration_path
from assistant.speech.pocketsphinx_backend import PocketsphinxRecognizer
from assistant.speech.session import CepstralSession, parse_mean
from robot.config import load_config
from robot.errors import ConfigError

MEAN = "51.1,-2.6,-8.5,8.1,-11.1,1.0,0.2,-0.3,0.4,0.1,-0.2,0.3,0.0"


def test_the_mean_is_carried_per_warp_and_reset():
    s = CepstralSession()
    assert s.mean(1.0) is None                       # first utterance: its own (batch) mean
    s.update(1.0, MEAN)
    s.update(0.88, MEAN.replace("51.1", "50.9"))
    assert s.mean(1.0) == MEAN and s.mean(0.88).startswith("50.9") and s.mean(1.12) is None
    s.update(1.0, MEAN.replace("51.1", "52"))      # the latest utterance's mean replaces the last
    assert parse_mean(s.mean(1.0))[0] == 52.0
    s.reset()
    assert s.means == {} and s.mean(1.0) is None


def test_a_malformed_mean_is_refused():
    assert len(parse_mean(MEAN)) == 13
    with pytest.raises(ValueError):
        CepstralSession().update(1.0, "")
    with pytest.raises(ValueError):
        parse_mean("a,b")


class FakeDecoder:
    """Records what the front-end set-up asks of pocketsphinx."""

    def __init__(self) -> None:
        self.config: dict[str, str] = {}
        self.rebuilt: list[tuple[str | None, str]] = []
        self.means: list[str] = []

    def reinit_feat(self, cfg: dict[str, str]) -> None:
        self.rebuilt.append((cfg.get("warp_params"), cfg["cmn"]))

    def set_cmn(self, mean: str) -> None:
        self.means.append(mean)


def fake_recognizer(cmn: str) -> SimpleNamespace:
    return SimpleNamespace(config=SimpleNamespace(speech=SimpleNamespace(cmn=cmn)), session=CepstralSession(),
                           _front=(None, "batch"), decoder=FakeDecoder())


def test_session_cmn_starts_live_from_the_last_mean_at_the_same_warp():
    r = fake_recognizer("session")
    PocketsphinxRecognizer._prepare(r, 1.0)
    assert r.decoder.rebuilt == [("1", "batch")] and r.decoder.means == []
    r.session.update(1.0, MEAN)
    PocketsphinxRecognizer._prepare(r, 1.0)          # switches to live CMN, started from the mean
    PocketsphinxRecognizer._prepare(r, 1.0)          # same front end: not rebuilt, mean set again
    assert r.decoder.rebuilt == [("1", "batch"), ("1", "live")] and r.decoder.means == [MEAN, MEAN]
    PocketsphinxRecognizer._prepare(r, 0.88)         # no mean at this warp yet: its own batch mean
    assert r.decoder.rebuilt[-1] == ("0.88", "batch") and len(r.decoder.means) == 2
    r.session.reset()
    PocketsphinxRecognizer._prepare(r, 1.0)
    assert r.decoder.rebuilt[-1] == ("1", "batch") and len(r.decoder.means) == 2


def test_utterance_cmn_never_sets_a_mean():
    r = fake_recognizer("utterance")
    r.session.update(1.0, MEAN)
    PocketsphinxRecognizer._prepare(r, None)         # vtln off: the front end is left alone
    PocketsphinxRecognizer._prepare(r, 1.12)
    assert r.decoder.rebuilt == [("1.12", "batch")] and r.decoder.means == []


def test_cmn_config_and_calibration_files():
    assert calibration_path("utterance") == CALIBRATION
    assert calibration_path("session").name == "calibration_session.yaml"
    with pytest.raises(ValueError):
        calibration_path("window")
    with pytest.raises(ConfigError, match="speech.cmn"):
        load_config(overrides={"speech": {"cmn": "window"}})


@pytest.mark.slow
def test_a_session_recogniser_keeps_one_mean_per_decoded_warp(config):
    cfg = dataclasses.replace(config, speech=dataclasses.replace(config.speech, cmn="session"))
    rec = make_recognizer(cfg, "pocketsphinx")
    t = np.arange(24000) / 16000.0

    def chirp(f0: float, rate: float) -> np.ndarray:
        tone = 8000 * np.sin(2 * np.pi * (f0 + rate * t) * t)
        return np.round(np.concatenate([np.zeros(8000), tone, np.zeros(8000)])).astype(np.int16)

    first = rec.recognize(chirp(200, 400))
    assert set(rec.session.means) == set(cfg.speech.vtln_warps[:int(first.details["vtln_decodes"])])
    before = dict(rec.session.means)
    rec.recognize(chirp(900, 1200))              # other audio, started live from the first's mean
    assert rec._front[1] == "live" and rec.session.means[1.0] != before[1.0]
    rec.reset_session()
    assert rec.session.means == {}
