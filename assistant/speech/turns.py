"""What a spoken turn means, as one comparable string: the recogniser's frame of a hypothesis.

The dialog reads a turn in this order (assistant/dialog/conversation.py): a word-teaching form,
a conversation act, a question, a compound command, a command. ``turn_frame`` reads it the same
way with the same readers and lexicon and summarises the reading ("question contents
y=box(brown)", "intent undo n=2", "teach forget w=widget", "put target=block(red) ..."), so
readings can be compared (the evaluation: typed against heard; the confidence and the VTLN vote:
hypotheses against each other). None when nothing reads the text.
"""
from __future__ import annotations

from assistant.dialog.compound import OneHand, split_compound
from assistant.dialog.teach_words import NOT_WORDS, PREFIXES as TEACH_PREFIXES
from assistant.language.errors import LanguageError
from assistant.language.intents import parse_intent
from assistant.language.lexicon import Lexicon
from assistant.language.parser import _parser, parse
from assistant.language.questions import parse_question
from assistant.language.tokens import normalise
from assistant.language.wordings import DescriptionSlots, bindings, compile_wordings, strip_prefixes
from robot.config import Config

_KINDS = ("name", "color", "shape", "material")


def _ref(reference) -> str:
    return "-" if reference is None else reference.annotation + ("[pl]" if reference.plural else "")


def _teaching(lex: Lexicon):
    """The compiled teaching wordings and the known words (word -> kind) of one lexicon."""
    if id(lex) not in _TEACHING:
        known = {w: k for k in _KINDS for w in lex.surface.get(k, {})}
        _TEACHING.clear()
        _TEACHING[id(lex)] = (lex, compile_wordings(lex.table("teach_words"), {"<k>"}), known)
    return _TEACHING[id(lex)][1:]


_TEACHING: dict[int, tuple] = {}


# Forms that teach a word (a word the lexicon knows is refused unless the user taught it); the
# others (read back, forget, "is this a ...") are about a taught word only.
TEACHING_FORMS = ("name_held", "name_ref", "synonym", "color_held", "color_ref", "property_held", "property_ref")


def teaching_frame(text: str, lex: Lexicon, config: Config, taught: frozenset[str] = frozenset()) -> str | None:
    """The word-teaching form the text is (assistant/dialog/teach_words.py's wordings), or None;
    ``taught``: the user's taught words."""
    wordings, known = _teaching(lex)
    words = strip_prefixes(normalise(text).split(), TEACH_PREFIXES, ("please", "robot", "thanks"))
    slots = DescriptionSlots(_parser(lex, config.language.spacy_model))
    for w in wordings:
        for b in bindings(w.parts, words, {"<k>": known}):
            word = b.get("<w>")
            if word is not None and (word in NOT_WORDS or not word.isalpha() or len(word) < 2):
                continue
            if word not in taught and (w.key not in TEACHING_FORMS or word in known):
                continue
            ref = slots.reference(b["<x>"]) if "<x>" in b else None
            if "<x>" in b and ref is None:
                continue
            k = b.get("<k>")
            return f"teach {w.key} w={word} k={lex.canonical(known[k], k) if k else '-'} x={_ref(ref)}"
    return None


def turn_frame(text: str, lex: Lexicon, config: Config, taught: frozenset[str] = frozenset()) -> str | None:
    """The summary of the dialog's reading of ``text`` (see the module docstring), None if none;
    ``taught``: the user's taught words (in ``lex`` already)."""
    key = (" ".join(text.lower().split()), id(lex), id(config), frozenset(taught))
    if key not in _FRAMES:
        if len(_FRAMES) > 4096:
            _FRAMES.clear()
        _FRAMES[key] = _frame(key[0], lex, config, key[3])
    return _FRAMES[key]


# Frames per (text, lexicon, config, taught words): an n-best list repeats its sentences.
_FRAMES: dict[tuple, str | None] = {}


def _frame(text: str, lex: Lexicon, config: Config, taught: frozenset[str]) -> str | None:
    if not text:
        return None
    try:
        teaching = teaching_frame(text, lex, config, taught)
        if teaching is not None:
            return teaching
        intent = parse_intent(text, lex, config)
        if intent is not None:
            return f"intent {intent.act} n={intent.count} x={_ref(intent.reference)}"
        q = parse_question(text, lex, config)
        if q is not None:
            return (f"question {q.form} x={_ref(q.x)} y={_ref(q.y)} rel={q.relation} cmp={q.comparative} "
                    f"attr={q.attribute} " + " ".join(sorted(q.words & {"empty", "full", "big", "small"})))
        steps = split_compound(text, lex, config)
        if isinstance(steps, OneHand):
            return f"one hand {steps.first.summary()} ; {steps.second.summary()}"
        if steps:
            return " ; ".join(s.summary() for s in steps)
        command = parse(text, lex, config)
    except LanguageError:
        return None
    return None if command.kind == "unknown" else command.summary()
