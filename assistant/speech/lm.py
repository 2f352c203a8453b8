"""A trigram language model trained on sentences sampled from the command grammar.

pocketsphinx's FSG search is far too slow on the full lexicon grammar (minutes per sentence
here: every rule reference becomes a copy, and the lexicon has ~500 words), so the default
decoder searches an n-gram model instead: seeded random sentences of the JSGF grammar are
counted into a back-off trigram (pocketsphinx's own ``ArpaBoLM``, fixed discount mass). The
ARPA file is cached under ``speech.cache_dir`` keyed by a hash of the grammar and settings.
"""
from __future__ import annotations

import hashlib
import io
import random
from pathlib import Path

from assistant.speech.grammar import SAMPLING_ODDS, CommandGrammar
from robot.files import atomic_write

LM_VERSION = "2"


def corpus(grammar: CommandGrammar, n_sentences: int, seed: int) -> list[str]:
    """``n_sentences`` seeded random sentences of the grammar (one string each)."""
    rng = random.Random(seed)
    return [" ".join(grammar.parsed.sample(rng, odds=SAMPLING_ODDS)) for _ in range(n_sentences)]


def lm_key(grammar: CommandGrammar, n_sentences: int, seed: int, discount: float) -> str:
    """Cache key of an LM: changes whenever the grammar or a setting changes."""
    h = hashlib.sha1(f"{LM_VERSION}|{n_sentences}|{seed}|{discount}|".encode() + grammar.jsgf.encode())
    return h.hexdigest()[:16]


def build_lm(grammar: CommandGrammar, path: Path, n_sentences: int, seed: int, discount: float = 0.5) -> Path:
    """Write the ARPA trigram of ``n_sentences`` grammar samples to ``path`` (atomically)."""
    from pocketsphinx.lm import ArpaBoLM  # noqa: PLC0415

    text = "\n".join(corpus(grammar, n_sentences, seed)) + "\n"
    lm = ArpaBoLM(text=text, add_start=True, discount_mass=discount)
    for word in grammar.word_list():          # every grammar word gets a unigram
        lm.grams_1.setdefault(word, 1)
    lm.compute()
    buf = io.StringIO()
    lm.write(buf)
    return atomic_write(path, buf.getvalue())


def cached_lm(grammar: CommandGrammar, cache_dir: Path, n_sentences: int, seed: int,
              discount: float = 0.5) -> Path:
    """The LM file for this grammar and settings, built on first use."""
    path = cache_dir / f"commands-{lm_key(grammar, n_sentences, seed, discount)}.arpa"
    return path if path.is_file() else build_lm(grammar, path, n_sentences, seed, discount)
