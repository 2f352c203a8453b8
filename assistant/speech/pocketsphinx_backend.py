"""pocketsphinx 5 back end: decode over the command grammar, confidence from the n-best list.

One decoder is created per recogniser and reused for every utterance. It searches the command
grammar (``speech.search``: ``lm`` = a trigram of grammar samples with n-best grammar rescoring,
the default and the most accurate; ``fsg`` = the grammar's minimal word automaton; ``jsgf`` = the
JSGF itself, which pocketsphinx expands into seconds-per-sentence FSGs here), with pronunciations
added for words cmudict lacks. The confidence is the n-best posterior share of the chosen
hypothesis' action frame (assistant/speech/confidence.py).
"""
from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np

from assistant.speech.base import Framer, Recognizer, Validator
from assistant.speech.confidence import frame_posterior
from assistant.speech.grammar import CommandGrammar, command_grammar
from assistant.speech.fsg import cached_fsg
from assistant.speech.lm import cached_lm
from assistant.speech.pronounce import Pronouncer
from robot.config import Config
from robot.errors import SpeechError

SEARCH = "commands"


def _model_dir() -> Path:
    import pocketsphinx  # noqa: PLC0415

    return Path(pocketsphinx.get_model_path()) / "en-us"


class PocketsphinxRecognizer(Recognizer):
    """Grammar-constrained pocketsphinx decoding (the default back end)."""

    name = "pocketsphinx"

    def __init__(self, config: Config, validator: Validator | None = None,
                 grammar: CommandGrammar | None = None, framer: Framer | None = None) -> None:
        super().__init__(config, validator, framer)
        try:
            from pocketsphinx import Config as PsConfig, Decoder  # noqa: PLC0415
        except ImportError as e:
            raise SpeechError(f"pocketsphinx is not installed ({e}); run `make venv`") from None
        if config.speech.sample_rate != 16000:
            raise SpeechError(f"{config.source}: speech.sample_rate is {config.speech.sample_rate}; "
                              "the pocketsphinx US-English model needs 16000")
        self.grammar = grammar or command_grammar(config)
        model = _model_dir()
        self.pronouncer = Pronouncer()
        self.decoder = Decoder(PsConfig(hmm=str(model / "en-us"), dict=str(model / "cmudict-en-us.dict"),
                                        lm=None, samprate=16000, loglevel="FATAL", fsgusefiller=False,
                                        lw=config.speech.lm_weight))
        for word, prons in self.pronouncer.missing(self.grammar.words).items():
            for k, phones in enumerate(prons):
                self.decoder.add_word(word if k == 0 else f"{word}({k + 1})", phones, False)
        try:
            if config.speech.search == "fsg":
                path = cached_fsg(self.grammar.parsed, self.grammar.jsgf, config.resolve(config.speech.cache_dir))
                self.decoder.add_fsg(SEARCH, self.decoder.read_fsg(str(path)))
            elif config.speech.search == "jsgf":
                self.decoder.add_jsgf_string(SEARCH, self.grammar.jsgf)
            else:
                lm = cached_lm(self.grammar, config.resolve(config.speech.cache_dir),
                               config.speech.lm_sentences, config.seed)
                self.decoder.add_lm_file(SEARCH, str(lm))
        except (RuntimeError, ValueError) as e:
            raise SpeechError(f"pocketsphinx refused the generated grammar ({e}); a grammar word may "
                              "lack a pronunciation: add it to assistant/speech/domain.dict") from None
        self.decoder.activate_search(SEARCH)

    def accepts(self, text: str) -> bool:
        return self.grammar.accepts(text)

    def _run(self, decoder, audio: np.ndarray):
        decoder.start_utt()
        decoder.process_raw(audio.tobytes(), no_search=False, full_utt=True)
        decoder.end_utt()
        return decoder.hyp()

    def _nbest(self, n: int) -> list[tuple[str, float]]:
        """Up to ``n`` n-best (words, score) pairs (fillers dropped); pocketsphinx's generator can
        fail part-way on an empty lattice path, which ends the list."""
        out: list[tuple[str, float]] = []
        try:
            for alt in itertools.islice(self.decoder.nbest(), n):
                words = " ".join(w for w in alt.hypstr.split() if not w.startswith(("<", "[")))
                out.append((words, float(alt.score)))
        except AttributeError:
            pass
        return out

    def _decode(self, audio: np.ndarray) -> tuple[str, float, dict[str, float | str]]:
        hyp = self._run(self.decoder, audio)
        if hyp is None or not hyp.hypstr.strip():
            return "", 0.0, {"reason": "no sentence of the grammar fits the audio"}
        text, rank = hyp.hypstr, 0
        alts = self._nbest(self.config.speech.nbest)      # every search: the confidence needs it
        if self.config.speech.search == "lm" and alts and not self.grammar.accepts(text):
            # grammar rescoring: the best of the n-best list that is a sentence of the grammar
            rank = next((k for k, (words, _) in enumerate(alts) if self.grammar.accepts(words)), -1)
            text = alts[rank][0] if rank >= 0 else text
        # the n-best scores share one scale; the first-best only stands in when the list is empty
        alts = alts or [(hyp.hypstr, 1.0)]
        key = self.framer or (lambda words: words)
        confidence = frame_posterior(alts, text, key, self.grammar.accepts,
                                     self.config.speech.posterior_scale)
        return text, confidence, {"posterior": float(hyp.prob), "nbest_rank": float(rank),
                                  "first_best": hyp.hypstr}
