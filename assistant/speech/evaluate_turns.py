"""Spoken-conversation accuracy: questions, first contact, undo / corrections, compounds, taught words.

``python -m assistant.speech.evaluate_turns [--voice kal-170] [--set FILE] [--limit N]``
The same method as the command evaluation (assistant/speech/evaluate.py, speaker-independent,
``--enrol 0``): every sentence of the set is synthesised (cached), heard by one recogniser as
one session in file order, and counts as right when the dialog's reading of what was heard
(assistant/speech/turns.py: question form and descriptions, conversation act and count,
teaching form and word, or the commands' action frames) equals that of the typed sentence and
the hypothesis would be acted on without asking. The set's ``taught`` words are given to the
grammar first, as if taught typed earlier in the session.
"""
from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

import yaml

from assistant.language.lexicon import extended_lexicon
from assistant.language.user_words import TaughtLabel, UserWords
from assistant.speech.base import backend_class, parse_framer
from assistant.speech.errors import SpeechError
from assistant.speech.grammar import command_grammar, taught_words
from assistant.speech.synth import VOICES, available, cached_wav
from robot.config import load_config
from robot.errors import RobotAssistantError

TURNS = Path(__file__).resolve().parents[2] / "tests" / "assistant" / "speech" / "conversation.yaml"


def load_turns(path: Path = TURNS) -> tuple[list[str], UserWords]:
    """The set's sentences and its taught words (a user lexicon held in memory)."""
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    words = UserWords(None)
    taught = data.get("taught") or {}
    for kind, section in (("name", "names"), ("color", "colors")):
        for w in taught.get(section, []):
            words.labels[str(w)] = TaughtLabel(str(w), kind, [{kind: {"block" if kind == "name" else "red": 1.0}}])
    for w, (kind, label) in (taught.get("synonyms") or {}).items():
        words.synonyms[str(w)] = (str(kind), str(label))
    return [str(s) for s in data["sentences"]], words


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m assistant.speech.evaluate_turns", description=__doc__.splitlines()[0])
    ap.add_argument("--voice", default="kal-170", help=f"one of {', '.join(VOICES)}")
    ap.add_argument("--set", default=str(TURNS), help="conversation set YAML")
    ap.add_argument("--limit", type=int, default=None, help="first N sentences only")
    ap.add_argument("--config", default=None)
    args = ap.parse_args(argv)
    config = load_config(args.config)
    if args.voice not in VOICES:
        raise SpeechError(f"unknown voice '{args.voice}'; use one of {', '.join(VOICES)}")
    voice = VOICES[args.voice]
    if not available(voice):
        raise SpeechError(f"voice {voice.name} is not installed (apt-get install festival festvox-kallpc16k sox)")
    sentences, words = load_turns(Path(args.set))
    lex = extended_lexicon(config, words)
    taught = frozenset(taught_words(words))
    framer = parse_framer(config, lex, taught)
    grammar = command_grammar(config, words=words)
    missing = [s for s in sentences if not grammar.accepts(s)]
    if missing:
        raise SpeechError(f"{args.set}: sentences outside the grammar: {missing[:3]}; fix the set or the lexicon")
    recognizer = backend_class(config.speech.backend)(config, lambda t: framer(t) is not None,
                                                      grammar=grammar, framer=framer)
    recognizer.reset_session()
    cache = config.resolve(config.speech.cache_dir) / "wav"
    right = asked = wrong = 0
    ms = []
    for text in sentences[: args.limit]:
        heard = recognizer.recognize_file(cached_wav(text, voice, cache))
        ms.append(heard.decode_ms)
        same = bool(heard.text) and framer(heard.text) == framer(text)
        if heard.needs_confirmation or not heard.text:
            asked += 1
            mark = "asked"
        elif same:
            right += 1
            mark = "right"
        else:
            wrong += 1
            mark = "WRONG"
        print(f"{mark:5}  {text!r} -> {heard.text!r} ({heard.confidence:.2f})", flush=True)
    n = right + asked + wrong
    print(f"{voice.name}: {right}/{n} right and acted on ({100 * right / n:.1f} %), {asked} asked, "
          f"{wrong} acted on wrongly, median decode {statistics.median(ms):.0f} ms")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RobotAssistantError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(e.exit_code)
