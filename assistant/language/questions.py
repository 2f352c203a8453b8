"""Questions about the world: "what is in the brown box?" -> Question(form="contents", y=<the brown box>).

The forms and their wordings are the lexicon's ``questions`` section (one registry: adding a
wording is one line there). A wording is a sequence of literal words and slots: ``<x>`` and
``<y>`` are descriptions parsed by the command grammar (so "the red block on the left" works
wherever a description does), ``<rel>`` a relation word (``question_relations``), ``<cmp>`` a
comparative (``question_comparatives``). Every match of every wording is tried, most literal
words first, and the first whose descriptions all parse wins; a sentence no wording reads is
not a question (``parse_question`` returns None) and goes on to the command grammar. A slot
that names a stack as a whole ("the tower of three", "towers": stack_phrase.py) is read as
that too (``Question.stacks``); the answerers then ask about the stack, not its members. A
leading or trailing "from my side" turns the relation and a left/right comparative to the
speaker's, who faces the robot ("what is behind the tape from my side" = in front of it).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, field
from assistant.language.command import Reference
from assistant.language.lexicon import Lexicon
from assistant.language.tokens import normalise
from assistant.language.spelling import Speller
from assistant.language.stack_phrase import StackPhrase, read_stack_phrase
from assistant.language.wordings import FREE_SLOTS, DescriptionSlots, Wording, bindings, compile_wordings, strip_prefixes

CONSTRAINED = {"<rel>": "question_relations", "<cmp>": "question_comparatives", "<attr>": "question_attributes"}
QUESTION_ENDS = ("please", "robot", "right now", "now", "at the moment", "currently", "then", "thanks")
MIRRORED = {"left": "right", "right": "left", "in_front_of": "behind", "behind": "in_front_of",
            "leftward": "rightward", "rightward": "leftward"}
QUESTION_STARTS = {"what", "which", "where", "who", "how", "is", "are", "does", "do", "did", "can", "could",
                   "whats", "wheres", "has", "have", "will", "would", "am", "tell", "describe", "list", "count"}


@dataclass
class Question:
    """One parsed question: its form (a ``questions`` key) and the descriptions it is about."""

    form: str
    text: str
    x: Reference | None = None          # the object asked about
    y: Reference | None = None          # the landmark or container
    relation: str | None = None         # a question_relations key ("left", "in", ...)
    comparative: str | None = None      # a question_comparatives key ("bigger", "closer_speaker")
    attribute: str | None = None        # a question_attributes key ("color"): "the same colour as"
    wording: str = ""                   # the lexicon wording that matched
    stacks: dict[str, StackPhrase] = field(default_factory=dict)   # "x" / "y" naming a stack as a whole
    corrections: list = field(default_factory=list)

    @property
    def words(self) -> set[str]:
        """The wording's literal words (e.g. to tell "is the box empty" from "is the box full")."""
        return {w for w in self.wording.split() if not w.startswith("<")}


