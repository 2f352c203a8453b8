"""Wider relations and ranks on hand-built layouts with known answers (perception/spatial.py, layout.py)."""
from __future__ import annotations

import numpy as np
import pytest

from perception import layout, spatial
from perception.layout import LayoutRef
from perception.relations import ObjectMetrics
from perception.settings import RelationsConfig

CFG = RelationsConfig()


def metrics(xy, height=0.05, width=0.05) -> ObjectMetrics:
    xy = np.asarray(xy, float)
    n = len(xy)
    h = np.full(n, height) if np.isscalar(height) else np.asarray(height, float)
    w = np.full(n, width) if np.isscalar(width) else np.asarray(width, float)
    return ObjectMetrics(x=xy[:, 0], y=xy[:, 1], height=h, width=w, volume=h * w * w, bulk=h * w * w)


def geometry(m: ObjectMetrics, bottom=None, container=None) -> spatial.Geometry:
    n = m.count
    bottom = np.zeros(n) if bottom is None else np.asarray(bottom, float)
    own = m.height - bottom
    return spatial.Geometry(top=m.height.copy(), bottom=bottom, own_height=own, radius=m.width / 2,
                            container=np.zeros(n) if container is None else np.asarray(container, float))


ROW = [(-0.2, 0.7), (-0.1, 0.7), (0.0, 0.7), (0.1, 0.7), (0.2, 0.7)]


def test_ordinals_count_along_the_axis():
    m = metrics(ROW)
    w = np.ones(5)
    assert np.argmax(spatial.ordinal_rank("leftmost", 2, m, CFG, w)) == 1
    assert np.argmax(spatial.ordinal_rank("rightmost", 3, m, CFG, w)) == 2
    assert np.argmax(spatial.ordinal_rank("leftmost", -1, m, CFG, w)) == 4          # the last from the left
    assert spatial.ordinal_rank("leftmost", 6, m, CFG, w).max() < 0.01               # no sixth of five


def test_ordinal_among_look_alikes_only():
    m = metrics(ROW)
    w = np.array([1.0, 0.0, 1.0, 0.0, 1.0])          # the second of the weighted ones is object 2
    assert np.argmax(spatial.ordinal_rank("leftmost", 2, m, CFG, w)) == 2


def test_middle_of_odd_and_even_rows():
    odd = spatial.middle(metrics(ROW), CFG, np.ones(5))
    assert np.argmax(odd) == 2 and odd[2] > 0.9 and odd[1] < 0.1
    even = spatial.middle(metrics(ROW[:4]), CFG, np.ones(4))
    assert even[1] == pytest.approx(even[2], abs=0.05) and even[0] < 0.1


def test_between_is_inside_the_segment():
    m = metrics([(-0.2, 0.7), (0.0, 0.71), (0.2, 0.7), (0.0, 0.9)])
    b = spatial.between(m, geometry(m))
    assert b[1, 0, 2] > 0.8 and b[3, 0, 2] < 0.05 and b[0, 1, 2] < 0.05
    assert b[1, 1, 2] == 0.0                       # distinct objects only


def test_on_top_and_inside():
    m = metrics([(0.0, 0.7), (0.0, 0.7), (0.2, 0.7), (0.2, 0.7)], height=[0.05, 0.10, 0.07, 0.05],
                width=[0.05, 0.05, 0.15, 0.05])
    g = geometry(m, bottom=[0.0, 0.05, 0.0, 0.0], container=[0, 0, 1, 0])
    on = spatial.on_top(m, g)
    assert on[1, 0] > 0.9 and on[0, 1] < 0.05
    ins = spatial.inside(m, g)
    assert ins[3, 2] > 0.9 and ins[2, 3] < 0.05
    sup = spatial.support_unary(m, g)
    assert sup["on_surface"][0] > 0.9 and sup["on_surface"][1] < 0.1 and sup["empty"][2] < 0.1


def test_near_far_closest_comparative_flat():
    m = metrics([(0.0, 0.7), (0.08, 0.7), (0.25, 0.7)], height=[0.05, 0.10, 0.015], width=[0.05, 0.05, 0.06])
    g = geometry(m)
    near = spatial.near(m, g)
    assert near[1, 0] > near[2, 0]
    far = spatial.far(m, g)
    assert far[2, 0] > far[1, 0]
    c = spatial.closest(m, np.ones(3))
    assert np.argmax(c[:, 0]) == 1
    taller = spatial.comparative("taller", m, g)
    assert taller[1, 0] > 0.9 and taller[0, 1] < 0.1
    flat = spatial.flatness(m, g)
    assert flat[2] > 0.9 and flat[0] < 0.1


