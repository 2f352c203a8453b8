"""Tokens for the domain grammar: normalised text, spaCy lemmas/POS, and longest-phrase matching.

spaCy (``config.language.spacy_model``, loaded once per model name) gives tokens, lemmas and
coarse POS tags; the grammar in rules.py never relies on its dependency parse, which the small
model gets wrong on imperatives (NOTES.md).
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from perception.errors import ModelError

_NLP_CACHE: dict[str, object] = {}
_CONTRACTIONS = [
    (r"\bthat's\b", "that is"), (r"\bit's\b", "it is"), (r"\bwhat's\b", "what is"), (r"\bwhere's\b", "where is"), (r"\bhow's\b", "how is"), (r"\bi'm\b", "i am"),
    (r"\bwe're\b", "we are"), (r"\byou're\b", "you are"), (r"\bthey're\b", "they are"),
    (r"\bthere's\b", "there is"), (r"\bhere's\b", "here is"), (r"\blet's\b", "let us"),
    (r"\bdon't\b", "do not"), (r"\bdoesn't\b", "does not"), (r"\bisn't\b", "is not"),
    (r"\bwhich's\b", "which is"), (r"\bwho's\b", "who is"), (r"\bi'd\b", "i would"), (r"\byou've\b", "you have"),
    (r"\bcan'?t\b", "can not"), (r"\bwon't\b", "will not"), (r"\bain't\b", "is not"),
    (r"\b(\w+)(?:n't|'nt)\b", r"\1 not"),                            # "aren't", "wasn't", "is'nt"
    (r"\b(\w+)'re\b", r"\1 are"), (r"\b(\w+)'ve\b", r"\1 have"), (r"\b(\w+)'ll\b", r"\1 will"),
    (r"\b(i|you|we|they|he|she)'d\b", r"\1 would"),
]
_WH_IS = r"^((?:so |and |ok |okay )?(?:what|which|where|who|how)(?: [a-z]+){0,2})'s\b"   # 's = is
CONTENT_POS = {"NOUN", "PROPN", "ADJ", "X", "VERB", "NUM", "INTJ"}


@dataclass(frozen=True)
class Tok:
    """One normalised token: lowercase text, spaCy lemma and coarse POS."""

    text: str
    lemma: str
    pos: str


def spacy_model(name: str):
    """The spaCy pipeline ``name`` (tagger + lemmatizer only), loaded once per process."""
    nlp = _NLP_CACHE.get(name)
    if nlp is None:
        try:
            import spacy

            nlp = spacy.load(name, exclude=["ner", "parser"])
        except OSError as err:
            raise ModelError(f"spaCy model '{name}' is not installed: pip install the package named by "
                             f"language.spacy_model in config.yaml ({err}).") from err
        _NLP_CACHE[name] = nlp
    return nlp


def normalise(text: str) -> str:
    """Lowercase, expand contractions, hyphens to spaces, drop punctuation, single spaces."""
    s = text.lower().replace("\u2019", "'").replace("\u2018", "'")
    for pat, rep in _CONTRACTIONS:
        s = re.sub(pat, rep, s)
    s = re.sub(_WH_IS, r"\1 is", s)                     # "which one's closer", "what colour's the tape"
    s = re.sub(r"(\w)'s\b", r"\1", s)                    # possessive "robot's" -> "robot"
    s = s.replace("-", " ").replace("_", " ")
    s = re.sub(r"[^a-z0-9' ]+", " ", s).replace("'", " ")
    return " ".join(s.split())


def tokenize(text: str, nlp) -> list[Tok]:
    """Normalised text -> tokens with spaCy lemmas and POS (one token per whitespace word)."""
    words = text.split()
    if not words:
        return []
    from spacy.tokens import Doc

    doc = Doc(nlp.vocab, words=words)
    for _, proc in nlp.pipeline:
        doc = proc(doc)
    return [Tok(t.text, t.lemma_.lower(), t.pos_) for t in doc]


def match(words: list[str], i: int, table: dict[str, str] | set[str] | list[str], max_len: int = 6):
    """Longest phrase of ``table`` starting at words[i]: (phrase, value, length) or None."""
    for n in range(min(max_len, len(words) - i), 0, -1):
        phrase = " ".join(words[i:i + n])
        if phrase in table:
            value = table[phrase] if isinstance(table, dict) else phrase
            return phrase, value, n
    return None


def strip_phrases(words: list[str], phrases: set[str]) -> list[int]:
    """Indices of words that are not part of any of ``phrases`` (fillers), scanning left to right."""
    keep: list[int] = []
    i = 0
    while i < len(words):
        hit = match(words, i, phrases, max_len=9)      # "would you be so kind as to": seven words
        if hit:
            i += hit[2]
        else:
            keep.append(i)
            i += 1
    return keep
