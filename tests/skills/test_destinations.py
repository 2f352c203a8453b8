"""The destination registry, every entry walked."""
from __future__ import annotations

import numpy as np
import pytest

from skills import DESTINATIONS, AtSpot, InContainer, OnGround, OnObject
from skill_helpers import perceived_box


class _Cfg:
    class skills:
        place_gap = 0.03
        spot_search_radius = 0.25


class _Ctx:
    config = _Cfg
    puts: list = []


def test_every_destination_kind_yields_a_spot():
    block = perceived_box(0, (0.0, 0.7), (0.05, 0.05, 0.05), color="green")
    box = perceived_box(1, (0.15, 0.75), (0.20, 0.16, 0.08), name="box", color="brown", open_top=True)
    examples = {OnObject: OnObject(block), InContainer: InContainer(box),
                OnGround: OnGround(landmark=block, relation="in_front_of", others=[block, box]),
                AtSpot: AtSpot(np.array([0.1, 0.6, 0.0]))}
    assert set(examples) == set(DESTINATIONS)
    for kind, dest in examples.items():
        spots = DESTINATIONS[kind](dest, 0.035, _Ctx)
        assert spots, kind
    assert DESTINATIONS[OnObject](examples[OnObject], 0.035, _Ctx)[0].bottom == pytest.approx(0.05)
    ground = DESTINATIONS[OnGround](examples[OnGround], 0.035, _Ctx)[0]
    assert ground.xy[1] < 0.7 - 0.05 and abs(ground.xy[0]) < 0.01 and ground.bottom == pytest.approx(0.0)
    assert ground.phrase == "in front of the green block"


def test_a_put_the_camera_cannot_see_keeps_the_next_spot_clear_and_round_spots_stay_in_the_circle():
    import numpy as np

    from skills.base import PutRecord
    from skills.place import is_round, spots_in_container

    bucket = perceived_box(1, (0.0, 0.8), (0.17, 0.17, 0.11), name="bucket", color="yellow", open_top=True)
    bucket.labels["shape"] = {"cylinder": 0.9, "cuboid": 0.1}
    assert is_round(bucket)

    class Ctx(_Ctx):
        puts = [PutRecord(np.array([0.0, 0.77]), 0.035)]

    first = spots_in_container(InContainer(bucket), 0.035, _Ctx)[0].xy
    nxt = spots_in_container(InContainer(bucket), 0.035, Ctx)[0].xy
    assert np.linalg.norm(first - [0.0, 0.8]) > 0.02                 # off centre: room for the next
    assert np.linalg.norm(nxt - [0.0, 0.77]) > 0.035                  # clear of the hidden block
    for sp in spots_in_container(InContainer(bucket), 0.035, _Ctx):
        assert np.linalg.norm(sp.xy - [0.0, 0.8]) <= 0.085 - 0.012 - 0.035 + 1e-6
