"""The verb registry and the destination registry, every entry walked."""
from __future__ import annotations

import pytest

from skills import DESTINATIONS, SKILLS, VERBS, InContainer, OnGround, OnObject, PickUp, PutDown, skill_for
from skills.base import Skill
from skill_helpers import perceived_box


def test_every_verb_names_a_registered_skill():
    assert set(SKILLS) == {"pick up", "put down"}
    for verb, name in VERBS.items():
        assert skill_for(verb) is SKILLS[name] and issubclass(SKILLS[name], Skill)
    for verb in ("pick up", "grab", "take", "lift"):
        assert skill_for(verb) is PickUp
    for verb in ("put down", "place", "drop", "Put  Down"):
        assert skill_for(verb) is PutDown
    with pytest.raises(KeyError, match="juggle"):
        skill_for("juggle")


class _Cfg:
    class skills:
        place_gap = 0.03
        spot_search_radius = 0.25


class _Ctx:
    config = _Cfg


def test_every_destination_kind_yields_a_spot():
    block = perceived_box(0, (0.0, 0.7), (0.05, 0.05, 0.05), color="green")
    box = perceived_box(1, (0.15, 0.75), (0.20, 0.16, 0.08), name="box", color="brown", open_top=True)
    examples = {OnObject: OnObject(block), InContainer: InContainer(box),
                OnGround: OnGround(landmark=block, relation="in_front_of", others=[block, box])}
    assert set(examples) == set(DESTINATIONS)
    for kind, dest in examples.items():
        spots = DESTINATIONS[kind](dest, 0.035, _Ctx)
        assert spots, kind
    assert DESTINATIONS[OnObject](examples[OnObject], 0.035, _Ctx)[0].bottom == pytest.approx(0.05)
    ground = DESTINATIONS[OnGround](examples[OnGround], 0.035, _Ctx)[0]
    assert ground.xy[1] < 0.7 - 0.05 and abs(ground.xy[0]) < 0.01 and ground.bottom == pytest.approx(0.0)
    assert ground.phrase == "in front of the green block"
