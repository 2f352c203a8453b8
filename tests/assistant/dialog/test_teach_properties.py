"""Property words in the dialog on hand-built percepts: teaching, using, asking, refusing, forgetting."""
from __future__ import annotations

from assistant.dialog.manager import DialogManager
from assistant.dialog.teach_words import WordDesk
from assistant.language.user_words import PROPERTY, UserWords
from perception.records import Percept
from test_manager import RecordingBody, obj


class AnnotatingBody(RecordingBody):
    """The recording body, with the taught words recognised on every percept (as Session does)."""

    def __init__(self, objects, desk: WordDesk) -> None:
        super().__init__(objects)
        self.desk = desk

    def perceive(self) -> Percept:
        p = super().perceive()
        self.desk.annotate(p.objects)
        return p


def can(seg, x, y, color):
    o = obj(seg, x, y, color, name="can")
    o.labels["shape"] = {"cylinder": 0.9, "cuboid": 0.1}
    o.labels["material"] = {"metal": 0.9, "plastic": 0.1}
    return o


def session(config, path=None):
    objects = [obj(0, -0.2, 0.7, "red"), obj(1, 0.2, 0.7, "green"), can(2, 0.0, 0.6, "red"),
               obj(3, 0.0, 0.85, "white", name="box", h=0.07), can(4, 0.1, 0.85, "green")]
    desk = WordDesk(UserWords(path))
    body = AnnotatingBody(objects, desk)
    dm = DialogManager(config, body, desk.lexicon_for(config))
    dm.words = desk
    return dm, body, desk


def test_taught_on_a_description_and_a_held_object_then_used(config, tmp_path):
    dm, body, desk = session(config, tmp_path / "words.yaml")
    assert "1 wobbly thing" in dm.handle("the red can is wobbly").reply
    dm.handle("pick up the red block")
    assert "2 wobbly things" in dm.handle("objects like this are wobbly").reply
    dm.handle("put it down")
    body.calls.clear()
    out = dm.handle("pick up the wobbly block")              # red is what the two share
    assert body.calls == [("pick", "o0")] and "wobbly block" in out.reply
    dm.handle("put it down")
    body.calls.clear()
    dm.handle("pick up the block that is wobbly")
    assert body.calls == [("pick", "o0")]
    assert "properties:" in (tmp_path / "words.yaml").read_text()
    assert UserWords.load(tmp_path / "words.yaml").kind_of("wobbly") == PROPERTY


def test_more_examples_and_a_plural_description(config):
    dm, body, desk = session(config)
    out = dm.handle("the green can is also wobbly")          # "also" adds to a word already taught only
    assert out.reply == "I don't know the word 'wobbly'." and desk.words.kind_of("wobbly") is None
    dm.handle("the red can is wobbly")
    assert "2 wobbly things" in dm.handle("the green can is wobbly too").reply
    out = dm.handle("the blocks are wobbly")
    assert "those 2 are wobbly" in out.reply and "4 wobbly things" in out.reply
    assert body.calls == []


def test_asking_whether_it_fits_and_what_it_means(config):
    dm, body, _ = session(config)
    dm.handle("the red can is wobbly")
    dm.handle("the red block is wobbly")
    assert dm.handle("is the green block wobbly?").reply.startswith("No:")
    assert dm.handle("is the red block wobbly?").reply.startswith("Yes:")
    out = dm.handle("what is wobbly?").reply
    assert "property you taught me on 2 objects" in out and "red" in out
    assert "the red block" in out and "the red can" in out and "green" not in out.split("Here")[1]
    assert dm.handle("what does wobbly mean").reply == out
    assert body.calls == []


def test_known_words_are_refused_and_other_turns_untouched(config):
    dm, _, desk = session(config)
    for text, word in (("the white box is big", "big"), ("the red block is flat", "flat"),
                       ("objects like the green can are red", "red"), ("the red block is empty", "empty")):
        assert f"already know '{word}'" in dm.handle(text).reply, text
    dm.handle("the red can is called a gizmo")
    assert "already a taught name word" in dm.handle("the green can is gizmo").reply
    assert dm.handle("that is great").reply == "You're welcome."
    assert dm.handle("is the box empty?").reply.lower().startswith(("yes", "no"))
    assert desk.words.kind_of("great") is None and set(desk.words.labels) == {"gizmo"}


def test_forgetting(config):
    dm, _, desk = session(config)
    assert "nothing to forget" in dm.handle("forget the word wobbly").reply
    dm.handle("the red can is wobbly")
    assert "forgot the word 'wobbly'" in dm.handle("forget the property wobbly").reply
    assert "don't know the word 'wobbly'" in dm.handle("pick up the wobbly block").reply
    assert "wobbly" not in dm.lexicon.table("properties") and "flat" in dm.lexicon.table("properties")


def test_nothing_fits_is_said_with_the_property(config):
    dm, body, _ = session(config)
    dm.handle("the red can is wobbly")
    dm.handle("the green can is wobbly too")                 # cans: no block is wobbly
    assert dm.handle("pick up the wobbly block").reply == "I see no wobbly block."
    assert body.calls == []