def test_closest_is_judged_on_relative_distance():
    """16 vs 17 cm from a landmark is a toss-up (as 1.6 vs 1.7 cm would be); 10 vs 20 cm is not."""
    close_call = spatial.closest(metrics([(0.0, 0.7), (0.16, 0.7), (0.0, 0.87)]), np.ones(3))[:, 0]
    assert close_call[2] > 0.6 * close_call[1]
    plain = spatial.closest(metrics([(0.0, 0.7), (0.10, 0.7), (0.0, 0.90)]), np.ones(3))[:, 0]
    assert plain[1] > 0.8 and plain[2] < 0.2


def test_rows_columns_groups_and_stacks():
    front = [(-0.2, 0.6), (0.0, 0.6), (0.2, 0.6)]
    back = [(-0.1, 0.8), (0.1, 0.8)]
    m = metrics(front + back)
    ones = np.ones(5)
    assert list(layout.membership(LayoutRef("row", "back"), m, ones) > 0.5) == [False] * 3 + [True] * 2
    assert list(layout.membership(LayoutRef("row", "front"), m, ones) > 0.5) == [True] * 3 + [False] * 2
    assert list(layout.membership(LayoutRef("row", None), m, ones) > 0.5) == [True] * 3 + [False] * 2
    groups = metrics([(-0.25, 0.6), (-0.2, 0.7), (-0.25, 0.8), (0.2, 0.6), (0.25, 0.7)])
    left = layout.membership(LayoutRef("group", "left"), groups, np.ones(5)) > 0.5
    assert list(left) == [True, True, True, False, False]
    stacks = metrics([(0.0, 0.7), (0.0, 0.7), (0.0, 0.7), (0.2, 0.7), (0.2, 0.7)],
                     height=[0.05, 0.1, 0.15, 0.05, 0.1])
    tall = layout.membership(LayoutRef("stack", "tall"), stacks, np.ones(5)) > 0.5
    assert list(tall) == [True, True, True, False, False]


def test_support_words_loose_and_in_a_stack():
    m = metrics([(0.0, 0.7), (0.0, 0.7), (0.2, 0.7)], height=[0.05, 0.10, 0.05])
    g = geometry(m, bottom=[0.0, 0.05, 0.0])
    sup = spatial.support_unary(m, g)
    assert list(sup["in_stack"] > 0.5) == [True, True, False]       # both blocks of the stack
    assert list(sup["stacked"] > 0.5) == [False, True, False]       # only the one resting on another
    assert list(sup["loose"] > 0.5) == [False, False, True]         # the stack's bottom block is not loose


def test_an_object_in_a_landmark_is_not_apart_from_it():
    m = metrics([(0.2, 0.7), (0.2, 0.7), (0.0, 0.7)], height=[0.07, 0.05, 0.05], width=[0.15, 0.05, 0.05])
    g = geometry(m, bottom=[0.0, 0.01, 0.0], container=[1, 0, 0])
    sep = spatial.apart(m, g)
    assert sep[1, 0] < 0.1 and sep[0, 1] < 0.1                      # the block in the box, the box round it
    assert sep[2, 0] > 0.9                                          # the loose block beside the box


def test_within_the_first_n():
    m = metrics([(-0.2, 0.6), (0.0, 0.6), (0.2, 0.6), (-0.1, 0.9), (0.1, 0.9)])
    inside = spatial.within_first("backmost", 2, m, RelationsConfig(), np.ones(5))
    assert list(inside > 0.5) == [False, False, False, True, True]


def test_lines_and_diagonals():
    diagonal = [(-0.25, 0.53), (-0.14, 0.61), (-0.04, 0.68), (0.06, 0.75), (0.17, 0.83)]
    off = [(0.18, 0.58), (-0.20, 0.85)]
    m = metrics(diagonal + off)
    ones = np.ones(7)
    on = layout.membership(LayoutRef("diagonal"), m, ones) > 0.5
    assert list(on) == [True] * 5 + [False] * 2
    row = metrics([(-0.2, 0.6), (-0.1, 0.6), (0.0, 0.6), (0.1, 0.6), (0.05, 0.8)])
    assert list(layout.membership(LayoutRef("line"), row, np.ones(5)) > 0.5) == [True] * 4 + [False]
    assert not (layout.membership(LayoutRef("diagonal"), row, np.ones(5)) > 0.5).any()
    # things set out diagonally are "the line" too
    assert list(layout.membership(LayoutRef("line"), m, ones) > 0.5) == [True] * 5 + [False] * 2


def test_a_speaker_side_is_mirrored_for_the_robot():
    groups = metrics([(-0.25, 0.6), (-0.2, 0.7), (-0.25, 0.8), (0.2, 0.6), (0.25, 0.7)])
    mine = LayoutRef("group", "left", speaker=True).in_robot_frame("across")
    assert mine == LayoutRef("group", "right")
    assert list(layout.membership(mine, groups, np.ones(5)) > 0.5) == [False, False, False, True, True]
