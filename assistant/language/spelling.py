"""Typos and near-misses: "blok" is read as "block", and the reply says so.

A word the lexicon lacks is read as a lexicon word when (1) it is within a small edit distance
of it (Damerau: insertions, deletions, substitutions and swaps; 1 for words up to 5 letters, 2
for longer ones), and (2) it is not an ordinary English word itself: its frequency (wordfreq's
Zipf scale) is below ``ENGLISH_ZIPF`` and at least ``MARGIN`` below the lexicon word's. So
"fox" stays an unknown word rather than becoming "box". A rare English word (below
``RARE_ZIPF``) one edit from a lexicon word at least ``RARE_MARGIN`` more frequent is read as
that word too ("bowel" -> bowl, "blu" -> blue, "cpu" -> cup): said to a table-top robot it is far
more likely the common word mistyped, and the reply says how it was read. A short word may also
be one letter shorter than a lexicon word with a doubled letter and one edit from it once that
double is written once ("apel" -> apple). A short word without a vowel ("rd") is no English word
whatever its frequency (abbreviations). When two different lexicon words fit
equally well, the robot asks which one was meant.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

from assistant.language.errors import LanguageError

FUNCTION_ZIPF = 6.0     # "are", "the", "of": never the word a typo is read as
ENGLISH_ZIPF = 3.2      # a word this frequent is English in its own right ("sorting"), not a typo
MARGIN = 1.0            # the lexicon word must be this much more frequent than the typo
RARE_ZIPF = 4.0        # below this, an English word one edit from a much commoner lexicon word...
RARE_MARGIN = 1.0      # ...this much commoner ("ping" 3.8 stays, pink 4.5 is too close) is read as it
TIE_ZIPF = 0.5          # equally close candidates this close in frequency: ask


@dataclass(frozen=True)
class Correction:
    """One word read as another ("blok" -> "block")."""

    said: str
    read_as: str

    def sentence(self) -> str:
        return f"I read '{self.said}' as '{self.read_as}'."


@functools.lru_cache(maxsize=65536)
def zipf(word: str) -> float:
    """wordfreq's Zipf frequency of an English word (0 for a word it has never seen)."""
    from wordfreq import zipf_frequency

    return float(zipf_frequency(word, "en"))


def distance(a: str, b: str, limit: int = 2) -> int:
    """Optimal-string-alignment (Damerau) edit distance, cut off above ``limit``."""
    if abs(len(a) - len(b)) > limit:
        return limit + 1
    prev2: list[int] | None = None
    prev = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        cur = [i] + [0] * len(b)
        for j, cb in enumerate(b, 1):
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (ca != cb))
            if prev2 is not None and i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                cur[j] = min(cur[j], prev2[j - 2] + 1)
        if min(cur) > limit:
            return limit + 1
        prev2, prev = prev, cur
    return prev[-1]


def _dropped_double(typo: str, word: str) -> bool:
    """True when ``typo`` is ``word`` with one of its doubled letters written once ("aple", "botle")."""
    return len(word) == len(typo) + 1 and any(
        word[k] == word[k + 1] and word[:k] + word[k + 1:] == typo for k in range(len(word) - 1))


def _single(word: str) -> str:
    """``word`` with each doubled letter written once ("apple" -> "aple")."""
    return "".join(c for k, c in enumerate(word) if k == 0 or c != word[k - 1])


def _plural_pair(a: str, b: str) -> bool:
    return a + "s" == b or b + "s" == a or a + "es" == b or b + "es" == a


class Speller:
    """Corrects words against one vocabulary (the lexicon's)."""

    def __init__(self, vocabulary: set[str], preferred: set[str] | None = None) -> None:
        self.vocab = vocabulary
        self.preferred = preferred or set()     # words of object references win a tie ("tpo" -> top, not too)
        self.targets = sorted(w for w in vocabulary if len(w) >= 3 and w.isalpha() and zipf(w) < FUNCTION_ZIPF)
        self.function_words = sorted(w for w in vocabulary if len(w) >= 3 and w.isalpha() and zipf(w) >= FUNCTION_ZIPF)

    def candidates(self, word: str) -> list[tuple[int, float, str]]:
        """(distance, -zipf, lexicon word) of the words ``word`` may be a typo of, best first."""
        if word in self.vocab or not word.isalpha() or len(word) < 2:
            return []
        own = zipf(word)
        if len(word) <= 3 and not set(word) & set("aeiouy"):
            own = 0.0                                    # "rd", "blk": an abbreviation, not a word
        if own >= RARE_ZIPF:
            return []
        limit = 1 if len(word) <= 5 else 2
        if own >= ENGLISH_ZIPF:                          # a rare English word: one edit, far commoner word
            return self._near(word, own, 1, RARE_MARGIN)
        swapped = [f for f in self.function_words if sorted(f) == sorted(word) and distance(word, f, 1) == 1]
        if swapped:                                      # "teh": two letters swapped in "the"
            return [(1, -zipf(swapped[0]), swapped[0])]
        return self._near(word, own, limit, MARGIN)

    def _near(self, word: str, own: float, limit: int, margin: float) -> list[tuple[float, float, str]]:
        """Lexicon words within ``limit`` edits of ``word`` and ``margin`` commoner, best first."""
        out = []
        for t in self.targets:
            if abs(len(t) - len(word)) > limit or (len(word) <= 3 and t[0] != word[0]):
                continue
            d = distance(word, t, limit)
            if d > limit and limit == 1 and len(t) == len(word) + 1 and distance(word, _single(t), 1) <= 1:
                d = 1.5                                  # "apel": a doubled letter dropped and a swap
            if d <= limit + 0.5 and zipf(t) - own >= margin:
                out.append((d - 0.5 * _dropped_double(word, t) - 0.25 * (t in self.preferred), -zipf(t), t))
        return sorted(out)

    def correct(self, words: list[str]) -> tuple[list[str], list[Correction]]:
        """The words with typos replaced, and what was replaced; LanguageError on a tie."""
        out, fixes = [], []
        for w in words:
            cands = self.candidates(w)
            if not cands:
                out.append(w)
                continue
            same_start = [c for c in cands if c[0] == cands[0][0] and c[2][0] == w[0]]
            if same_start:                   # people rarely mistype the first letter: "yelow" is yellow
                cands = same_start + [c for c in cands if c not in same_start]
            best = cands[0]
            rivals = [c for c in cands[1:] if c[0] == best[0] and c[1] - best[1] < TIE_ZIPF
                      and not _plural_pair(c[2], best[2]) and (c[2][0] == w[0]) == (best[2][0] == w[0])]
            if rivals:
                options = " or ".join(f"'{c[2]}'" for c in [best] + rivals[:2])
                raise LanguageError(f"I don't know the word '{w}': did you mean {options}?", word=w,
                                    kind="unknown_word")
            out.append(best[2])
            fixes.append(Correction(w, best[2]))
        return out, fixes