class QuestionReader:
    """The compiled question wordings of one lexicon, and the command parser for their slots."""

    def __init__(self, lexicon: Lexicon, parser) -> None:
        self.parser = parser
        self.lexicon = lexicon
        self.tables = {slot: {p: k for k, ps in lexicon.table(sec).items() for p in ps}
                       for slot, sec in CONSTRAINED.items()}
        self.prefixes = lexicon.list("question_prefixes")
        self.speaker_frame, self.robot_frame = lexicon.list("speaker_frame"), lexicon.list("robot_frame")
        self.wordings = compile_wordings(lexicon.table("questions"), set(CONSTRAINED))
        self.speller = question_speller(parser.speller, self.wordings, self.tables)

    def _viewpoint(self, words: list[str]) -> tuple[list[str], bool]:
        """The words without a leading or trailing "from my side" / "from where you are", and
        whether the directions are the speaker's."""
        for frame, speaker in ((self.speaker_frame, True), (self.robot_frame, False)):
            for phrase in sorted(frame, key=len, reverse=True):
                p = phrase.split()
                if len(words) > len(p) and words[-len(p):] == p:
                    return words[:-len(p)], speaker
                if len(words) > len(p) and words[:len(p)] == p:
                    return words[len(p):], speaker
        return words, False

    def _splits_relation(self, parts: tuple[str, ...], binding: dict[str, str]) -> bool:
        return _relation_split(parts, binding, self.tables["<rel>"])

    def read(self, text: str) -> Question | None:
        """The question ``text`` asks, or None if it is not one of the question wordings."""
        words, fixes = self.speller.correct(normalise(text).split())
        words = strip_prefixes(words, self.prefixes, QUESTION_ENDS)
        words, speaker = self._viewpoint(words)
        if not words:
            return None
        slots = DescriptionSlots(self.parser)
        for w in self.wordings:
            for binding in bindings(w.parts, words, self.tables):
                if self._splits_relation(w.parts, binding):
                    continue
                refs = {s: slots.reference(binding[s]) for s in FREE_SLOTS if s in binding}
                stacks = {s.strip("<>"): st for s in refs
                          if (st := read_stack_phrase(binding[s], self.lexicon)) is not None}
                if any(r is None and s.strip("<>") not in stacks for s, r in refs.items()):
                    continue
                relation = self.tables["<rel>"].get(binding.get("<rel>", ""))
                comparative = self.tables["<cmp>"].get(binding.get("<cmp>", ""))
                if speaker:                      # the speaker faces the robot: left and right, front and back swap
                    relation, comparative = MIRRORED.get(relation, relation), MIRRORED.get(comparative, comparative)
                return Question(w.key, text, x=refs.get("<x>"), y=refs.get("<y>"), stacks=stacks,
                                relation=relation, comparative=comparative,
                                attribute=self.tables["<attr>"].get(binding.get("<attr>", "")),
                                wording=w.text, corrections=fixes)
        return None


def _relation_split(parts: tuple[str, ...], binding: dict[str, str], relations: dict[str, str]) -> bool:
    """True when a description slot starts with the rest of a relation phrase begun by the word
    before it ("what is in | front of the can", "what is on | the left of the cup"): the speaker
    said the relation, so a wording reading it as "in <y>" misreads the sentence."""
    for k, part in enumerate(parts[1:], 1):
        if part not in binding or parts[k - 1].startswith("<"):
            continue
        words = binding[part].split()
        if any(" ".join([parts[k - 1]] + words[:n]) in relations for n in range(1, min(4, len(words)))):
            return True
    return False


def question_speller(speller: Speller, wordings: list[Wording], tables: dict[str, dict[str, str]]) -> Speller:
    """The parser's speller, with the question wordings' own words preferred too: in a question
    "colr" is "color" (a word questions are made of), not "col" (a word of descriptions) that is
    as near."""
    words = {w for wd in wordings for w in wd.parts if not w.startswith("<")}
    words |= {w for table in tables.values() for phrase in table for w in phrase.split()}
    return Speller(speller.vocab, preferred=speller.preferred | words)


def looks_like_question(text: str) -> bool:
    """A question mark, or a first word that starts a question ("what", "is", "can", ...)."""
    t = text.strip()
    if t.endswith("?"):
        return True
    words = normalise(t).split()
    return bool(words) and words[0] in QUESTION_STARTS


@functools.lru_cache(maxsize=8)
def _reader(lexicon: Lexicon, model: str) -> QuestionReader:
    from assistant.language.parser import _parser

    return QuestionReader(lexicon, _parser(lexicon, model))


def parse_question(text: str, lexicon: Lexicon | None = None, config=None) -> Question | None:
    """The question ``text`` asks (see module docstring), or None when it is not a question."""
    from assistant.language.lexicon import load_lexicon
    from assistant.language.parser import _default_config

    config = config or _default_config()
    lexicon = lexicon or load_lexicon(config)
    return _reader(lexicon, config.language.spacy_model).read(text)
