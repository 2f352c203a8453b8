"""Config validation: unknown keys and bad values name the file and the key."""
from __future__ import annotations

import pytest

from robot.config import load_config
from robot.errors import ConfigError


def test_repository_config_loads(config):
    assert config.camera.width == 640
    assert config.perception.segmentation.mode in ("paper", "fast")


def test_unknown_key_names_file_and_key(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("camera:\n  widht: 640\n")
    with pytest.raises(ConfigError, match=r"c\.yaml.*camera\.widht"):
        load_config(f)


def test_bad_value_names_key(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("perception:\n  segmentation:\n    mode: slow\n")
    with pytest.raises(ConfigError, match=r"perception\.segmentation\.mode.*paper, fast"):
        load_config(f)


def test_wrong_type(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("world:\n  settle_max_steps: many\n")
    with pytest.raises(ConfigError, match="world.settle_max_steps.*integer"):
        load_config(f)


def test_speech_ranges_name_file_and_key(tmp_path):
    f = tmp_path / "c.yaml"
    for bad in ("noise_db: 5.0", "pad_ms: -1", "min_confidence: 1.5", "posterior_scale: 0"):
        f.write_text(f"speech:\n  {bad}\n")
        with pytest.raises(ConfigError, match=rf"c\.yaml: speech\.{bad.split(':')[0]}"):
            load_config(f)


def test_a_speech_profile_needs_pocketsphinx(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("speech:\n  backend: vosk\n  vosk_model: /models/vosk\n  adaptation: profiles/me\n")
    with pytest.raises(ConfigError, match=r"c\.yaml: speech\.adaptation.*speech\.adaptation: null"):
        load_config(f)


@pytest.mark.parametrize("raw", [b"\xff\xfeseed: 1\n", b"seed: " + b"[" * 2000 + b"\n", b"seed: [\n"])
def test_unreadable_config_is_one_line_naming_the_file(tmp_path, raw):
    f = tmp_path / "bad.yaml"
    f.write_bytes(raw)
    with pytest.raises(ConfigError, match=r"bad\.yaml: ") as err:
        load_config(f)
    assert "\n" not in str(err.value) and len(str(err.value)) < 400
