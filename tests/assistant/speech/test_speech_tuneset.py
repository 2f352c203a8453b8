"""The tuning set is seeded, parses and shares no sentence with the test set."""
from __future__ import annotations

from assistant.speech.evaluate import frame, load_commands
from assistant.speech.grammar import command_grammar
from assistant.speech.tuneset import TUNING, sample_sentences


def test_tuning_file_is_disjoint_from_the_test_set_and_in_grammar(config):
    tuning, test = load_commands(TUNING), load_commands()
    assert len(tuning.commands) >= 100 and len(tuning.out_of_grammar) >= 5
    assert not set(tuning.commands) & set(test.commands)
    assert not set(tuning.out_of_grammar) & set(test.out_of_grammar)
    grammar = command_grammar(config)
    assert all(grammar.accepts(t) for t in tuning.commands)
    assert not any(grammar.accepts(t) for t in tuning.out_of_grammar)


def test_sampling_is_seeded_and_excludes(config):
    grammar = command_grammar(config)
    a = sample_sentences(grammar, lambda t: "x", 20, seed=3)
    assert a == sample_sentences(grammar, lambda t: "x", 20, seed=3) and len(set(a)) == 20
    assert not set(sample_sentences(grammar, lambda t: "x", 20, seed=3, exclude=set(a[:5]))) & set(a[:5])
    assert all(frame(t) is not None for t in load_commands(TUNING).commands[:10])


def test_adaptation_sentences_are_a_third_disjoint_sample(config):
    from assistant.speech.tuneset import adaptation_sentences  # noqa: PLC0415

    sentences = adaptation_sentences(config, 30)
    assert len(sentences) == 30 and sentences == adaptation_sentences(config, 30)
    held = load_commands(TUNING), load_commands()
    assert not set(sentences) & {t for c in held for t in (*c.commands, *c.out_of_grammar)}
    assert all(frame(t) is not None for t in sentences)
