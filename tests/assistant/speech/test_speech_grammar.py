"""The command grammar generated from the lexicon: coverage of the test set, pronunciations."""
from __future__ import annotations

from assistant.dialog.teach_words import PREFIXES as TEACH_PREFIXES
from assistant.language.intents import PREFIXES as INTENT_PREFIXES
from assistant.language.lexicon import load_lexicon, plural
from assistant.speech.evaluate import load_commands
from assistant.speech.grammar import build_jsgf, command_grammar
from assistant.speech.pronounce import Pronouncer


def test_every_test_command_is_in_the_grammar(config):
    g = command_grammar(config)
    commands = load_commands()
    assert len(commands.commands) >= 100
    missing = [c for c in commands.commands if not g.accepts(c)]
    assert missing == []
    assert [c for c in commands.out_of_grammar if g.accepts(c)] == []


def test_grammar_words_come_from_the_lexicon(config):
    lex = load_lexicon(config)
    g = command_grammar(config)
    task_words = {w for t in config.speech.task_words for w in t.split()}
    extra = {"up", "down", "and", "by", "their", "its", "the"} | {plural(w) for w in lex.list("nameless")}
    extra |= {w for p in (*INTENT_PREFIXES, *TEACH_PREFIXES) for w in p.split()}   # the typed readers' prefixes
    assert g.words - lex.vocabulary() - task_words - extra == set()
    # the paper's words are all there
    for w in ["pick", "grab", "leftmost", "rightmost", "foremost", "backmost", "behind", "sort", "cancel"]:
        assert w in g.words, w


def test_full_vocabulary_is_a_superset_of_core(config):
    core = command_grammar(config, vocabulary="core")
    full = command_grammar(config, vocabulary="full")
    assert core.words < full.words
    assert full.accepts("fetch the scarlet beaker that sits to the left of the crimson crate")
    assert not core.accepts("fetch the scarlet beaker")


def test_extra_task_words_enter_the_grammar(config):
    g = command_grammar(config, extra_tasks=("shuffle",))
    assert g.accepts("shuffle the blocks by color")
    assert not command_grammar(config).accepts("shuffle the blocks by color")


def test_every_grammar_word_has_a_pronunciation(config):
    p = Pronouncer()
    core = command_grammar(config, vocabulary="core")
    missing = p.missing(core.words)                 # raises SpeechError naming any unpronounceable word
    assert "leftmost" in missing and missing["leftmost"] == ["L EH F T M OW S T"]
    assert "backmost" in missing
    assert p.guessed == set(), "add these core words to assistant/speech/domain.dict"
    p.missing(command_grammar(config, vocabulary="full").words)   # full: guesses allowed, no failure


def test_jsgf_text_is_deterministic(config):
    lex = load_lexicon(config)
    assert build_jsgf(lex, ("sort",), "core") == build_jsgf(lex, ("sort",), "core")
