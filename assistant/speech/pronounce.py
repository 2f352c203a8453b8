"""Pronunciations for the grammar words: cmudict, then our domain dictionary, then derivations.

A grammar word missing from the decoder's dictionary makes pocketsphinx refuse the grammar,
so every word gets a pronunciation here or a SpeechError naming it. Order of lookup:
``domain.dict`` (hand-written, wins), the cmudict shipped with pocketsphinx, a plural of a
known word (+S / +Z / +IH Z), a compound of two known words (leftmost = left + most), and last
a crude letter-to-sound guess (listed in ``Pronouncer.guessed``; tests keep the core vocabulary
free of guesses: add such words to domain.dict).
"""
from __future__ import annotations

import functools
from pathlib import Path

from assistant.speech.errors import SpeechError

DOMAIN_DICT = Path(__file__).with_name("domain.dict")
_VOICELESS = {"P", "T", "K", "F", "TH"}
_SIBILANT = {"S", "Z", "SH", "ZH", "CH", "JH"}


def cmudict_path() -> Path:
    """The US-English dictionary inside the pocketsphinx wheel."""
    import pocketsphinx  # noqa: PLC0415

    return Path(pocketsphinx.get_model_path()) / "en-us" / "cmudict-en-us.dict"


def read_dict(path: Path) -> dict[str, list[str]]:
    """word -> pronunciations (phone strings) of a Sphinx dictionary file; 'word(2)' are variants."""
    out: dict[str, list[str]] = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        parts = line.split("#", 1)[0].split()
        if len(parts) < 2:
            continue
        word = parts[0].lower()
        if word.endswith(")") and "(" in word:
            word = word[: word.index("(")]
        out.setdefault(word, []).append(" ".join(p.upper() for p in parts[1:]))
    return out


@functools.lru_cache(maxsize=2)
def _dictionaries(domain: Path, cmu: Path) -> tuple[dict[str, list[str]], dict[str, list[str]]]:
    return read_dict(domain), read_dict(cmu)


def _plural_of(word: str, known: dict[str, list[str]]) -> str | None:
    for suffix, cut in (("s", ""), ("es", ""), ("ies", "y")):
        if word.endswith(suffix) and len(word) > len(suffix) + 1:
            base = word[: -len(suffix)] + cut
            if base in known:
                phones = known[base][0]
                last = phones.split()[-1]
                end = "IH Z" if last in _SIBILANT else ("S" if last in _VOICELESS else "Z")
                return f"{phones} {end}"
    return None


def _compound_of(word: str, known: dict[str, list[str]]) -> str | None:
    """Two known words of 3+ letters glued together, the most balanced split first."""
    splits = [(word[:i], word[i:]) for i in range(3, len(word) - 2)]
    splits = [(h, t) for h, t in splits if h in known and t in known]
    if not splits:
        return None
    head, tail = max(splits, key=lambda ht: min(len(ht[0]), len(ht[1])))
    return f"{known[head][0]} {known[tail][0]}"


_DIGRAPHS = {"tch": "CH", "ch": "CH", "sh": "SH", "th": "TH", "ph": "F", "ck": "K", "ng": "NG",
             "qu": "K W", "ee": "IY", "oo": "UW", "ou": "AW", "ai": "EY", "ay": "EY", "ea": "IY",
             "oa": "OW", "ie": "IY", "wh": "W", "kn": "N", "gh": ""}
_LETTERS = {"a": "AE", "b": "B", "c": "K", "d": "D", "e": "EH", "f": "F", "g": "G", "h": "HH", "i": "IH",
            "j": "JH", "k": "K", "l": "L", "m": "M", "n": "N", "o": "AA", "p": "P", "q": "K", "r": "R",
            "s": "S", "t": "T", "u": "AH", "v": "V", "w": "W", "x": "K S", "y": "IY", "z": "Z"}


def letter_to_sound(word: str) -> str | None:
    """A crude spelling-to-phones guess (last resort, reported in ``Pronouncer.guessed``)."""
    w = word.lower()
    if not w.isalpha():
        return None
    if len(w) > 3 and w.endswith("e") and w[-2] not in "aeiou":
        w = w[:-1]                                    # silent final e
    phones: list[str] = []
    i = 0
    while i < len(w):
        for n in (3, 2, 1):
            chunk = w[i:i + n]
            table = _DIGRAPHS if n > 1 else _LETTERS
            if len(chunk) == n and chunk in table:
                if table[chunk]:
                    phones.append(table[chunk])
                i += n
                break
    out = " ".join(phones).split()
    return " ".join(p for k, p in enumerate(out) if k == 0 or p != out[k - 1]) or None


class Pronouncer:
    """Finds a pronunciation for every word, reporting those it had to derive."""

    def __init__(self, domain: Path = DOMAIN_DICT, cmu: Path | None = None) -> None:
        self.domain, self.cmu = _dictionaries(domain, cmu or cmudict_path())
        self.guessed: set[str] = set()          # words pronounced by letter_to_sound

    def in_cmudict(self, word: str) -> bool:
        return word.lower() in self.cmu

    def pronunciations(self, word: str) -> list[str]:
        """All pronunciations of a word; SpeechError naming the word when none can be found."""
        w = word.lower()
        if w in self.domain:
            return self.domain[w]
        if w in self.cmu:
            return self.cmu[w]
        known = {**self.cmu, **self.domain}
        derived = _plural_of(w, known) or _compound_of(w, known)
        if derived is None:
            derived = letter_to_sound(w)
            if derived is not None:
                self.guessed.add(w)
        if derived is None:
            raise SpeechError(f"no pronunciation for the grammar word '{word}': add a line "
                              f"'{w} PH ON ES' (CMU phones) to {DOMAIN_DICT}")
        return [derived]

    def missing(self, words: set[str] | frozenset[str]) -> dict[str, list[str]]:
        """Words not in cmudict (or overridden by domain.dict) -> their pronunciations."""
        return {w: self.pronunciations(w) for w in sorted(words)
                if w.lower() in self.domain or w.lower() not in self.cmu}
