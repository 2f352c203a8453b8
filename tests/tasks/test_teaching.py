"""Teaching episodes and goal inference on the paper's Fig. 12a setup and variants."""
from __future__ import annotations

import pytest
from task_helpers import block, box, fig12a, teach

from tasks.definition import ContainerRef, MappingEntry, ObjectFilter
from tasks.episode import TeachingEpisode
from tasks.goals import GOAL_KINDS, describe
from tasks.symbolic import SymbolicWorld

FIG12_STEPS = [("r2", "in", "bb"),   # move the red block on the right to the brown box
               ("r1", "in", "bb"),   # move the red block on the left to the brown box
               ("g1", "in", "wb"),   # put the green blocks in the white box (one step each)
               ("g2", "in", "wb")]


def test_fig12a_teaching_infers_sort_by_color():
    result = teach(fig12a(), "sort", FIG12_STEPS).close()
    task = result.task
    assert task.goal == "partition" and task.group_by == "color" and task.objects == ObjectFilter("block")
    assert result.ties == () and task.taught_objects == 4
    assert set(task.mapping) == {MappingEntry("color", "red", ContainerRef("box", "brown")),
                                 MappingEntry("color", "green", ContainerRef("box", "white"))}
    assert describe(task) == "Put the blocks into containers so that each container holds one color."
    assert "each container holds one color" in result.sentence


def _tied_world():
    return SymbolicWorld([block("r1", "red", -0.2), block("r2", "red", 0.05),
                          block("g1", "green", -0.08, shape="triangular"),
                          block("g2", "green", 0.18, shape="triangular"),
                          box("bb", "brown", -0.14), box("wb", "white", 0.14)], seed=2)


def test_two_attributes_explaining_equally_are_reported_and_color_preferred():
    result = teach(_tied_world(), "sort", FIG12_STEPS).close()
    assert result.task.group_by == "color" and result.ties == ("shape",)
    assert result.task.alternatives == ("shape",)
    assert "also share their shape" in result.sentence and "by shape" in result.sentence


def test_named_criterion_wins_a_tie():
    result = teach(_tied_world(), "sort", FIG12_STEPS, criterion="shape").close()
    assert result.task.group_by == "shape" and result.ties == ("color",)
    assert "because you said by shape" in result.sentence


def test_mixed_containers_explain_nothing():
    steps = [("r2", "in", "bb"), ("g1", "in", "bb"), ("r1", "in", "wb"), ("g2", "in", "wb")]
    result = teach(fig12a(), "sort", steps).close()
    assert result.task is None and "in common" in result.sentence


def test_one_container_teaches_put_away():
    w = SymbolicWorld([block("a", "red", -0.2), block("b", "green", 0.0), box("bb", "brown", 0.15)])
    result = teach(w, "put away", [("a", "in", "bb"), ("b", "in", "bb")]).close()
    task = result.task
    assert task.goal == "collect" and task.container == ContainerRef("box", "brown")
    assert describe(task) == "Put all the blocks into one container (I was shown the brown box)."


def test_three_block_tower_teaches_stack_with_order():
    w = SymbolicWorld([block("big", "red", -0.2, size=(0.07, 0.07, 0.05)),
                       block("mid", "green", 0.0, size=(0.055, 0.055, 0.05)),
                       block("small", "blue", 0.15, size=(0.04, 0.04, 0.04))])
    result = teach(w, "stack", [("mid", "on", "big"), ("small", "on", "mid")]).close()
    assert result.task.goal == "stack" and result.task.order == "largest_bottom"
    assert describe(result.task) == "Stack all the blocks into one tower, the largest at the bottom."


def test_equal_blocks_tower_has_no_order():
    w = SymbolicWorld([block("a", "red", -0.2), block("b", "green", 0.0), block("c", "blue", 0.15)])
    result = teach(w, "stack", [("b", "on", "a"), ("c", "on", "b")]).close()
    assert result.task.goal == "stack" and result.task.order is None
    assert describe(result.task) == "Stack all the blocks into one tower."


