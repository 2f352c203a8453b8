"""Vosk (Kaldi) back end, used when ``speech.vosk_model`` names an unpacked model directory.

The recogniser is restricted to the command grammar's word list (plus ``[unk]``, so foreign
words surface as out-of-grammar instead of being forced onto a command word). No model is
bundled or downloaded: without one, construction fails with a SpeechError saying what to set.
"""
from __future__ import annotations

import json

import numpy as np

from assistant.speech.base import Framer, Recognizer, Validator
from assistant.speech.grammar import CommandGrammar, command_grammar
from robot.config import Config
from assistant.speech.errors import SpeechError

NO_MODEL = ("Vosk needs a model: set speech.vosk_model in config.yaml to an unpacked model directory "
            "(e.g. vosk-model-small-en-us-0.15 from alphacephei.com/vosk/models); none is bundled")


def vosk_word_list(grammar: CommandGrammar) -> list[str]:
    """The KaldiRecognizer grammar: every command word, then ``[unk]`` for anything else."""
    return grammar.word_list() + ["[unk]"]


class VoskRecognizer(Recognizer):
    """Grammar-restricted Vosk decoding; confidence is the mean word confidence Vosk reports."""

    name = "vosk"

    def __init__(self, config: Config, validator: Validator | None = None,
                 grammar: CommandGrammar | None = None, framer: Framer | None = None) -> None:
        super().__init__(config, validator, framer)
        if not config.speech.vosk_model:
            raise SpeechError(NO_MODEL)
        path = config.resolve(config.speech.vosk_model)
        if not (path.is_dir() and ((path / "am").exists() or (path / "final.mdl").exists())):
            raise SpeechError(f"{config.source}: speech.vosk_model is {path}, which is not an unpacked Vosk "
                              "model directory (it needs am/ and conf/); " + NO_MODEL.split(": ", 1)[1])
        try:
            import vosk  # noqa: PLC0415
        except ImportError as e:
            raise SpeechError(f"the vosk package is not installed ({e}); run `make venv`") from None
        vosk.SetLogLevel(-1)
        self.grammar = grammar or command_grammar(config)
        self.model = vosk.Model(str(path))
        self._vosk = vosk
        self.words_json = json.dumps(vosk_word_list(self.grammar))

    def set_grammar(self, grammar: CommandGrammar) -> None:
        """Restrict the next utterances to ``grammar``'s words (a new KaldiRecognizer is made per utterance)."""
        self.grammar = grammar
        self.words_json = json.dumps(vosk_word_list(grammar))

    def accepts(self, text: str) -> bool:
        return "[unk]" not in text and self.grammar.accepts(text)

    def _decode(self, audio: np.ndarray) -> tuple[str, float, dict[str, float | str]]:
        rec = self._vosk.KaldiRecognizer(self.model, 16000, self.words_json)
        rec.SetWords(True)
        rec.AcceptWaveform(audio.tobytes())
        result = json.loads(rec.FinalResult())
        words = result.get("result", [])
        text = " ".join(w["word"] for w in words) or result.get("text", "")
        conf = float(np.mean([w.get("conf", 0.0) for w in words])) if words else 0.0
        return text, conf, {"raw": result.get("text", "")}
