"""Generalisation harness at plan level: seeded setups, teaching by steps, replay judged on truth."""
from __future__ import annotations

import numpy as np

from tasks.settings import TasksConfig
from tasks.generalisation import markdown, run, symbolic_world
from tasks.setups import TASK_TYPES, minimum_moves, random_setup, to_items


def test_setups_are_seeded_and_varied():
    a, b = random_setup("sort_color", 3), random_setup("sort_color", 3)
    assert a == b and a != random_setup("sort_color", 4)
    for t in TASK_TYPES:
        for seed in range(5):
            s = random_setup(t, seed)
            assert len(to_items(s)) == len(s.objects)
            assert 0 <= minimum_moves(t, s.objects) <= len(s.objects)


def test_setup_footprints_keep_the_gap_to_each_other_and_to_containers():
    from tasks.setups import GAP, SIDE

    def rect(o: dict) -> tuple[float, float, float, float]:
        w, d = (o["size"][0], o["size"][1]) if o["name"] in ("box", "bowl", "bucket") else (SIDE, SIDE)
        return o["at"][0], o["at"][1], w / 2, d / 2

    for t in TASK_TYPES:
        for seed in range(20):
            placed = [rect(o) for o in random_setup(t, seed).objects if "at" in o]
            for i, (x, y, hw, hd) in enumerate(placed):
                for x2, y2, hw2, hd2 in placed[i + 1:]:
                    gap = np.hypot(max(abs(x - x2) - hw - hw2, 0), max(abs(y - y2) - hd - hd2, 0))
                    assert gap >= GAP - 1e-3 or (hw > SIDE and hw2 > SIDE), (t, seed)   # containers sit in a row


def test_minimum_moves_on_known_setups():
    objs = [{"id": "c1", "name": "box"}, {"id": "c2", "name": "box"},
            {"id": "a", "name": "block", "color": "red", "shape": "cuboid", "on": "c1"},
            {"id": "b", "name": "block", "color": "red", "shape": "cuboid", "at": [0, 0.6]},
            {"id": "c", "name": "block", "color": "blue", "shape": "triangular", "on": "c2"}]
    assert minimum_moves("sort_color", objs) == 1 and minimum_moves("sort_shape", objs) == 1
    assert minimum_moves("put_away", objs) == 2
    tower = [{"id": "a", "name": "block", "at": [0, 0.6]}, {"id": "b", "name": "block", "on": "a"},
             {"id": "c", "name": "block", "at": [0.1, 0.6]}]
    assert minimum_moves("stack", tower) == 1


def test_every_task_type_generalises_on_a_few_setups():
    report = run("plan", 3, TASK_TYPES, symbolic_world, TasksConfig(), log=lambda s: None)
    assert len(report.outcomes) == 3 * len(TASK_TYPES)
    assert all(o.ok for o in report.outcomes), [o.cause for o in report.outcomes if not o.ok]
    assert all(o.moves >= o.minimum for o in report.outcomes)
    assert report.learned["sort"] == "Put the blocks into containers so that each container holds one color."
    text = markdown([report])
    assert "| sort_shape | 3 | 3 | 100.0 % |" in text
    assert report.learned["tidy up"] == "First put away the red blocks, then stack the green blocks."
    assert "| tidy_up | 3 | 3 | 100.0 % |" in text and "| sort_size | 3 | 3 | 100.0 % |" in text


def test_the_report_goes_into_a_directory_or_a_new_path_without_a_suffix(tmp_path):
    from tasks.generalisation import report_path

    assert report_path(tmp_path) == tmp_path / "TASKS.md"
    assert report_path(tmp_path / "run1") == tmp_path / "run1" / "TASKS.md"
    assert report_path(tmp_path / "tasks.md") == tmp_path / "tasks.md"
