"""Dialog-manager logic on hand-built percepts (real parser and grounding, a recording body).

The body here only records which skill was asked for on which perceived object; the skills
themselves are exercised through pybullet in tests/skills and tests/dialogs.
"""
from __future__ import annotations

import numpy as np
import pytest

from assistant.dialog.manager import ActResult, DialogManager, Place
from assistant.language.lexicon import load_lexicon
from perception.records import PerceivedObject, Percept


def obj(seg, x, y, color, name="block", h=0.05):
    labels = {"name": {name: 0.95, "box" if name != "box" else "block": 0.05},
              "color": {color: 0.95, "gray": 0.05}, "shape": {"cuboid": 0.9, "triangular": 0.1},
              "material": {"wood": 0.9, "plastic": 0.1}}
    return PerceivedObject(segment=seg, centroid=np.array([x, y, h / 2]), height=h, width=0.05,
                           volume=0.05 * 0.05 * h, points=np.zeros((0, 3)), colors=np.zeros((0, 3), np.uint8),
                           labels=labels, id=f"o{seg}")


class RecordingBody:
    def __init__(self, objects):
        self.objects = objects
        self.held = None
        self.calls: list[tuple] = []

    def perceive(self) -> Percept:
        return Percept([o for o in self.objects if o is not self.held])

    def pick(self, o, percept, label=None):
        self.calls.append(("pick", o.id))
        self.held = next(x for x in self.objects if x.id == o.id)
        return ActResult(True, "")

    def check_move(self, o, place, percept, label=None):
        return ActResult(True, "")

    def put_back(self, percept=None):
        self.calls.append(("put back",))
        self.held = None
        return ActResult(True, "")

    def put(self, place: Place, percept):
        self.calls.append(("put", place.relation, place.landmark.id if place.landmark else None, place.spatial))
        self.held.centroid = (place.landmark.centroid if place.landmark is not None else np.array([0.0, 0.55, 0.0])) \
            + np.array([0.0, -0.08 if place.spatial == "in_front_of" else 0.0, 0.05])
        if place.relation == "on":              # perception reports height above the floor
            self.held.height = place.landmark.height + 0.05
        placed, self.held = self.held, None
        return ActResult(True, "", placed.centroid.copy())


@pytest.fixture(scope="module")
def lexicon(config):
    return load_lexicon(config)


def manager(config, lexicon, objects):
    body = RecordingBody(objects)
    return DialogManager(config, body, lexicon), body


def scene():
    return [obj(0, -0.2, 0.7, "red"), obj(1, 0.2, 0.7, "red"), obj(2, 0.0, 0.6, "green"),
            obj(3, 0.0, 0.85, "white", name="box", h=0.07)]


def test_pick_then_put_it_on_a_block(config, lexicon):
    dm, body = manager(config, lexicon, scene())
    out = dm.handle("pick up the green block")
    assert out.grounded == "o2" and out.reply.startswith("OK") and "green block" in out.reply
    out = dm.handle("put it on the red block on the left")
    assert body.calls == [("pick", "o2"), ("put", "on", "o0", None)]
    assert "on the leftmost red block" in out.reply


def test_ambiguous_reference_asks_and_nothing_moves(config, lexicon):
    dm, body = manager(config, lexicon, scene())
    out = dm.handle("pick up the red block")
    assert out.reply.startswith("Which red block") and "left" in out.reply and "right" in out.reply
    assert body.calls == []
    out = dm.handle("the one on the right")
    assert body.calls == [("pick", "o1")] and out.grounded == "o1"


def test_refusals_move_nothing(config, lexicon):
    dm, body = manager(config, lexicon, scene())
    assert "empty" in dm.handle("put it down on the green block").reply
    assert "purple" in dm.handle("pick up the purple block").reply
    assert "glorp" in dm.handle("grab the glorp").reply
    dm.handle("pick up the green block")
    assert "already holding" in dm.handle("take the red block on the left").reply
    assert body.calls == [("pick", "o2")]


def test_move_and_plural(config, lexicon):
    dm, body = manager(config, lexicon, scene())
    dm.handle("put the red blocks in the white box")
    assert sorted(c[1] for c in body.calls if c[0] == "pick") == ["o0", "o1"]
    assert all(c == ("put", "in", "o3", None) for c in body.calls if c[0] == "put")
    body.calls.clear()
    dm.handle("move the green block to the ground in front of the white box")
    assert body.calls == [("pick", "o2"), ("put", "ground", "o3", "in_front_of")]


def test_it_refers_to_the_last_moved_object(config, lexicon):
    dm, body = manager(config, lexicon, scene())
    dm.handle("move the green block onto the red block on the right")
    body.calls.clear()
    out = dm.handle("pick it up")
    assert body.calls == [("pick", "o2")], out.reply


@pytest.mark.parametrize("text, reply", [("grab", "What should I grab?"), ("pick up", "What should I pick up?"),
                                         ("move", "What should I move?")])
def test_a_verb_without_an_object_asks_what(config, lexicon, text, reply):
    dm, body = manager(config, lexicon, scene())
    assert dm.handle(text).reply == reply
    assert body.calls == []


def test_a_named_object_is_never_swapped_for_the_held_one(config, lexicon):
    dm, body = manager(config, lexicon, scene())
    dm.handle("pick up the green block")
    out = dm.handle("put the red block on the right in the white box")
    assert out.reply == ("I'm holding the green block, not the rightmost red block; "
                         "tell me where to put the green block first.")
    assert "holding the green block, not the box" in dm.handle("put the box in the box").reply
    assert body.calls == [("pick", "o2")]
    out = dm.handle("put the green block in the white box")         # it names what is held
    assert body.calls[-1] == ("put", "in", "o3", None) and out.reply.startswith("OK")


def test_a_reload_forgets_what_was_held(config, lexicon):
    dm, body = manager(config, lexicon, scene())
    dm.handle("pick up the green block")
    body.held = None                                                # a new scene: empty hand
    dm.reset()
    assert "not holding anything" in dm.handle("put it on the red block on the left").reply


def test_the_one_red_block_is_not_put_on_itself_by_way_of_a_poor_fit(config, lexicon):
    """One red block and an orange one (a little red): "on the red block" is the red block itself,
    not the orange block as the best of the rest."""
    orange = obj(1, 0.2, 0.7, "orange")
    orange.labels["color"] = {"orange": 0.9, "red": 0.1}
    m, body = manager(config, lexicon, [obj(0, -0.2, 0.7, "red"), orange, obj(2, 0.0, 0.6, "green")])
    reply = m.handle("put the red block on the red block").reply
    assert reply == "I can't put the red block on itself.", reply
    assert body.calls == []
    assert m.handle("put the red block on the orange block").reply.startswith("OK")


def test_a_name_no_object_has_is_said_and_the_closest_not_taken(config, lexicon):
    """A can read as a can (0.85) and a little as a block (0.15) is not "the block"."""
    can = obj(0, -0.2, 0.7, "blue", name="can")
    can.labels["name"] = {"can": 0.85, "block": 0.15}
    m, body = manager(config, lexicon, [can, obj(1, 0.2, 0.7, "white", name="box", h=0.07)])
    reply = m.handle("pick up the block").reply
    assert reply == "I see no block; the closest is the blue can.", reply
    assert body.calls == []
    assert m.handle("pick up the can").reply.startswith("OK")
