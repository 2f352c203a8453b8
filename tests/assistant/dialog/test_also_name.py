""""Is the green block also a keystone?" on hand-built percepts: when it is asked, yes, no, neither."""
from __future__ import annotations

from assistant.dialog.also_name import ASK_BELOW, unsure
from assistant.language.user_words import TaughtLabel
from test_manager import obj
from test_teach_properties import can, session

FLOOR = 0.1     # grounding.min_cue_probability in config.yaml (checked below)


def test_the_band_lies_between_groundings_floor_and_the_yes_of_a_check(config):
    assert config.grounding.min_cue_probability == FLOOR and ASK_BELOW == 0.5
    keystone = TaughtLabel("keystone", "name", [obj(0, 0, 0.7, "red").labels])
    same = keystone.likelihood(obj(1, 0, 0.7, "red").labels)
    other_colour = keystone.likelihood(obj(2, 0, 0.7, "green").labels)
    other_kind = keystone.likelihood(can(3, 0, 0.7, "red").labels)
    assert not unsure(same, FLOOR) and same >= ASK_BELOW          # acted on
    assert unsure(other_colour, FLOOR)                              # asked about
    assert not unsure(other_kind, FLOOR) and other_kind < FLOOR     # refused by grounding


def taught_then_gone(config):
    dm, body, desk = session(config)
    dm.handle("the red block is called a keystone")
    body.objects = [o for o in body.objects if o.id != "o0"]       # a scene without red blocks
    return dm, body, desk


def test_no_records_nothing_and_moves_nothing(config):
    dm, body, desk = taught_then_gone(config)
    assert dm.handle("pick up the keystone").reply == "Is the green block also a keystone?"
    out = dm.handle("no")
    assert "is not a keystone" in out.reply and "leave it where it is" in out.reply
    assert body.calls == [] and len(desk.words.labels["keystone"].exemplars) == 1
    assert dm.handle("pick up the keystone").reply == "Is the green block also a keystone?"   # asked again


def test_yes_adds_the_exemplar_and_does_the_command(config):
    dm, body, desk = taught_then_gone(config)
    dm.handle("pick up the keystone")
    out = dm.handle("yes")
    assert body.calls == [("pick", "o1")] and "2 examples" in out.reply and "picked up the keystone" in out.reply
    assert len(desk.words.labels["keystone"].exemplars) == 2
    dm.handle("put it down")
    body.calls.clear()
    assert dm.handle("pick up the keystone").reply == "OK, I picked up the keystone."          # no question now
    assert body.calls == [("pick", "o1")]


def test_another_turn_drops_the_question(config):
    dm, body, _ = taught_then_gone(config)
    dm.handle("pick up the keystone")
    assert "white box" in dm.handle("what is on the white box?").reply
    assert dm.handle("yes").reply == "OK." and body.calls == []


def test_a_good_fit_is_acted_on_without_asking(config):
    dm, body, _ = session(config)
    dm.handle("the red block is called a keystone")
    assert dm.handle("pick up the keystone").reply.startswith("OK, I picked up")
    assert body.calls == [("pick", "o0")]
