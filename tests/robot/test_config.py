"""Config validation: unknown keys and bad values name the file and the key."""
from __future__ import annotations

import pytest

from robot.config import load_config
from robot.errors import ConfigError


def test_repository_config_loads(config):
    assert config.camera.width == 640
    assert config.perception.segmentation.mode in ("paper", "fast", "edges")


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


# -- the section registry (robot/config.py: sections declared by their layers, assembled here) ----------


def test_sections_come_from_their_layers_and_keep_attribute_access(config):
    from assistant.speech.settings import SpeechConfig
    from bench.settings import BenchConfig
    from perception.settings import SegmentationConfig

    assert isinstance(config.speech, SpeechConfig) and isinstance(config.bench, BenchConfig)
    assert isinstance(config.perception.segmentation, SegmentationConfig)
    assert config.speech.min_confidence == 0.3 and config.bench.seed == 2016


def test_the_assembled_config_is_a_plain_dataclass(config):
    import dataclasses
    import pickle

    from robot.config import Config

    assert isinstance(config, Config) and isinstance(Config(), type(config))
    off = dataclasses.replace(config, speech=dataclasses.replace(config.speech, vtln="off"))
    assert off.speech.vtln == "off" and config.speech.vtln == "grid"
    assert pickle.loads(pickle.dumps(off)) == off
    assert dataclasses.asdict(config)["tasks"]["library"] == "tasks.yaml"


def test_a_missing_section_says_where_sections_come_from(config):
    with pytest.raises(AttributeError, match=r"no section 'dialog'.*robot_assistant\.config.*make venv"):
        config.dialog  # noqa: B018


@pytest.fixture
def registry(monkeypatch):
    """The section registry, restored after the test (it is process-wide)."""
    import robot.config as rc

    rc.config_class()                                   # the entry points, registered
    monkeypatch.setattr(rc, "_SECTIONS", dict(rc._SECTIONS))
    return rc


def test_a_registered_section_is_loaded_and_validated(registry, tmp_path):
    from dataclasses import dataclass

    @dataclass(frozen=True)
    class GreeterConfig:
        greeting: str = "hello"
        times: int = 1

    registry.register_section("greeter", GreeterConfig)
    assert registry.register_section("greeter", GreeterConfig) is GreeterConfig   # the same class again: fine
    f = tmp_path / "c.yaml"
    f.write_text("greeter:\n  times: 3\nspeech:\n  vtln: \"off\"\n")
    cfg = load_config(f)
    assert cfg.greeter == GreeterConfig(times=3) and cfg.speech.vtln == "off"
    f.write_text("greeter:\n  times: many\n")
    with pytest.raises(ConfigError, match=r"c\.yaml.*greeter\.times.*integer"):
        load_config(f)


def test_register_section_refuses_what_cannot_work(registry):
    from dataclasses import dataclass

    @dataclass
    class Mutable:
        x: int = 0

    @dataclass(frozen=True)
    class NoDefault:
        x: int

    @dataclass(frozen=True)
    class Other:
        x: int = 0

    with pytest.raises(ConfigError, match="frozen dataclass"):
        registry.register_section("mutable", Mutable)
    with pytest.raises(ConfigError, match="give x defaults"):
        registry.register_section("nodefault", NoDefault)
    with pytest.raises(ConfigError, match="declared twice.*rename one"):
        registry.register_section("speech", Other)
    with pytest.raises(ConfigError, match="robot layer's own keys"):
        registry.register_section("camera", Other)
