"""Typed, validated configuration loaded from ``config.yaml``: one schema, sections declared by their layers.

Every section is a frozen dataclass; ``load_config`` rejects unknown keys and values of the
wrong type or outside their allowed set, naming the file and the dotted key. Each layer declares
and reads only its own section: ``seed``, ``world``, ``camera`` and ``arm`` are the robot's (here);
the others live next to the code that reads them (perception/settings.py, skills/settings.py,
tasks/settings.py, assistant/{language,grounding,speech}/settings.py, bench/settings.py).

How the bottom layer learns of sections declared above it without importing upward: each one is
an entry point of the group ``robot_assistant.config`` in pyproject.toml (name = the YAML key,
value = the dataclass). :func:`config_class` loads them once, through :func:`register_section`
(which plugins and tests may call too), and assembles one frozen dataclass, a subclass of
:class:`Config`, with a field per section; ``Config()`` builds it with every default. To add a
section: write its dataclass next to its code, add an entry point line, reinstall (``make venv``).

One source of defaults: the shipped ``robot/shipped/config.yaml`` (the repository's top-level
``config.yaml``, which it links to). The dataclass defaults must equal it (a test checks), so a
partial user config gets exactly the shipped values for every key it leaves out. Which file is
read, and where relative paths in it point, is robot/paths.py.
"""
from __future__ import annotations

import dataclasses
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from robot import paths
from robot.plugins import entry_points_of
from robot.errors import ConfigError

REPO_ROOT = paths.PACKAGE_ROOT           # the directory holding the packages (a checkout's root)
DEFAULT_CONFIG = paths.SHIPPED_CONFIG    # the shipped defaults
SECTION_GROUP = "robot_assistant.config"   # entry-point group: name = YAML key, value = "module:Dataclass"


@dataclass(frozen=True)
class WorldConfig:
    time_step: float = 1.0 / 240.0
    gravity: float = -9.81
    settle_max_steps: int = 2400
    settle_speed: float = 0.003          # m/s and rad/s below which a body counts as still
    gui: bool = False


@dataclass(frozen=True)
class CameraConfig:
    width: int = 640
    height: int = 480
    fx: float = 525.0
    fy: float = 525.0
    cx: float = 319.5
    cy: float = 239.5
    near: float = 0.5
    far: float = 4.0
    mount_xyz: list[float] = field(default_factory=lambda: [0.0, 0.05, 1.30])
    look_at: list[float] = field(default_factory=lambda: [0.0, 0.71, 0.0])
    noise: bool = True
    depth_sigma_coeff: float = 1.425e-3  # sigma_z = coeff * z^2 (Khoshelham & Elberink 2012)
    baseline: float = 0.075              # m, for disparity quantisation
    disparity_step: float = 0.125        # px
    render_near: float = 0.2             # m, OpenGL clip planes of the renderer (not the valid range)
    render_far: float = 8.0
    shadows: bool = True                 # TinyRenderer's shadow map
    render: Literal["fast", "full"] = "fast"   # fast: the floor drawn once per view (robot/sim/background.py); full: one pass
    light_direction: list[float] = field(default_factory=lambda: [0.4, -0.5, 1.0])
    glass_dropout: float = 0.15          # fraction of glass pixels with no depth reading


@dataclass(frozen=True)
class ArmConfig:
    """The mobile LWA3: IK tolerances, motion speeds, base placement (robot/arm.py, robot/ik.py)."""

    urdf: str = "robot/urdf/lwa3_mobile.urdf"
    ik_position_tolerance: float = 0.005     # m, every IK answer is verified by FK against this
    ik_angle_tolerance_deg: float = 5.0      # gripper axis from vertical, and yaw error
    ik_max_iterations: int = 100             # DLS iterations per start
    ik_restarts: int = 6                     # seeded random starts after the analytic/current seeds
    ik_damping: float = 0.02
    reach_radius: float = 0.53               # m, shoulder-to-target horizontal distance the base drives to
    joint_speed: float = 1.5                 # rad/s commanded (URDF limit 2.0)
    base_speed: float = 0.3                  # m/s
    finger_force: float = 40.0               # N per finger
    cartesian_step: float = 0.02             # m between IK waypoints of a straight-line segment
    cartesian_speed: float = 0.25            # m/s cap on the TCP along straight-line segments
    motion_tolerance: float = 0.002          # rad (and m for the base) to count a target as reached
    settle_steps: int = 480                  # cap on waiting for a motion or the gripper to finish
    floor_clearance: float = 0.002           # m, lowest allowed point of any arm/gripper link
    park: list[float] = field(default_factory=lambda: [-0.6, 0.5, 0.0, 1.95, 0.0, 0.69, 0.0])


