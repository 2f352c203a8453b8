"""Shipped defaults, the user's directories and ROBOT_ASSISTANT_HOME (robot/paths.py, robot/config.py)."""
from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from robot import paths
from robot.config import DEFAULT_CONFIG, REPO_ROOT, Config, default_config_path, load_config
from robot.errors import ConfigError


def _differences(a: dict, b: dict, prefix: str = "") -> list[str]:
    out = []
    for k in a:
        if isinstance(a[k], dict):
            out += _differences(a[k], b[k], f"{prefix}{k}.")
        elif a[k] != b[k]:
            out.append(f"{prefix}{k}: dataclass {a[k]!r}, shipped {b[k]!r}")
    return out


def test_the_dataclass_defaults_are_the_shipped_config():
    shipped = dataclasses.asdict(load_config(DEFAULT_CONFIG))
    defaults = dataclasses.asdict(Config())
    shipped.pop("source"), defaults.pop("source")
    assert _differences(defaults, shipped) == []


def test_the_shipped_config_is_the_repository_file():
    assert DEFAULT_CONFIG.read_bytes() == (REPO_ROOT / "config.yaml").read_bytes()
    assert {p.name for p in (REPO_ROOT / "scenes").glob("*.yaml")} <= {p.name for p in paths.SCENES.glob("*.yaml")}


def test_a_missing_config_file_is_an_error_naming_it(tmp_path):
    with pytest.raises(ConfigError, match=r"nope\.yaml: config file not found") as err:
        load_config(tmp_path / "nope.yaml")
    assert err.value.exit_code == 2 and "\n" not in str(err.value)


def test_a_partial_config_keeps_the_shipped_values(tmp_path):
    f = tmp_path / "mine.yaml"
    f.write_text("grounding:\n  ambiguity_ratio: 0.5\n")
    cfg = load_config(f)
    assert cfg.grounding.ambiguity_ratio == 0.5
    assert cfg.camera == load_config(DEFAULT_CONFIG).camera and cfg.source == str(f)


def test_home_holds_config_caches_and_tasks(tmp_path, monkeypatch):
    monkeypatch.setenv(paths.HOME_ENV, str(tmp_path))
    assert default_config_path() == DEFAULT_CONFIG            # no user config yet: the shipped one
    (tmp_path / "config.yaml").write_text("seed: 7\n")
    assert default_config_path() == tmp_path / "config.yaml" and load_config().seed == 7
    cfg = load_config()
    assert cfg.resolve(cfg.perception.attributes.cache_dir) == tmp_path / ".cache" / "models"
    assert cfg.resolve(cfg.tasks.library) == tmp_path / "tasks.yaml"
    assert cfg.resolve(cfg.language.lexicon) == REPO_ROOT / "assistant" / "language" / "lexicon.yaml"
    assert cfg.resolve("scenes/figure2.yaml").is_file()
    assert cfg.resolve("/abs/x") == Path("/abs/x")


def test_without_home_state_goes_to_the_user_directories(monkeypatch, tmp_path):
    from platformdirs import user_cache_dir, user_data_dir

    monkeypatch.delenv(paths.HOME_ENV, raising=False)
    assert paths.cache_dir() == Path(user_cache_dir("robot-assistant", appauthor=False))
    assert paths.resolve("tasks.yaml") == Path(user_data_dir("robot-assistant", appauthor=False)) / "tasks.yaml"
    assert not str(paths.resolve(".cache/models")).startswith(str(REPO_ROOT))


def test_the_test_suite_keeps_its_state_in_the_repository(config):
    assert paths.home() == REPO_ROOT
    assert config.resolve(config.perception.attributes.cache_dir) == REPO_ROOT / ".cache" / "models"
