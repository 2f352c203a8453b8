"""Where robot-assistant finds its shipped data and keeps its state (caches, task library).

Shipped with the package (read-only): the default config (``robot/shipped/config.yaml``), the
example scenes (``robot/shipped/scenes``), the lexicon, URDFs, bench data, dialog demos.

The user's state lives in the platform's user directories (platformdirs):

| what | default | with ``ROBOT_ASSISTANT_HOME=DIR`` |
|---|---|---|
| user config (optional) | ``user_config_dir/config.yaml`` | ``DIR/config.yaml`` |
| caches (models, speech, textures) | ``user_cache_dir`` | ``DIR/.cache`` |
| task library and other state | ``user_data_dir`` | ``DIR`` |

``ROBOT_ASSISTANT_HOME`` set to a source checkout gives the repository's own layout
(``config.yaml``, ``.cache/models``, ``tasks.yaml``); the Makefile and the tests do that.
"""
from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

APP = "robot-assistant"
HOME_ENV = "ROBOT_ASSISTANT_HOME"

PACKAGE_ROOT = Path(__file__).resolve().parent.parent       # the directory holding the packages
SHIPPED = Path(str(resources.files("robot").joinpath("shipped")))
SHIPPED_CONFIG = SHIPPED / "config.yaml"
SCENES = SHIPPED / "scenes"

# First path parts that name shipped data (or, in a source checkout, its docs and tests).
PACKAGE_PARTS = frozenset({"assistant", "perception", "robot", "skills", "tasks", "bench", "docs", "tests"})


def home() -> Path | None:
    """``$ROBOT_ASSISTANT_HOME`` as an absolute path, or None when it is not set."""
    value = os.environ.get(HOME_ENV, "").strip()
    return Path(value).expanduser().resolve() if value else None


def cache_dir() -> Path:
    """Root of every cache (trained models, speech files, textures)."""
    h = home()
    if h is not None:
        return h / ".cache"
    from platformdirs import user_cache_dir

    return Path(user_cache_dir(APP, appauthor=False))


def data_dir() -> Path:
    """Root of the user's state (task library, speech profiles given by relative path)."""
    h = home()
    if h is not None:
        return h
    from platformdirs import user_data_dir

    return Path(user_data_dir(APP, appauthor=False))


def user_config() -> Path:
    """The user's config file (used when it exists and no ``--config`` is given)."""
    h = home()
    if h is not None:
        return h / "config.yaml"
    from platformdirs import user_config_dir

    return Path(user_config_dir(APP, appauthor=False)) / "config.yaml"


def resolve(relative: str | Path) -> Path:
    """A path from the config: absolute as is; ``.cache/...`` under :func:`cache_dir`;
    ``scenes/...`` in the shipped scenes; a package's files (``assistant/...``, ``bench/...``)
    in the installed package; anything else (``tasks.yaml``) under :func:`data_dir`."""
    p = Path(relative).expanduser()
    if p.is_absolute():
        return p
    head = p.parts[0] if p.parts else ""
    if head == ".cache":
        return cache_dir().joinpath(*p.parts[1:])
    if head == "scenes":
        return SCENES.joinpath(*p.parts[1:])
    if head in PACKAGE_PARTS:
        return PACKAGE_ROOT / p
    return data_dir() / p


def scene_file(value: str | Path) -> Path:
    """A scene argument: an existing file as given, else a shipped scene by name (``figure2``,
    ``figure2.yaml`` or ``scenes/figure2.yaml``); otherwise the path as given (its loader names it)."""
    p = Path(value).expanduser()
    if p.exists():
        return p
    name = p.name if p.suffix else p.name + ".yaml"
    if len(p.parts) == 1 or (len(p.parts) == 2 and p.parts[0] == "scenes"):
        shipped = SCENES / name
        if shipped.is_file():
            return shipped
    return p