def test_cancel_learns_nothing_and_closes_episode():
    ep = teach(fig12a(), "sort", FIG12_STEPS[:2])
    assert "forgot" in ep.cancel()
    assert ep.state == "cancelled" and ep.steps == [] and ep.result is None
    with pytest.raises(RuntimeError):
        ep.close()


def test_closing_without_steps_learns_nothing():
    result = TeachingEpisode("sort", ObjectFilter("block")).close()
    assert result.task is None and "did not show me" in result.sentence


def test_every_goal_kind_is_registered_and_describes_itself():
    assert set(GOAL_KINDS) == {"partition", "collect", "stack"}
    for name, kind in GOAL_KINDS.items():
        assert kind.name == name
        from tasks.definition import TaskDefinition
        text = kind.describe(TaskDefinition("t", name, ObjectFilter("cup"), group_by="color"))
        assert "the cups" in text and text.endswith(".")


def test_on_a_container_counts_as_in_it():
    from task_helpers import key_of
    from tasks.facts import facts_from_percept
    from tasks.planner import Move

    w = fig12a()
    ep = TeachingEpisode("sort", ObjectFilter("block"))
    for moved, _, dest in FIG12_STEPS:
        before = facts_from_percept(w.percept())
        m = Move(key_of(before, moved), "in", key_of(before, dest))
        assert w.apply(m, before).ok
        ep.record("put", m.obj, "on", m.dest, before, facts_from_percept(w.percept()))
    assert ep.close().task.group_by == "color"


class _HidingWorld(SymbolicWorld):
    """Perception that loses objects inside containers (they merge with the container)."""

    def percept(self):
        p = super().percept()
        p.objects = [o for o in p.objects if o.id in ("bb", "wb") or self.items[o.id].z0 == 0.0]
        for i, o in enumerate(p.objects):
            o.segment = i
        return p


def test_teaching_survives_objects_hidden_in_containers():
    from task_helpers import block, box
    from tasks.facts import facts_from_percept
    from tasks.planner import Move

    w = _HidingWorld(fig12a().items.values(), seed=3)
    ep = TeachingEpisode("sort", ObjectFilter("block"), "color")
    for moved, rel, dest in FIG12_STEPS:
        p = w.percept()
        before = facts_from_percept(p)
        obj = next(o for o in p.objects if o.id == moved)
        box_obj = next(o for o in p.objects if o.id == dest)
        assert w.apply(Move(f"s{obj.segment}", rel, f"s{box_obj.segment}"), before).ok
        ep.record("move", obj, rel, box_obj, p, w.percept())
    result = ep.close()
    assert result.task is not None, result.sentence
    assert result.task.group_by == "color" and result.task.taught_objects == 4


class _MergingWorld(SymbolicWorld):
    """Perception that merges a box with its contents into one misread segment ("red bag")."""

    def percept(self):
        p = super().percept()
        hidden = {o.id for o in p.objects if not self.items[o.id].container and self.items[o.id].z0 > 0}
        for o in p.objects:
            if o.id == "bb" and any(self.items[h].xy[0] < 0 for h in hidden):
                o.labels["name"] = {"bag": 0.6, "box": 0.3}
                o.labels["color"] = {"red": 0.7, "brown": 0.3}
        p.objects = [o for o in p.objects if o.id not in hidden]
        for i, o in enumerate(p.objects):
            o.segment = i
        return p


def test_teaching_survives_a_container_merged_with_its_contents():
    from tasks.facts import facts_from_percept
    from tasks.planner import Move

    w = _MergingWorld(fig12a().items.values(), seed=4)
    ep = TeachingEpisode("sort", ObjectFilter("block"))
    for moved, rel, dest in FIG12_STEPS:
        p = w.percept()
        obj = next(o for o in p.objects if o.id == moved)
        target = next(o for o in p.objects if o.id == dest)
        if moved == "r2":
            target_clean = target
        assert w.apply(Move(f"s{obj.segment}", rel, f"s{target.segment}"), facts_from_percept(p)).ok
        ep.record("move", obj, rel, target_clean if dest == "bb" else target, p, w.percept())
    result = ep.close()
    assert result.task is not None and result.task.goal == "partition", result.sentence
    assert MappingEntry("color", "red", ContainerRef("box", "brown")) in result.task.mapping