@dataclass(frozen=True)
class Config:
    """The robot layer's part of the config; an instance always is the assembled subclass.

    ``Config(...)`` and :func:`load_config` build :func:`config_class`, which adds one field per
    registered section (``config.speech.min_confidence`` etc.), so ``dataclasses.replace``,
    ``asdict`` and pickling (workers) see every section.
    """

    seed: int = 0
    world: WorldConfig = field(default_factory=WorldConfig)
    camera: CameraConfig = field(default_factory=CameraConfig)
    arm: ArmConfig = field(default_factory=ArmConfig)
    source: str = "<defaults>"           # the file this came from (not a YAML key)

    def __new__(cls, *args: Any, **kwargs: Any) -> "Config":
        return object.__new__(config_class() if cls is Config else cls)

    def __reduce__(self) -> tuple:
        """Pickle by value through :func:`_restore`: the assembled class is rebuilt, never looked up."""
        return _restore, ({f.name: getattr(self, f.name) for f in dataclasses.fields(self)},)

    def __getattr__(self, name: str) -> Any:
        """Only reached for a missing section: say which entry point should have declared it."""
        if name.startswith("__"):
            raise AttributeError(name)
        raise AttributeError(f"the config has no section '{name}'; a section is declared by an entry point of the "
                             f"group '{SECTION_GROUP}' in pyproject.toml (reinstall after adding one: make venv); "
                             f"registered: {', '.join(_section_names())}")

    def resolve(self, relative: str) -> Path:
        """A path from the config (robot/paths.py: ``.cache/...`` in the cache directory, shipped
        data in the package, ``tasks.yaml`` and other state in the user's data directory)."""
        return paths.resolve(relative)


_OWN = frozenset(f.name for f in dataclasses.fields(Config))
_SECTIONS: dict[str, type] = {}          # name -> dataclass, in registration order
_ASSEMBLED: dict[tuple, type] = {}        # registered sections -> their Config subclass
_DISCOVERED = False


