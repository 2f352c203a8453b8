"""A spoken conversation: the recogniser hears, the dialog session answers, taught words are heard.

``SpeechSession`` joins a recogniser to a dialog ``Session`` (assistant/dialog/session.py). When it
starts, the recogniser's grammar is the command grammar with the session's taught words (its user
lexicon) and learned task words; after every turn that teaches or forgets a word, typed or
spoken, the grammar is rebuilt (a new word's pronunciation comes from assistant/speech/pronounce.py),
so a taught word can be said in the next turn and a forgotten one no longer can. Hypotheses are
read (confidence, VTLN vote, the parse check) with the dialog's current lexicon. A hypothesis that
needs confirmation is not acted on: the caller asks, then passes the text to ``handle``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from assistant.dialog.expect import TurnOutcome
from assistant.speech.audio import SAMPLE_RATE, read_wav
from assistant.speech.base import Hypothesis, Recognizer, backend_class, parse_framer
from assistant.speech.grammar import CommandGrammar, command_grammar, taught_words
from robot.config import Config


@dataclass
class Heard:
    """One utterance: what was heard, and the dialog's answer when it was acted on (else None)."""

    hypothesis: Hypothesis
    outcome: TurnOutcome | None


class SpeechSession:
    """A recogniser over one dialog session's words (see the module docstring)."""

    def __init__(self, session, recognizer: Recognizer | None = None, config: Config | None = None) -> None:
        """``session``: a dialog ``Session``; ``recognizer``: default the configured back end, built
        with ``config`` (default the session's; e.g. with a speech profile)."""
        self.session = session
        self.config = config or session.config
        self._state: tuple | None = None
        if recognizer is None:
            cls = backend_class(self.config.speech.backend)
            recognizer = cls(self.config, None, grammar=self.grammar())
        self.recognizer = recognizer
        self.refresh()

    @property
    def taught(self) -> tuple[str, ...]:
        """The session's taught words that can be spoken."""
        return taught_words(self.session.words.words)

    def grammar(self) -> CommandGrammar:
        """The command grammar with the session's taught words and learned task words."""
        tasks = tuple(sorted(t for t in self.session.known_tasks() if re.fullmatch(r"[a-z][a-z' ]*", t)))
        return command_grammar(self.config, extra_tasks=tasks, words=self.session.words.words)

    def refresh(self) -> bool:
        """Rebuild the grammar and the reading of hypotheses if a word or task was taught or
        forgotten, or the dialog's lexicon changed; True when it did."""
        lexicon = self.session.manager.lexicon
        words = self.session.words.words
        state = (id(lexicon), tuple(sorted((w, t.kind) for w, t in words.labels.items())),
                 tuple(sorted(words.synonyms.items())), tuple(sorted(self.session.known_tasks())))
        if state == self._state:
            return False
        self.recognizer.set_grammar(self.grammar())
        framer = parse_framer(self.config, lexicon, frozenset(self.taught))
        self.recognizer.framer = framer
        self.recognizer.validator = None if framer is None else (lambda text: framer(text) is not None)
        self._state = state
        return True

    def handle(self, text: str) -> TurnOutcome:
        """One turn of the dialog (heard and confirmed, or typed); the grammar follows what it taught."""
        try:
            return self.session.handle(text)
        finally:
            self.refresh()

    def hear(self, audio: np.ndarray, act: bool = True) -> Heard:
        """Recognise an utterance and (``act``) answer it, unless it is silent or needs confirmation."""
        hyp = self.recognizer.recognize(audio)
        if not act or hyp.silent or hyp.needs_confirmation:
            return Heard(hyp, None)
        return Heard(hyp, self.handle(hyp.text))

    def hear_file(self, path: str | Path, act: bool = True) -> Heard:
        """``hear`` a WAV file (resampled to 16 kHz mono)."""
        return self.hear(read_wav(path, SAMPLE_RATE), act)
