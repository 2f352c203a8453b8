"""Truth semantics and the incremental description generator on hand-built scenes."""
from __future__ import annotations

import random

import pytest

from bench.describe import describe
from bench.truth import Cue, Ref, TrueObject, TruthMargins, denote, picks_out
from bench.writers import WRITERS, render

M = TruthMargins()


def obj(oid, name, color, x, y, shape="cuboid", material="wood", h=0.05, w=0.05):
    return TrueObject(oid, name, color, shape, material, x, y, h, w, w * w * h)


def cue(kind, label, covers=None, word=None):
    return Cue(kind, label, word or label, frozenset(covers or {label}))


# Paper Fig. 5a-like: three objects in a row; the target is right of the leftmost one.
ROW = [obj("o1", "block", "red", -0.20, 0.70), obj("o2", "cup", "blue", 0.00, 0.71, "cylinder", "ceramic"),
       obj("o3", "block", "green", 0.20, 0.69)]


def test_group_relation_needs_a_clear_margin():
    assert [o.id for o in denote(Ref("object", most=("leftmost",)), ROW, M)] == ["o1"]
    close = [obj("a", "block", "red", -0.20, 0.7), obj("b", "block", "red", -0.17, 0.8)]
    assert denote(Ref("object", most=("leftmost",)), close, M) == []      # 3 cm < 5 cm margin


def test_superlative_applies_to_the_objects_the_cues_leave():
    ref = Ref("block", cues=(cue("name", "block"),), most=("rightmost",))
    assert [o.id for o in denote(ref, ROW, M)] == ["o3"]
    red_left = Ref("block", cues=(cue("name", "block"), cue("color", "red")), most=("rightmost",))
    assert [o.id for o in denote(red_left, ROW, M)] == ["o1"]               # the only red block


def test_binary_relation_is_the_nearest_object_in_that_direction():
    lm = Ref("object", most=("leftmost",))
    ref = Ref("object", relation="right", landmark=lm)
    assert picks_out(ref, ROW[1], ROW, M)                                 # o2 is nearest right of o1
    assert not picks_out(ref, ROW[2], ROW, M)


def test_binary_relation_respects_the_cone():
    # o2 is far behind o1: not "to the right of" it, though its x is larger.
    objs = [obj("o1", "block", "red", -0.1, 0.55), obj("o2", "block", "blue", 0.0, 0.90)]
    ref = Ref("object", relation="right", landmark=Ref("object", most=("leftmost",)))
    assert denote(ref, objs, M) == []
    behind = Ref("object", relation="behind", landmark=Ref("object", most=("foremost",)))
    assert [o.id for o in denote(behind, objs, M)] == ["o2"]


def test_pair_relation_picks_the_corner_object():
    objs = [obj("a", "block", "red", -0.20, 0.55), obj("b", "block", "red", -0.19, 0.85),
            obj("c", "block", "red", 0.20, 0.56)]
    ref = Ref("object", most=("leftmost", "foremost"))
    assert [o.id for o in denote(ref, objs, M)] == ["a"]
    assert denote(Ref("object", most=("leftmost",)), objs, M) == []        # a and b only 1 cm apart


def test_word_coverage_blocks_loose_words():
    objs = [obj("a", "block", "green", -0.2, 0.7), obj("b", "block", "dark green", 0.2, 0.7)]
    loose = Ref("object", cues=(cue("color", "green", {"green", "dark green"}),))
    assert len(denote(loose, objs, M)) == 2
    exact = Ref("object", cues=(cue("color", "dark green"),))
    assert [o.id for o in denote(exact, objs, M)] == ["b"]


def test_size_relation_needs_a_clear_ratio():
    objs = [obj("a", "block", "red", -0.2, 0.7, h=0.15), obj("b", "block", "red", 0.2, 0.7, h=0.05)]
    assert [o.id for o in denote(Ref("object", most=("highest",)), objs, M)] == ["a"]
    objs[1] = obj("b", "block", "red", 0.2, 0.7, h=0.13)
    assert denote(Ref("object", most=("highest",)), objs, M) == []


@pytest.mark.parametrize("level", [1, 2, 3])
def test_every_writer_describes_every_row_object_uniquely(level):
    for style in WRITERS.values():
        for target in ROW:
            ref = describe(target, ROW, style, level, M, random.Random(0))
            assert ref is not None, (style.key, target.id, level)
            assert picks_out(ref, target, ROW, M)
            counts = ref.cue_counts()
            if level == 1:
                assert counts["name"] == counts["color"] == counts["shape"] == counts["material"] == 0
            if level == 2:
                assert counts["name"] == 0
            if level == 3:
                assert counts["name"] >= 1


def test_incremental_algorithm_follows_the_writer_preference():
    paper = WRITERS["paper"]
    # Type 2, paper writer prefers color: the unique blue object is "the blue object".
    ref = describe(ROW[1], ROW, paper, 2, M, random.Random(0))
    assert ref == Ref("object", cues=(Cue("color", "blue", "blue", frozenset({"blue", "light blue"})),))
    assert render(ref, paper, random.Random(0)) == "the blue object"
    # Type 1: the middle object has no group relation of its own: a landmark is needed.
    ref1 = describe(ROW[1], ROW, paper, 1, M, random.Random(0))
    assert ref1.relation in ("left", "right") and ref1.landmark is not None
    assert render(ref1, paper, random.Random(0)) in ("the object to the right of the leftmost object",
                                                     "the object to the left of the rightmost object")


def test_indescribable_target_gives_none():
    # Two identical blocks side by side, 2 cm apart: neither can be told apart by relations.
    objs = [obj("a", "block", "red", 0.00, 0.70), obj("b", "block", "red", 0.02, 0.70)]
    assert describe(objs[0], objs, WRITERS["paper"], 1, M, random.Random(0)) is None
