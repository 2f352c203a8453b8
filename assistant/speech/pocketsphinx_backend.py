"""pocketsphinx 5 back end: decode over the command grammar, confidence from a calibrated model.

One decoder is created per recogniser and reused for every utterance. It searches the command
grammar (``speech.search``: ``lm`` = a trigram of grammar samples, the default and the most
accurate; ``fsg`` = the grammar's minimal word automaton; ``jsgf`` = the JSGF itself, which
pocketsphinx expands into seconds-per-sentence FSGs here), with pronunciations added for words
cmudict lacks. After the ``lm`` search the hypothesis is the best grammar path of the word lattice
(``speech.rescore: lattice``, assistant/speech/lattice.py) or the first grammar sentence of the
n-best list (``nbest``). The confidence is a logistic model of lattice and n-best evidence fitted
on the tuning set (``speech.confidence: calibrated``) or the n-best posterior share of the chosen
hypothesis' action frame (``posterior``; assistant/speech/confidence.py). With ``speech.vtln: grid``
an unconfident utterance is decoded again at other frequency warps and the readings vote on the
action frame (assistant/speech/vtln.py). With ``speech.cmn: session`` the cepstral mean is carried
from utterance to utterance, per warp (assistant/speech/session.py). ``speech.adaptation`` loads a
speech profile (MAP means or an MLLR transform, assistant/speech/adapt.py) over the wheel model.
"""
from __future__ import annotations

import itertools
import math
import tempfile
from pathlib import Path

import numpy as np

from assistant.speech.adapt import load_profile, wheel_model
from assistant.speech.base import Framer, Recognizer, Validator
from assistant.speech.confidence import calibration_path, frame_posterior, lattice_posterior, load_calibration
from assistant.speech.grammar import CommandGrammar, command_grammar
from assistant.speech.fsg import cached_fsg
from assistant.speech.lattice import free_path, grammar_dfa, grammar_paths, read_slf
from assistant.speech.lm import cached_lm
from assistant.speech.pronounce import Pronouncer
from assistant.speech.session import CepstralSession
from assistant.speech.vtln import Reading, accept_first, vote
from robot.config import Config
from assistant.speech.errors import SpeechError

