"""The spoken conversation in the grammar: questions, first contact, undo / corrections, compounds,
word teaching; taught words enter the grammar and forgotten ones leave it. The samples are
checked against the typed readers too, so the grammar and the dialog agree on them."""
from __future__ import annotations

import pytest

from assistant.language.intents import parse_intent
from assistant.language.lexicon import load_lexicon
from assistant.language.questions import parse_question
from assistant.language.user_words import TaughtLabel, UserWords
from assistant.speech.grammar import command_grammar
from assistant.speech.grammar_conversation import factor
from assistant.speech.jsgf import JsgfGrammar

# One sample per question form of the lexicon's ``questions`` section (the form it must read as).
QUESTIONS = {
    "holding": "what are you holding", "holding_check": "are you holding the red block",
    "see": "what can you see", "count": "how many red blocks are there",
    "contents": "what is in the brown box", "exists_in": "is there anything in the box",
    "exists": "is there a green cup", "on_top": "what is on top of the blue block",
    "under": "what is under the red block", "which_container": "which box is the apple in",
    "relation": "what is to the left of the bowl", "attribute": "what colour is the cup",
    "compare": "is the red block bigger than the blue one", "check": "is the cup to the left of the box",
    "where": "where is the cup", "abilities": "what can you do with the red block",
    "between": "what is between the cup and the box", "same": "is the cup the same colour as the bowl",
}
# One or more samples per conversation act (``conversation`` section).
INTENTS = {
    "greet": ["hello", "hi robot", "good morning"], "thanks": ["thanks", "thank you very much"],
    "help": ["help", "what can i say"], "abilities": ["what can you do", "what do you know"],
    "history": ["what did you do", "what happened"],
    "undo": ["undo", "undo that", "undo the last two moves", "undo everything"],
    "put_back": ["put it back"], "again": ["do it again", "again with the blue block"],
    "other": ["no the other one", "no the left one", "i meant the green block"],
}
COMPOUNDS = ["pick up the red block and put it on the green block", "pick up the cup then put it in the box",
             "pick up the apple and then put it down", "put the red block and the blue block in the box"]
# Teaching forms (``teach_words``) with taught words: the name widget, the colour amber, ruby = red,
# the property wobbly.
TEACHING = ["this is a widget", "the block on the left is called a widget", "call this colour amber",
            "ruby means red", "what is a widget", "what does ruby mean", "forget the word widget",
            "forget ruby", "is this also a widget", "is the cup on the left a widget",
            "objects like this are wobbly", "the red block is wobbly", "this one is wobbly too",
            "is the cup wobbly", "what is wobbly", "forget the word wobbly"]
USES = ["pick up the widget", "how many widgets are there", "put the ruby block in the box",
        "is the amber cup bigger than the widget", "where is the widget", "pick up the wobbly block",
        "put the wobbly cup in the box"]


@pytest.fixture(scope="module")
def grammar(config):
    return command_grammar(config)


def taught() -> UserWords:
    words = UserWords(None)
    words.labels["widget"] = TaughtLabel("widget", "name", [{"name": {"block": 0.9}, "color": {"red": 0.9}}])
    words.labels["amber"] = TaughtLabel("amber", "color", [{"color": {"orange": 0.8}}])
    words.synonyms["ruby"] = ("color", "red")
    words.labels["wobbly"] = TaughtLabel("wobbly", "property", [{"color": {"red": 0.9}}])
    return words


def test_every_question_form_is_in_the_grammar(config, grammar):
    assert set(QUESTIONS) == set(load_lexicon(config).table("questions"))     # a new form needs a sample here
    for form, text in QUESTIONS.items():
        q = parse_question(text, config=config)
        assert q is not None and q.form == form, (text, q and q.form)
        assert grammar.accepts(text), text
        assert grammar.accepts(f"could you tell me {text}"), text      # a question prefix


def test_every_conversation_act_is_in_the_grammar(config, grammar):
    assert set(INTENTS) == set(load_lexicon(config).table("conversation"))
    for act, texts in INTENTS.items():
        for text in texts:
            intent = parse_intent(text, config=config)
            assert intent is not None and intent.act == act, (text, intent and intent.act)
            assert grammar.accepts(text), text
    assert grammar.accepts("robot undo the last three moves")


def test_compound_commands_are_in_the_grammar(grammar):
    for text in COMPOUNDS:
        assert grammar.accepts(text), text
    assert not grammar.accepts("pick up the red block and and put it down")


def test_teaching_forms_need_a_taught_word(config, grammar):
    assert not any(grammar.accepts(t) for t in TEACHING)        # no taught words: nothing to say them with
    with_words = command_grammar(config, words=taught())
    assert with_words.taught == ("amber", "ruby", "widget", "wobbly")
    for text in TEACHING + USES:
        assert with_words.accepts(text), text
    assert {"widget", "widgets", "amber", "ruby", "wobbly"} <= with_words.words
    assert not {"widget", "amber", "ruby", "wobbly"} & grammar.words      # core vocabulary: not in the lexicon's


def test_a_forgotten_word_leaves_the_grammar(config):
    words = taught()
    assert command_grammar(config, words=words).accepts("pick up the widget")
    words.forget("widget")
    g = command_grammar(config, words=words)
    assert "widget" not in g.words and "widgets" not in g.words
    assert not g.accepts("pick up the widget") and not g.accepts("forget the word widget")
    assert g.accepts("put the ruby block in the box")


def test_out_of_grammar_sentences_stay_out(grammar):
    for text in ["please open the window for me", "play some music", "what is the weather like",
                 "is the red block", "undo the the block"]:
        assert not grammar.accepts(text), text


def test_wordings_sharing_a_tail_share_one_description():
    seqs = [("what", "is", "in", "<about>"), ("what", "is", "inside", "<about>"),
            ("is", "<about>", "empty"), ("is", "<about>", "full"), ("help",),
            ("is", "<about>", "bigger", "than", "<about>")]
    alts = factor(seqs)
    text = " | ".join(t for t, _ in alts)
    # in / inside share one copy; "is" + empty / full / bigger than share one, and the comparison has its second
    assert text.count("<about>") == 3
    assert sum(n for _, n in alts) == len(seqs)
    g = JsgfGrammar.parse(f"public <s> = {' | '.join(f'/{n}/ {t}' for t, n in alts)};\n<about> = it | the cup;")
    for s in seqs:
        for about in ("it", "the cup"):
            assert g.accepts(" ".join(about if w == "<about>" else w for w in s))
    assert not g.accepts("what is in the cup empty") and not g.accepts("is it bigger than")
