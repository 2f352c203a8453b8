"""Fit the calibrated confidence on the tuning set: ``python -m assistant.speech.calibrate``.

Every tuning sentence (tests/assistant/speech/tuning.yaml, never the test set) is synthesised
with every voice and recognised; a hypothesis whose parse has the typed text's action frame is a
positive, any other parsing hypothesis (and every parsing hypothesis of out-of-grammar speech) a
negative. A logistic regression over the decoder's evidence (``confidence.FEATURES``) is written
to the calibration file of the configured ``speech.cmn`` (assistant/speech/calibration.yaml for
``utterance``, calibration_session.yaml for ``session``: each voice is then heard as one session,
in file order) with the tuning trade-off table it implies.
"""
from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np
import yaml

from assistant.speech.base import make_recognizer
from assistant.speech.confidence import FEATURES, calibration_path, fit_logistic
from assistant.speech.evaluate import frame, load_commands
from assistant.speech.synth import VOICES, available, cached_wav
from assistant.speech.tuneset import TUNING
from robot.config import load_config

THRESHOLDS = (0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m assistant.speech.calibrate", description=__doc__.splitlines()[0])
    ap.add_argument("--voices", default=",".join(VOICES))
    ap.add_argument("--l2", type=float, default=1.0)
    ap.add_argument("--config", default=None)
    ap.add_argument("--out", default=None, help="default: the calibration file of the configured speech.cmn")
    args = ap.parse_args(argv)
    config = load_config(args.config)
    out = Path(args.out) if args.out else calibration_path(config.speech.cmn)
    # fitted per decode without warping: speech.vtln's vote combines these per-decode confidences
    config = dataclasses.replace(config, speech=dataclasses.replace(config.speech, confidence="posterior", vtln="off"))
    recognizer = make_recognizer(config)
    tuning = load_commands(TUNING)
    cache = config.resolve(config.speech.cache_dir) / "wav"
    rows, labels, oog = [], [], []
    for name in args.voices.split(","):
        voice = VOICES[name]
        if not available(voice):
            continue
        recognizer.reset_session()
        for text, is_oog in [(t, False) for t in tuning.commands] + [(t, True) for t in tuning.out_of_grammar]:
            heard = recognizer.recognize_file(cached_wav(text, voice, cache))
            got = frame(heard.text) if heard.text and heard.in_grammar else None
            if got is None or "f_length" not in heard.details:
                continue
            rows.append([float(heard.details[f"f_{f}"]) for f in FEATURES])
            labels.append(float(not is_oog and got == frame(text)))
            oog.append(is_oog)
        print(f"{name}: {len(rows)} hypotheses so far", flush=True)
    x, y, o = np.array(rows), np.array(labels), np.array(oog)
    w, b = fit_logistic(x, y, args.l2)
    p = 1.0 / (1.0 + np.exp(-(x @ w + b)))
    table = {float(t): {"right": int(((p >= t) & (y == 1)).sum()),
                        "wrong": int(((p >= t) & (y == 0) & ~o).sum()),
                        "out_of_grammar": int(((p >= t) & o).sum())} for t in THRESHOLDS}
    data = {"fitted_on": f"{Path(TUNING).name}, voices {args.voices}, {len(y)} parsing hypotheses, "
                         f"cmn {config.speech.cmn}",
            "l2": args.l2, "weights": {f: round(float(v), 4) for f, v in zip(FEATURES, w)},
            "intercept": round(b, 4), "tuning_trade_off": table}
    header = "# Calibrated speech confidence, written by `python -m assistant.speech.calibrate` (do not edit).\n"
    out.write_text(header + yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    for t, row in table.items():
        print(f"t={t:g}: {row}")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