SEARCH = "commands"
FREE_WORD_LOGP = math.log(1.0 / 500.0)     # the free lattice path: any of ~500 words, uniformly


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
        model = wheel_model().parent
        self.pronouncer = Pronouncer()
        profile = load_profile(config.resolve(config.speech.adaptation)) if config.speech.adaptation else None
        self.decoder = Decoder(PsConfig(hmm=str(model / "en-us"), dict=str(model / "cmudict-en-us.dict"),
                                        lm=None, samprate=16000, loglevel="FATAL", fsgusefiller=False,
                                        lw=config.speech.lm_weight, **(profile.decoder_options() if profile else {})))
        s = config.speech
        self.lattice = s.search == "lm" and s.rescore == "lattice"
        self._known: set[str] = set()           # words added to the decoder's dictionary
        self._search(self.grammar)
        calibrated = s.confidence == "calibrated" and self.lattice
        self.calibration = load_calibration(calibration_path(s.cmn)) if calibrated else None
        self._tmp = tempfile.TemporaryDirectory(prefix="ps-lattice-")
        self._front: tuple[float | None, str] = (None, "batch")   # (warp, cmn) the front end was built with
        self.session = CepstralSession()

    def _search(self, grammar: CommandGrammar) -> None:
        """Decode over ``grammar`` from now on: pronunciations for the words the dictionary lacks
        (assistant/speech/pronounce.py), its search (LM, FSG or JSGF) and the lattice DFA."""
        config, s = self.config, self.config.speech
        for word, prons in self.pronouncer.missing(grammar.words - self._known).items():
            for k, phones in enumerate(prons):
                self.decoder.add_word(word if k == 0 else f"{word}({k + 1})", phones, False)
        self._known |= grammar.words
        try:
            if s.search == "fsg":
                path = cached_fsg(grammar.parsed, grammar.jsgf, config.resolve(s.cache_dir))
                self.decoder.add_fsg(SEARCH, self.decoder.read_fsg(str(path)))
            elif s.search == "jsgf":
                self.decoder.add_jsgf_string(SEARCH, grammar.jsgf)
            else:
                lm = cached_lm(grammar, config.resolve(s.cache_dir), s.lm_sentences, config.seed, s.lm_discount)
                self.decoder.add_lm_file(SEARCH, str(lm))
        except (RuntimeError, ValueError) as e:
            raise SpeechError(f"pocketsphinx refused the generated grammar ({e}); a grammar word may "
                              "lack a pronunciation: add it to assistant/speech/domain.dict") from None
        self.decoder.activate_search(SEARCH)
        self.dfa = grammar_dfa(grammar, s.lm_sentences, config.seed, config.resolve(s.cache_dir)) \
            if self.lattice else None
        self.grammar = grammar

    def set_grammar(self, grammar: CommandGrammar) -> None:
        """Decode over another grammar (words taught or forgotten); the session's state stays."""
        if grammar.jsgf != self.grammar.jsgf:
            self._search(grammar)

    def reset_session(self) -> None:
        """A new speaker or session: forget the carried cepstral means (speech.cmn: session)."""
        self.session.reset()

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

    def _lattice_paths(self) -> tuple[list[tuple[str, float]], float, float]:
        """k-best grammar paths of the last utterance's lattice, the free-path score and the frames."""
        s = self.config.speech
        path = Path(self._tmp.name) / "utt.slf"
        try:
            self.decoder.get_lattice().write_htk(str(path))
        except (RuntimeError, AttributeError):
            return [], -math.inf, 1.0
        lat = read_slf(path.read_text(encoding="utf-8"))
        paths = grammar_paths(lat, self.dfa, s.lattice_lw, s.lattice_wip, s.lattice_filler, s.lattice_paths)
        free = free_path(lat, s.lattice_wip + s.lattice_lw * FREE_WORD_LOGP, s.lattice_filler)
        return paths, free, max(1.0, 100.0 * max(lat.times, default=0.0))

    def _prepare(self, warp: float | None) -> None:
        """Set the front end up for the next utterance: mel filters warped by ``warp``
        (inverse_linear: f / warp; None: never warped), and with ``speech.cmn: session`` live CMN
        started from the mean the last utterance at this warp left (its own batch mean the first time).
        Only the front end is rebuilt, and only when the warp or the CMN mode changes."""
        mean = self.session.mean(warp or 1.0) if self.config.speech.cmn == "session" else None
        front = (warp, "batch" if mean is None else "live")
        if front != self._front:
            cfg = self.decoder.config
            if warp is not None:
                cfg["warp_type"] = "inverse_linear"
                cfg["warp_params"] = f"{warp:g}"
            cfg["cmn"] = front[1]
            self.decoder.reinit_feat(cfg)
            self._front = front
        if mean is not None:
            self.decoder.set_cmn(mean)

    def _decode_at(self, warp: float | None, audio: np.ndarray) -> tuple[str, float, dict[str, float | str]]:
        """One decode at ``warp``; the cepstral mean it leaves is kept for the session."""
        self._prepare(warp)
        out = self._decode_once(audio)
        if self.config.speech.cmn == "session":
            self.session.update(warp or 1.0, self.decoder.get_cmn(False))
        return out

    def _decode(self, audio: np.ndarray) -> tuple[str, float, dict[str, float | str]]:
        s = self.config.speech
        if s.vtln == "off":
            return self._decode_at(None, audio)
        readings: list[Reading] = []
        for warp in s.vtln_warps:
            readings.append(Reading(warp, *self._decode_at(warp, audio)))
            if len(readings) == 1 and accept_first(readings[0], s.vtln_accept):
                break
        if len(readings) == 1:
            chosen, confidence, agree = readings[0], readings[0].confidence, 1
        else:
            key = self.framer or (lambda words: words)
            chosen, confidence, agree = vote(readings, lambda w: key(w) if self.grammar.accepts(w) else None)
        details = dict(chosen.details)
        details.update({"vtln_warp": chosen.warp, "vtln_decodes": float(len(readings)),
                        "vtln_agree": float(agree), "single_confidence": chosen.confidence})
        return chosen.text, confidence, details

    def _decode_once(self, audio: np.ndarray) -> tuple[str, float, dict[str, float | str]]:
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
        details: dict[str, float | str] = {"posterior": float(hyp.prob), "nbest_rank": float(rank),
                                           "first_best": hyp.hypstr, "nbest_choice": text}
        paths = self._lattice_paths() if self.lattice else None
        if not paths or not paths[0]:
            confidence = frame_posterior(alts, text, key, self.grammar.accepts, self.config.speech.posterior_scale)
            return text, confidence, details
        paths, free, frames = paths
        nbest_choice, text = text, paths[0][0]
        features = self._features(paths, free, frames, text, nbest_choice, hyp.hypstr, alts, key)
        details.update({f"f_{k}": v for k, v in features.items()})
        if self.calibration is not None:
            confidence = self.calibration(features)
        else:
            confidence = features["lattice_posterior"]
        if features["free_gap"] > self.config.speech.max_free_gap:
            # words outside the grammar explain the audio much better: likely not a command at all
            details["reason"] = "a grammar-free reading fits the audio better"
            confidence = 0.0
        return text, confidence, details

    def _features(self, paths: list[tuple[str, float]], free: float, frames: float, text: str,
                  nbest_choice: str, first: str, alts: list[tuple[str, float]],
                  key: Framer) -> dict[str, float]:
        """The evidence the calibrated confidence weighs (names: confidence.FEATURES)."""
        frame_of = {w: (key(w) if self.grammar.accepts(w) else None) for w, _ in paths}
        target = frame_of[text]
        other = next((sc for w, sc in paths if frame_of[w] != target), paths[-1][1] - 50.0)
        look = frame_of.get
        return {
            "lattice_posterior": lattice_posterior(paths, text, look, 0.1),
            "lattice_posterior_sharp": lattice_posterior(paths, text, look, 0.3),
            "lattice_posterior_flat": lattice_posterior(paths, text, look, 0.03),
            "frame_margin": min(50.0, paths[0][1] - other) / 10.0,
            "free_gap": (free - paths[0][1]) / frames,
            "nbest_posterior": frame_posterior(alts, text, key, self.grammar.accepts,
                                               self.config.speech.posterior_scale),
            "nbest_agrees": float(self.grammar.accepts(nbest_choice) and key(nbest_choice) == target),
            "first_best": float(first == text),
            "length": len(text.split()) / 10.0,
        }
