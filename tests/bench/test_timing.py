"""The sequential timing pass: stage arithmetic and scene choice (no clocks are asserted)."""
from __future__ import annotations

from types import SimpleNamespace

import pytest

from bench.timing import Clock, frame_stages, summarise_stages, timed, timing_scenes


def test_frame_stages_add_up_like_the_in_run_per_frame():
    st = frame_stages(Clock(30.0, 24.0), 20.0, 10.0, Clock(900.0, 300.0),
                      [Clock(10.0, 8.0), Clock(20.0, 12.0)], [Clock(1.0, 1.0), Clock(3.0, 3.0)])
    assert st["perception"].wall == 30.0 and st["perception"].cpu == 24.0
    assert st["segmentation"].cpu == pytest.approx(16.0) and st["attributes"].cpu == pytest.approx(8.0)
    assert st["parse"].wall == 15.0 and st["grounding"].wall == 2.0
    assert st["per_frame"].wall == pytest.approx(30 + 15 + 2) and st["per_frame"].cpu == pytest.approx(24 + 10 + 2)
    assert st["capture"].wall == 900.0                  # reported, not part of per frame
    empty = frame_stages(Clock(5.0, 5.0), 3.0, 2.0, Clock(1.0, 1.0), [], [])
    assert empty["per_frame"].wall == 5.0


def test_summary_medians_and_counts():
    frames = [{"per_frame": Clock(w, w / 2)} for w in (10.0, 20.0, 30.0, 40.0)]
    s = summarise_stages(frames)
    assert set(s) == {"per_frame"}
    assert s["per_frame"]["median"] == 25.0 and s["per_frame"]["cpu_median"] == 12.5 and s["per_frame"]["n"] == 4


def test_timing_scenes_cover_every_subset_and_timed_returns_the_result():
    scenes = [SimpleNamespace(id=f"s{n}_{i}", subset=n) for n in (2, 4, 6) for i in range(5)]
    picked = timing_scenes(scenes, 2)
    assert [e.id for e in picked] == ["s2_0", "s2_1", "s4_0", "s4_1", "s6_0", "s6_1"]
    out, clock = timed(lambda: 7)
    assert out == 7 and clock.wall >= 0 and clock.cpu >= 0
