"""The spoken-command grammar, generated from the lexicon and its verb list.

One JSGF text is generated from ``assistant/language/lexicon.yaml`` (through ``load_lexicon``):
verbs (pick / put / move), task words, referring expressions (determiners, quantifiers, colors,
shapes, materials, group words before the head, group phrases after it, names and their plurals,
nameless heads, binary relations with a landmark, relative clauses two levels deep),
destinations (on / in / to X, the ground in front of X, to the left of X), task commands
("sort the blocks by color"), compound commands ("pick up X and put it on Y", "put X and Y in
the box"), the teaching phrases and the control words (cancel, yes, no); and the conversation
(grammar_conversation.py): questions, first contact, history / undo / corrections and the
word-teaching phrases. Words a user taught (the user lexicon, ``UserWords``) are in it with the
lexicon's own: names and colours as entries, synonyms beside their label's words, in either
vocabulary. pocketsphinx decodes with it directly; ``CommandGrammar.accepts`` and the Vosk word
list use the same text through ``assistant.speech.jsgf``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from assistant.dialog.teach_words import PREFIXES as TEACH_PREFIXES
from assistant.language.intents import PREFIXES as INTENT_PREFIXES
from assistant.language.lexicon import Lexicon, extended_lexicon, load_lexicon, plural
from assistant.language.parser import SEQUENCE_JOINS
from assistant.language.user_words import UserWords
from assistant.speech.grammar_conversation import conversation_rules
from assistant.speech.jsgf import JsgfGrammar
from robot.config import Config

_WORD = re.compile(r"^[a-z][a-z']*$")


def _alt(phrases: set[str] | list[str] | tuple[str, ...], zipf: bool = False) -> str:
    """A JSGF alternation of phrases: sorted, or (``zipf``) in lexicon order weighted 1/rank²,
    since the lexicon lists the usual wording first ("the" before "this")."""
    clean = [" ".join(p.lower().split()) for p in phrases if p and p.strip()]
    if not clean:
        raise ValueError("empty alternation")
    if not zipf:
        return " | ".join(sorted(set(clean)))
    return _weighted([(p, 1.0 / (i + 1) ** 2) for i, p in enumerate(dict.fromkeys(clean))])


def _weighted(pairs: list[tuple[str, float]]) -> str:
    """A JSGF alternation with explicit weights (first occurrence of a phrase wins)."""
    seen: dict[str, float] = {}
    for phrase, weight in pairs:
        seen.setdefault(" ".join(phrase.lower().split()), weight)
    return " | ".join(f"/{w:.3g}/ {p}" for p, w in seen.items())


def _words_ok(phrase: str) -> bool:
    return all(_WORD.match(w) for w in phrase.split())


@dataclass(frozen=True)
class CommandGrammar:
    """The generated grammar: JSGF text for the decoder, its word set and an acceptance test."""

    jsgf: str
    words: frozenset[str]
    task_words: tuple[str, ...]
    taught: tuple[str, ...] = ()         # the user's taught words in it (sorted)
    parsed: JsgfGrammar = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "parsed", JsgfGrammar.parse(self.jsgf))

    def accepts(self, text: str) -> bool:
        """Is the text (any case, any spacing) a sentence of the command grammar?"""
        return self.parsed.accepts(text)

    def word_list(self) -> list[str]:
        """Sorted grammar words (the Vosk grammar-restricted vocabulary)."""
        return sorted(self.words)


def _task_phrases(lex: Lexicon, section: str) -> list[str]:
    """A phrase section with its {task} slot (kept by the lexicon's expansion) as the <task> rule."""
    return [p.replace("{task}", "<task>") for p in lex.list(section)]


# Words kept per lexicon entry / list in the "core" vocabulary (the lexicon lists the usual
# wording first); "full" keeps every synonym.
CORE_TAKE = {"verbs": 5, "task": 99, "det": 2, "quant": 1, "color": 1, "shape": 1, "material": 2,
             "group_word": 3, "group_phrase": 1, "name": 1, "nameless": 3, "binary": 2, "relative": 1,
             "anaphor": 1, "dest_prep": 3, "ground": 3, "criterion": 1, "filler": 2, "cancel": 6,
             "affirm": 1, "deny": 1, "teach_end": 1, "query": 3, "join": 3}


# Odds of each optional part when sampling sentences for the language model, keyed by the
# optional's last symbol (see JsgfGrammar.sample): people say "the" nearly always, "all" rarely.
SAMPLING_ODDS = {"quant": 0.08, "det": 0.92, "premod": 0.7, "group_phrase": 0.12, "relative": 0.4,
                 "ref0": 0.3, "ref1": 0.2, "down": 0.35, "dest": 0.5, "criterion": 0.15, "the": 0.5,
                 "dest_prep": 0.7, "and": 0.3, "question_prefix": 0.1, "intent_prefix": 0.1,
                 "teach_word_prefix": 0.1}


def _rules(lex: Lexicon, task_words: tuple[str, ...], vocabulary: str = "full",
           taught: tuple[str, ...] = ()) -> dict[str, str]:
    """Rule name -> JSGF expansion, every terminal taken from the lexicon (or the task words);
    ``taught``: the user's words in ``lex`` (kept in the core vocabulary too)."""
    keep = set(taught)

    def take(slot: str, items) -> list[str]:
        items = list(dict.fromkeys(items))
        if vocabulary != "core":
            return items
        return items[: CORE_TAKE[slot]] + [i for i in items[CORE_TAKE[slot]:] if i in keep]

    def per_entry(kind: str, slot: str, attr: str = "words") -> list[str]:
        out: list[str] = []
        for e in lex.entries[kind].values():
            heads = [] if kind == "binary" or attr == "phrases" else [e.canonical]
            out += take(slot, heads + list(getattr(e, attr)))
        return out

    def per_key(section: str, slot: str) -> list[str]:
        return [p for v in lex.table(section).values() for p in take(slot, v)]

    def per_key_zipf(section: str, slot: str) -> str:
        """Weighted 1/rank² inside each key of a table section (on: on top of, on, onto; in: ...)."""
        return _weighted([(p, 1.0 / (i + 1) ** 2) for v in lex.table(section).values()
                          for i, p in enumerate(take(slot, v))])

    names = per_entry("name", "name")
    names += [plural(n) for n in names if " " not in n]
    if vocabulary == "full":
        names += list(lex.phrases("name"))
    nameless = take("nameless", lex.list("nameless"))
    verbs = lex.table("verbs")
    r: dict[str, str] = {}
    r["filler"] = _alt(take("filler", lex.list("fillers")), zipf=True)
    r["pick_verb"] = _alt(take("verbs", verbs["pick"]), zipf=True)
    r["put_verb"] = _alt(take("verbs", verbs["put"]), zipf=True)
    r["move_verb"] = _alt(take("verbs", verbs["move"]), zipf=True)
    r["task"] = _alt(task_words)
    r["det"] = _alt(take("det", lex.list("determiners")), zipf=True)
    r["quant"] = per_key_zipf("quantifiers", "quant")
    r["color"] = _alt(per_entry("color", "color"))
    r["shape"] = _alt(per_entry("shape", "shape"))
    r["material"] = _alt(per_entry("material", "material"))
    r["group_word"] = _alt(per_entry("group", "group_word"))
    r["group_phrase"] = _alt(per_entry("group", "group_phrase", "phrases"))
    r["name"] = _alt(names)
    r["nameless"] = _alt(nameless + [plural(w) for w in nameless if " " not in w])
    r["binary"] = _alt(per_entry("binary", "binary"))
    r["relative"] = _alt(take("relative", lex.list("relative")), zipf=True)
    r["anaphor"] = per_key_zipf("anaphora", "anaphor")
    r["dest_prep"] = per_key_zipf("destination", "dest_prep")
    r["ground"] = _alt(take("ground", lex.list("ground")), zipf=True)
    r["criterion"] = _alt(per_key("criterion", "criterion"))
    r["cancel"] = _alt(take("cancel", lex.list("cancel")))
    r["affirm"] = _alt(take("affirm", lex.list("affirm")))
    r["deny"] = _alt(take("deny", lex.list("deny")))
    r["teach_end"] = _alt(take("teach_end", _task_phrases(lex, "teach_end")))
    r["query"] = _alt(take("query", _task_phrases(lex, "query")))
    # Referring expressions: attributes and group words before the head, a group phrase after
    # it, a binary relation to a landmark (itself possibly related to one more landmark).
    r["premod"] = "<color> | <shape> | <material> | <group_word>"
    taught_props = [p for k, ps in lex.table("properties").items() if k in keep for p in ps]
    if taught_props:                     # a taught property word ("the wobbly block"); "flat" stays out
        r["property"] = _alt(taught_props)
        r["premod"] += " | <property>"
    r["head"] = "<name> | <nameless>"
    r["ref0"] = "[<quant>] [<det>] [<premod> ([and] <premod>)*] <head> [[<relative>] <group_phrase>]"
    r["ref1"] = "<ref0> [[<relative>] <binary> <ref0>]"
    r["ref2"] = "<ref0> [[<relative>] <binary> <ref1>]"
    r["target"] = "/4/ <ref2> | /1/ <anaphor>"
    r["dest"] = ("/3/ <dest_prep> (<ref1> | <anaphor>) | /1/ [<dest_prep>] [the] <ground> [[<relative>] <binary> <ref1>]"
                 " | /1/ [<relative>] <binary> <ref1>")
    # One shared verb slot: every JSGF rule reference becomes its own copy in pocketsphinx's FSG,
    # so pick / put / move / task commands share one <target> and one <dest> (the parser, not the
    # grammar, rejects "pick up X on Y"); a bare target is a clarification answer.
    r["verb"] = "/3/ <pick_verb> | /3/ <put_verb> | /2/ <move_verb> | /1/ <task>"
    r["command"] = ("/20/ <verb> <target> [up | down] [<dest>] [by [their | its | the] <criterion>]"
                    " | /1/ <task> [by [their | its | the] <criterion>]")
    # Compound commands (assistant/dialog/compound.py): two steps joined before the second verb,
    # or one verb shared by two objects ("put the red block and the blue block in the box").
    r["join"] = _alt(take("join", list(SEQUENCE_JOINS)), zipf=True)
    r["compound"] = "/3/ <command> <join> <command> | /1/ <verb> <target> and <target> [up | down] [<dest>]"
    r.update(conversation_rules(lex, taught, INTENT_PREFIXES, TEACH_PREFIXES))
    r["utterance"] = ("/30/ <command> | /2/ <filler> <command> | /1/ <command> <filler> | /1/ <teach_end>"
                      " | /1/ <query> | /1/ <cancel> | /1/ <affirm> | /1/ <deny> | /3/ <target>"
                      " | /2/ <compound> | /8/ <talk>")
    return r


def build_jsgf(lex: Lexicon, task_words: tuple[str, ...], vocabulary: str = "full",
               taught: tuple[str, ...] = ()) -> str:
    """The JSGF text of the command grammar (``vocabulary``: core or full; ``taught``: user words in ``lex``)."""
    rules = _rules(lex, task_words, vocabulary, taught)
    lines = ["#JSGF V1.0;", "grammar commands;", f"public <utterance> = {rules.pop('utterance')};"]
    for name, body in rules.items():
        lines.append(f"<{name}> = {body};")
    return "\n".join(lines) + "\n"


def _generate(lex: Lexicon, task_words: tuple[str, ...], vocabulary: str, taught: tuple[str, ...] = ()) -> CommandGrammar:
    text = build_jsgf(lex, task_words, vocabulary, taught)
    words = frozenset(JsgfGrammar.parse(text).words())
    bad = sorted(w for w in words if not _words_ok(w))
    if bad:
        from assistant.speech.errors import SpeechError  # noqa: PLC0415

        raise SpeechError(f"{lex.source}: words {bad[:5]} cannot be spoken (letters and ' only); fix the lexicon")
    return CommandGrammar(text, words, task_words, taught)


def taught_words(words: UserWords | None) -> tuple[str, ...]:
    """The user's taught words that can be spoken (letters and ' only), sorted; a word taught
    with other characters stays typed-only."""
    if words is None:
        return ()
    return tuple(sorted(w for w in (*words.labels, *words.synonyms) if _WORD.match(w)))


def command_grammar(config: Config, extra_tasks: tuple[str, ...] = (), vocabulary: str | None = None,
                    words: UserWords | None = None) -> CommandGrammar:
    """The command grammar: lexicon words (``speech.vocabulary``) + ``speech.task_words`` +
    ``extra_tasks``, and the words taught in ``words`` (a user lexicon) with the lexicon's own."""
    vocabulary = vocabulary or config.speech.vocabulary
    base = load_lexicon(config)
    tasks = tuple(sorted({" ".join(t.lower().split()) for t in (*config.speech.task_words, *extra_tasks)}))
    signature = () if words is None else (
        tuple(sorted((w, t.kind) for w, t in words.labels.items())), tuple(sorted(words.synonyms.items())))
    key = (base.source, id(base), signature, tasks, vocabulary)
    if key not in _GRAMMARS:
        lex = base if words is None else extended_lexicon(config, words)
        _GRAMMARS[key] = _generate(lex, tasks, vocabulary, taught_words(words))
    return _GRAMMARS[key]


# Generated grammars per (lexicon file, lexicon object, taught words, task words, vocabulary): a pure cache.
_GRAMMARS: dict[tuple, CommandGrammar] = {}
