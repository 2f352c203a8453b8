"""Oracle percepts from true object states: geometry from the boxes, smoothed one-hot labels."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from perception.oracle import TRUE_PROBABILITY, catalogue_labels, oracle_from_states, smoothed


@dataclass
class State:                      # the fields of robot.state.ObjectState the oracle reads
    id: str
    name: str
    color: str
    shape: str
    material: str
    position: tuple
    aabb_min: tuple
    aabb_max: tuple
    size: tuple


def test_smoothed_labels_sum_to_one():
    d = smoothed("red", ("red", "green", "blue"))
    assert d == pytest.approx({"red": TRUE_PROBABILITY, "green": 0.01, "blue": 0.01})
    assert smoothed("only", ("only",)) == {"only": 1.0}


def test_oracle_geometry_and_labels():
    states = {
        "o2": State("o2", "block", "red", "cuboid", "wood", (0.1, 0.7, 0.075), (0.075, 0.675, 0.05),
                    (0.125, 0.725, 0.10), (0.05, 0.05, 0.05)),       # stacked on o1
        "o1": State("o1", "box", "brown", "cuboid", "paper", (0.1, 0.7, 0.025), (0.02, 0.64, 0.0),
                    (0.18, 0.76, 0.05), (0.16, 0.12, 0.05)),
    }
    p = oracle_from_states(states)
    assert [o.id for o in p.objects] == ["o1", "o2"] and [o.segment for o in p.objects] == [0, 1]
    box, block = p.objects
    np.testing.assert_allclose(block.centroid, [0.1, 0.7, 0.075])
    assert block.height == pytest.approx(0.10) and box.height == pytest.approx(0.05)
    assert box.width == pytest.approx(0.16) and box.volume == pytest.approx(0.16 * 0.12 * 0.05)
    np.testing.assert_allclose(block.top, [0.1, 0.7, 0.10])
    cat = catalogue_labels()
    for o in p.objects:
        for kind, dist in o.labels.items():
            assert set(dist) == set(cat[kind]) and sum(dist.values()) == pytest.approx(1.0)
    assert block.labels["color"]["red"] == TRUE_PROBABILITY and box.labels["name"]["box"] == TRUE_PROBABILITY
