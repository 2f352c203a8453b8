"""bench/render_timing.py: overrides are validated, and a one-scene run times both settings."""
from __future__ import annotations

import pytest

from bench.errors import BenchError
from bench.render_timing import parse_overrides, report, setting_config, time_settings
from robot.errors import ConfigError


def test_overrides_are_key_value_and_validated():
    assert parse_overrides(["render=full", "shadows=false"]) == {"render": "full", "shadows": False}
    with pytest.raises(BenchError):
        parse_overrides(["render"])
    with pytest.raises(ConfigError):
        setting_config(None, {"render": "egl"})


def test_one_scene_times_both_settings_on_the_same_frames():
    configs = {"baseline": setting_config(None, {"render": "full"}),
               "candidate": setting_config(None, {"render": "fast"})}
    times, diffs = time_settings(configs, 1)
    assert [len(t.capture_ms) for t in times] == [1, 1]
    assert diffs[0].rgb == diffs[0].depth == diffs[0].segmentation == 0.0
    text = report(times, diffs, {"baseline": {"render": "full"}, "candidate": {"render": "fast"}})
    assert "candidate / baseline capture median" in text and "render=full" in text
