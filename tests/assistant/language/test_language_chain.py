"""Algorithm 3 on the paper's example (Fig. 4) and on the other annotation shapes we produce."""
from __future__ import annotations

import pytest

from assistant.language.annotation import Annotation, Part, split_annotation
from assistant.language.chain import build_chain
from assistant.language.errors import LanguageError


def test_paper_figure_4_chain():
    chain = build_chain("cup(right(leftmost(block)))")
    assert [n.variable for n in chain.nodes] == ["X1", "X2"]
    x1, x2 = chain.nodes
    assert (x1.name, x1.most, x1.relation, x1.landmark) == ("block", ["leftmost"], None, None)
    assert (x2.name, x2.relation, x2.landmark) == ("cup", "right", "X1")
    assert x2.most == [] and x2.color is None
    assert chain.target == "X2" and chain.target_node is x2
    assert x1.labels == ["block", "leftmost"] and x2.labels == ["cup", "right"]
    assert chain.annotation == "cup(right(leftmost(block)))"


def test_nameless_head_and_attributes():
    chain = build_chain("red(object)")
    (x1,) = chain.nodes
    assert x1.name is None and x1.color == "red" and chain.target == "X1"


def test_several_group_relations_keep_annotation_order():
    (x1,) = build_chain("leftmost(foremost(object))").nodes
    assert x1.most == ["leftmost", "foremost"]


def test_orange_is_a_colour_outside_and_a_fruit_as_head():
    (x1,) = build_chain("orange(block)").nodes
    assert (x1.name, x1.color) == ("block", "orange")
    (y1,) = build_chain("orange").nodes
    assert (y1.name, y1.color) == ("orange", None)


def test_two_landmarks_chain():
    chain = build_chain("bowl(behind(red(cup(right(leftmost(block))))))")
    assert [(n.variable, n.name, n.relation, n.landmark) for n in chain.nodes] == [
        ("X1", "block", None, None), ("X2", "cup", "right", "X1"), ("X3", "bowl", "behind", "X2")]
    assert chain.nodes[1].color == "red" and chain.target == "X3"


def test_multiword_colour_and_typed_parts():
    ann = Annotation((Part("color", "dark green"), Part("name", "block")))
    assert str(ann) == "dark green(block)"
    (x1,) = build_chain(ann).nodes
    assert x1.color == "dark green" and x1.name == "block"


@pytest.mark.parametrize("bad", ["cup(right(block)", "cup()", "cup)(block", "right(block)x"])
def test_malformed_annotations_raise(bad):
    with pytest.raises(LanguageError):
        split_annotation(bad) if bad != "right(block)x" else build_chain(bad)


def test_relation_without_landmark_and_unknown_word():
    with pytest.raises(LanguageError):
        build_chain("cup(right)")
    with pytest.raises(LanguageError) as err:
        build_chain("purplish(block)")
    assert err.value.word == "purplish"
