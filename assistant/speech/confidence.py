"""Acoustic confidence: how well a free phone decode agrees with the grammar hypothesis.

A grammar decoder always returns some sentence of its grammar, even for words outside it,
and pocketsphinx's hypothesis probability does not separate right from wrong (NOTES.md).
So we decode the same audio a second time with an unconstrained phone loop and score
``1 - edit_distance(phones of hypothesis, free phones) / len(phones of hypothesis)``:
near 1 when the grammar path is what the audio sounds like, low when the grammar forced
foreign audio into its words.
"""
from __future__ import annotations

import numpy as np

# Phones that never count (silence and noise models of the acoustic model).
NON_SPEECH = {"SIL", "+NSN+", "+SPN+", "+BREATH+", "+COUGH+", "+NOISE+", "+UM+", "+UH+"}
# Broad classes that a synthetic or accented voice confuses; a substitution inside one is cheap.
_CLASSES = [
    {"AA", "AO", "AH", "AW", "OW", "UH", "ER"},
    {"AE", "EH", "EY", "IH", "IY", "AY", "OY", "Y"},
    {"UW", "W"},
    {"P", "B"}, {"T", "D", "DH", "TH"}, {"K", "G", "NG"},
    {"S", "Z", "SH", "ZH", "CH", "JH"}, {"F", "V", "HH"},
    {"M", "N"}, {"L", "R"},
]
_CLASS_OF = {p: i for i, c in enumerate(_CLASSES) for p in c}


def speech_phones(phones: list[str] | str) -> list[str]:
    """Phones without silence/noise; accepts a list or a space-separated string."""
    seq = phones.split() if isinstance(phones, str) else phones
    return [p for p in seq if p.upper() not in NON_SPEECH]


def substitution_cost(a: str, b: str) -> float:
    """0 for equal phones, 0.5 inside a broad class, 1 otherwise."""
    if a == b:
        return 0.0
    ca, cb = _CLASS_OF.get(a), _CLASS_OF.get(b)
    return 0.5 if ca is not None and ca == cb else 1.0


def phone_distance(ref: list[str], hyp: list[str]) -> float:
    """Weighted Levenshtein distance (insert/delete 1, substitutions as ``substitution_cost``)."""
    n, m = len(ref), len(hyp)
    prev = np.arange(m + 1, dtype=np.float64)
    for i in range(1, n + 1):
        cur = np.empty(m + 1)
        cur[0] = i
        for j in range(1, m + 1):
            cur[j] = min(prev[j] + 1.0, cur[j - 1] + 1.0,
                         prev[j - 1] + substitution_cost(ref[i - 1], hyp[j - 1]))
        prev = cur
    return float(prev[m])


def phone_agreement(expected: list[str], heard: list[str]) -> float:
    """Confidence in [0, 1]: 1 - distance / len(expected); 0 when nothing was expected."""
    ref, hyp = speech_phones(expected), speech_phones(heard)
    if not ref:
        return 0.0
    return float(max(0.0, 1.0 - phone_distance(ref, hyp) / len(ref)))
