"""Grounding on hand-built percepts: chains from the real parser's Alg. 3, the real lexicon."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from assistant.grounding.ground import ground_chain, ground_plural
from assistant.language.chain import build_chain
from assistant.language.lexicon import load_lexicon
from perception.records import PerceivedObject, Percept
from assistant.grounding.errors import GroundingError

KINDS = ("name", "color", "shape", "material")


def labelled(segment, sid, x, y, name, color, shape="cuboid", material="wood", size=0.05, p=0.9):
    """An object whose classifiers say p for the true label and share 1-p over two confusions."""
    def dist(true, others):
        d = {true: p}
        for o in others:
            d[o] = (1 - p) / len(others)
        return d
    labels = {"name": dist(name, [n for n in ("block", "cup", "box") if n != name][:2]),
              "color": dist(color, [c for c in ("red", "green", "blue") if c != color][:2]),
              "shape": dist(shape, ["cylinder"] if shape != "cylinder" else ["cuboid"]),
              "material": dist(material, ["plastic"] if material != "plastic" else ["wood"])}
    return PerceivedObject(segment=segment, centroid=np.array([x, y, size / 2]), height=size, width=size,
                           volume=size ** 3, points=np.zeros((0, 3)), colors=np.zeros((0, 3), np.uint8),
                           labels=labels, id=sid)


@pytest.fixture(scope="module")
def lexicon(config):
    return load_lexicon(config)


def figure2_scene() -> Percept:
    """Two blocks and two cups; the leftmost block has a cup right of it, the other block too."""
    return Percept(objects=[
        labelled(0, "b_left", -0.20, 0.70, "block", "red"),
        labelled(1, "c_near", -0.08, 0.72, "cup", "green", shape="cylinder", material="plastic"),
        labelled(2, "b_right", 0.10, 0.70, "block", "blue"),
        labelled(3, "c_far", 0.22, 0.71, "cup", "red", shape="cylinder", material="plastic"),
    ])


def with_mode(config, relations=None, solver=None, posterior=None):
    p = config.perception
    rel = dataclasses.replace(p.relations, mode=relations or p.relations.mode)
    g = dataclasses.replace(config.grounding, solver=solver or config.grounding.solver,
                            posterior=posterior or config.grounding.posterior)
    return dataclasses.replace(config, perception=dataclasses.replace(p, relations=rel), grounding=g)


@pytest.mark.parametrize("relations", ["paper", "improved"])
@pytest.mark.parametrize("solver", ["exhaustive", "factorized"])
def test_cup_right_of_leftmost_block(config, lexicon, relations, solver):
    cfg = with_mode(config, relations, solver)
    chain = build_chain("cup(right(leftmost(block)))", lexicon)
    g = ground_chain(chain, figure2_scene(), lexicon, cfg)
    assert g.target_id == "c_near" and g.reason is None
    assert g.candidates[0].id == "c_near" and g.probability == pytest.approx(g.candidates[0].probability)
    assert [(r.variable, r.id, r.landmark) for r in g.references] == [("X1", "b_left", None), ("X2", "c_near", "X1")]
    assert g.references[1].labels == ["cup", "right"]
    assert abs(g.posterior.sum() - 1) < 1e-9


def test_solvers_give_same_posterior_both_kinds(config, lexicon):
    chain = build_chain("cup(right(leftmost(block)))", lexicon)
    for kind in ("marginal", "max_marginal"):
        a = ground_chain(chain, figure2_scene(), lexicon, with_mode(config, solver="exhaustive", posterior=kind))
        b = ground_chain(chain, figure2_scene(), lexicon, with_mode(config, solver="factorized", posterior=kind))
        np.testing.assert_allclose(a.posterior, b.posterior, rtol=1e-9)


def test_ambiguous_and_runner_up(config, lexicon):
    g = ground_chain(build_chain("cup", lexicon), figure2_scene(), lexicon, config)
    assert g.ambiguous and {g.candidates[0].id, g.runner_up.id} == {"c_near", "c_far"}
    g = ground_chain(build_chain("green(cup)", lexicon), figure2_scene(), lexicon, config)
    assert g.target_id == "c_near" and not g.ambiguous


def test_nothing_fits_names_the_cue(config, lexicon):
    g = ground_chain(build_chain("purple(object)", lexicon), figure2_scene(), lexicon, config)
    assert g.target is None and g.reason == "I see no purple object."
    g = ground_chain(build_chain("blue(cup)", lexicon), figure2_scene(), lexicon, config)
    assert g.target is None and g.reason == "I see no blue cup."
    assert g.to_json()["target"] is None and g.to_json()["reason"] == "I see no blue cup."


def test_leftmost_red_object_among_red_ones(config, lexicon):
    """Improved mode takes the superlative among red things; paper mode over all objects."""
    scene = figure2_scene()
    g = ground_chain(build_chain("leftmost(red(cup))", lexicon), scene, lexicon, with_mode(config, "improved"))
    assert g.target_id == "c_far"
    g = ground_chain(build_chain("rightmost(red(block))", lexicon), scene, lexicon, with_mode(config, "improved"))
    assert g.target_id == "b_left"


def test_plurals(config, lexicon):
    scene = figure2_scene()
    cups = ground_plural(build_chain("cup", lexicon), scene, lexicon, config)
    assert sorted(o.id for o in cups) == ["c_far", "c_near"]
    reds = ground_plural(build_chain("red(object)", lexicon), scene, lexicon, config)
    assert sorted(o.id for o in reds) == ["b_left", "c_far"]
    right_of = ground_plural(build_chain("object(right(leftmost(block)))", lexicon), scene, lexicon, config)
    assert sorted(o.id for o in right_of) == ["b_right", "c_far", "c_near"]
    with pytest.raises(GroundingError, match="purple"):
        ground_plural(build_chain("purple(block)", lexicon), scene, lexicon, config)


def test_describe_and_resolve_clarification(config, lexicon):
    from assistant.grounding.describe import clarification_question, describe_candidates, resolve_answer

    scene = Percept(objects=[
        labelled(0, "far_left_cup", -0.28, 0.70, "cup", "green", shape="cylinder"),
        labelled(1, "red_l", -0.10, 0.72, "block", "red"),
        labelled(2, "red_r", 0.12, 0.69, "block", "red"),
    ])
    g = ground_chain(build_chain("red(block)", lexicon), scene, lexicon, config)
    assert g.ambiguous
    cands = g.ambiguous_candidates(config.grounding.ambiguity_ratio)
    phrases = describe_candidates(cands, scene, config)
    by_id = dict(zip([c.id for c in cands], phrases))
    assert by_id == {"red_l": "the one on the left", "red_r": "the one on the right"}
    q = clarification_question("red block", sorted(cands, key=lambda c: c.id), scene, config)
    assert q == "Which red block: the one on the left or the one on the right?"
    # "the one on the left" -> leftmost(object), among the two red blocks (not the far-left cup)
    answer = resolve_answer(build_chain("leftmost(object)", lexicon), cands, scene, lexicon, config)
    assert answer.target_id == "red_l" and not answer.ambiguous
    answer = resolve_answer(build_chain("rightmost(object)", lexicon), cands, scene, lexicon, config)
    assert answer.target_id == "red_r"


def test_describe_three_in_a_row_and_depth(config, lexicon):
    from assistant.grounding.describe import describe_candidates

    row = Percept(objects=[labelled(i, f"b{i}", x, 0.7, "block", "red") for i, x in enumerate([-0.2, 0.0, 0.2])])
    assert describe_candidates(row.objects, row, config) == [
        "the one on the left", "the one in the middle", "the one on the right"]
    col = Percept(objects=[labelled(0, "near", 0.0, 0.55, "block", "red"), labelled(1, "far", 0.01, 0.85, "block", "red")])
    assert describe_candidates(col.objects, col, config) == ["the one in front", "the one at the back"]


def test_describe_by_attribute_and_answer_parsed(config, lexicon):
    from assistant.grounding.describe import describe_candidates, resolve_answer
    from assistant.language.parser import parse

    # three blocks in a row: the middle one is told apart by its colour, not "the one in the middle"
    row = Percept(objects=[labelled(0, "l", -0.2, 0.7, "block", "red"), labelled(1, "m", 0.0, 0.7, "block", "blue"),
                           labelled(2, "r", 0.2, 0.7, "block", "red"), labelled(3, "x", 0.21, 0.85, "block", "green")])
    cands = row.objects[:3]
    assert describe_candidates(cands, row, config) == ["the one on the left", "the blue one", "the one on the right"]
    for text, want in (("the one on the left", "l"), ("the right one", "r"), ("the blue one", "m")):
        answer = resolve_answer(parse(text, lexicon, config).target, cands, row, lexicon, config)
        assert answer.target_id == want, text
    answer = resolve_answer(parse("the green one", lexicon, config).target, cands, row, lexicon, config)
    assert answer.target is None and "green" in answer.reason          # the green block was not asked about


def test_medium_is_the_middle_size_of_the_look_alikes(config, lexicon):
    from assistant.language.parser import parse
    scene = Percept(objects=[
        labelled(0, "big", -0.20, 0.70, "block", "green", size=0.065),
        labelled(1, "medium", -0.05, 0.70, "block", "green", size=0.05),
        labelled(2, "small", 0.10, 0.70, "block", "green", size=0.03),
        labelled(3, "red", 0.25, 0.70, "block", "red", size=0.04),
    ])
    chain = parse("the medium-sized green block", lexicon, config).target.chain
    g = ground_chain(chain, scene, lexicon, with_mode(config, "improved"))
    assert g.target_id == "medium" and not g.ambiguous