def register_section(name: str, schema: type) -> type:
    """Declare the top-level section ``name`` of config.yaml, validated as the frozen dataclass ``schema``.

    Entry points of ``robot_assistant.config`` come through here (so may a plugin's or a test's own
    section); registering the same class twice is a no-op, another class under a taken name is an
    error. Returns ``schema``.
    """
    if not name.isidentifier() or name in _OWN:
        raise ConfigError(f"config section name '{name}' is not usable: use a Python identifier other than "
                          f"{', '.join(sorted(_OWN))} (the robot layer's own keys)")
    params = getattr(schema, "__dataclass_params__", None)
    if params is None or not params.frozen:
        raise ConfigError(f"config section '{name}': {schema!r} must be a frozen dataclass "
                          "(@dataclass(frozen=True)), so a loaded config cannot change under its readers")
    missing = [f.name for f in dataclasses.fields(schema)
               if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
    if missing:
        raise ConfigError(f"config section '{name}': give {', '.join(missing)} defaults equal to the shipped "
                          "config.yaml, so a partial user config still loads")
    known = _SECTIONS.get(name)
    if known is not None and known is not schema:
        raise ConfigError(f"config section '{name}' is declared twice, by {known.__module__}.{known.__qualname__} "
                          f"and {schema.__module__}.{schema.__qualname__}; rename one")
    _SECTIONS[name] = schema
    return schema


def _discover() -> None:
    """Register every ``robot_assistant.config`` entry point once (importing the declaring modules)."""
    global _DISCOVERED
    if _DISCOVERED:
        return
    found = [ep for _, ep in sorted(entry_points_of(SECTION_GROUP).items())]
    if not found:
        raise ConfigError(f"no config sections are declared: the '{SECTION_GROUP}' entry points of "
                          "robot-assistant are missing; install the package (make venv, or pip install -e .)")
    for ep in found:
        try:
            schema = ep.load()
        except (ImportError, AttributeError) as e:
            raise ConfigError(f"config section '{ep.name}': cannot import {ep.value} ({e}); "
                              "reinstall the package (make venv, or pip install -e .)") from None
        register_section(ep.name, schema)
    _DISCOVERED = True


def _section_names() -> list[str]:
    return sorted(_OWN - {"source"}) + list(_SECTIONS)


def config_class() -> type[Config]:
    """The assembled ``Config`` subclass: the robot's fields plus one per registered section."""
    _discover()
    key = tuple(_SECTIONS.items())
    cls = _ASSEMBLED.get(key)
    if cls is None:
        fields = [(name, schema, field(default_factory=schema)) for name, schema in _SECTIONS.items()]
        cls = dataclasses.make_dataclass("Config", fields, bases=(Config,), frozen=True,
                                         namespace={"__doc__": Config.__doc__, "__module__": __name__})
        _ASSEMBLED[key] = cls
    return cls


def _restore(values: dict[str, Any]) -> Config:
    return config_class()(**values)


def _check(value: Any, hint: Any, key: str, src: str) -> Any:
    origin = typing.get_origin(hint)
    if dataclasses.is_dataclass(hint):
        if not isinstance(value, dict):
            raise ConfigError(f"{src}: '{key}' must be a mapping of settings, got {value!r}")
        return _build(hint, value, key, src)
    if origin is Literal:
        allowed = typing.get_args(hint)
        if value not in allowed:
            raise ConfigError(f"{src}: '{key}' is {value!r}; use one of {', '.join(map(str, allowed))}")
        return value
    if origin in (typing.Union, types.UnionType):
        args = typing.get_args(hint)
        if value is None and type(None) in args:
            return None
        return _check(value, next(a for a in args if a is not type(None)), key, src)
    if origin is list:
        (item,) = typing.get_args(hint)
        if not isinstance(value, list):
            raise ConfigError(f"{src}: '{key}' must be a list, got {value!r}")
        return [_check(v, item, f"{key}[{i}]", src) for i, v in enumerate(value)]
    if hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{src}: '{key}' must be true or false, got {value!r}")
        return value
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{src}: '{key}' must be an integer, got {value!r}")
        return value
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{src}: '{key}' must be a number, got {value!r}")
        return float(value)
    if hint is str:
        if not isinstance(value, str):
            raise ConfigError(f"{src}: '{key}' must be a string, got {value!r}")
        return value
    raise ConfigError(f"{src}: '{key}' has an unsupported type {hint!r}")  # pragma: no cover


def _build(cls: type, data: dict, prefix: str, src: str) -> Any:
    hints = typing.get_type_hints(cls)
    names = {f.name for f in dataclasses.fields(cls) if f.name != "source"}
    kwargs: dict[str, Any] = {}
    for key, value in data.items():
        dotted = f"{prefix}.{key}" if prefix else str(key)
        if key not in names:
            raise ConfigError(f"{src}: unknown key '{dotted}'; known keys here: {', '.join(sorted(names))}")
        kwargs[key] = _check(value, hints[key], dotted, src)
    try:
        return cls(**kwargs)
    except ConfigError as e:            # a section's own range check: name the file too
        raise ConfigError(f"{src}: {e}") from None


def default_config_path() -> Path:
    """The config read without ``--config``: the user's (robot/paths.py) if it exists, else the shipped one."""
    user = paths.user_config()
    return user if user.is_file() else DEFAULT_CONFIG


def load_config(path: str | Path | None = None, overrides: dict | None = None) -> Config:
    """Load and validate a config file (default: :func:`default_config_path`).

    A file that was named but does not exist is an error; keys it leaves out get the shipped defaults.
    """
    p = Path(path).expanduser() if path is not None else default_config_path()
    if not p.is_file():
        what = "is a directory" if p.is_dir() else "not found"
        raise ConfigError(f"{p}: config file {what}; give an existing YAML file to --config "
                          f"(a copy of {DEFAULT_CONFIG} is a good start) or leave --config out")
    from robot.yamlio import read_yaml_file       # size, UTF-8, depth and alias limits; one-line errors

    data = read_yaml_file(p, ConfigError, "config file", strict_bools=False, allow_aliases=True)
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"{p}: the top level must be a mapping of sections")
    if overrides:
        data = _merge(data, overrides)
    cfg = _build(config_class(), data, "", str(p))
    return dataclasses.replace(cfg, source=str(p))


def _merge(base: dict, extra: dict) -> dict:
    out = dict(base)
    for k, v in extra.items():
        out[k] = _merge(out.get(k) or {}, v) if isinstance(v, dict) else v
    return out
