"""Scene files (docs/CONTRACTS.md, schemas/scene.schema.json): parse, validate, save, build.

Everything is validated before anything is spawned, so a bad file never leaves a half-loaded
world: unknown keys or labels, duplicate ids, ``on:`` to a missing id, overlapping footprints
and positions outside the workspace raise SceneError naming the file, the object id and the key
(user values quoted in at most ~80 characters). The file itself is read by robot.yamlio (size,
UTF-8, nesting and alias limits). Stacks that will fall are accepted with a sentence in
``SceneSpec.warnings`` (robot.scene_checks). ``on: X`` stacks on X, or puts the object inside X
when X is an open container (box, bowl, bucket).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from robot.body import WORKSPACE_X, WORKSPACE_Y
from robot.catalogue import NAMES, build_geometry, geometry_key, resolve
from robot.errors import CatalogueError, RobotAssistantError, SceneError
from robot.files import atomic_write
from robot.scene_checks import overlapping_pair, tower_warnings
from robot.yamlio import ContractLoader, clip, clip_text, parse_yaml, read_yaml_file  # noqa: F401 (re-exported)

SURFACES = ("ground", "table")
SCENE_KEYS = ("surface", "table_height", "objects")
OBJECT_KEYS = ("id", "name", "color", "material", "shape", "size", "at", "on", "yaw_deg")
DROP_GAP = 0.0005               # m, spawn gap above the support so nothing starts interpenetrating
MAX_LABEL = 40                  # characters of a label word (name, color, material, shape)
MAX_ID = 64                     # characters of an object id
MAX_OBJECTS = 5000


def yaml_load(text: str) -> Any:
    """Parse contract YAML (scene files, dialog scripts): ``on``/``yes``/``no`` stay strings."""
    return parse_yaml(text)


@dataclass
class ObjectSpec:
    """One object line of a scene file; optional fields stay None (catalogue defaults)."""

    id: str
    name: str
    color: str
    material: str | None = None
    shape: str | None = None
    size: tuple[float, float, float] | None = None
    at: tuple[float, float] | None = None
    on: str | None = None
    yaw_deg: float = 0.0

    def resolved(self) -> tuple[str, str, tuple[float, float, float]]:
        """(material, shape, size) with catalogue defaults filled in."""
        _, material, shape, size = resolve(self.name, self.color, self.material, self.shape, self.size)
        return material, shape, size


@dataclass
class SceneSpec:
    surface: str = "ground"
    table_height: float = 0.4
    objects: list[ObjectSpec] = field(default_factory=list)
    source: str = "<scene>"
    warnings: list[str] = field(default_factory=list)     # e.g. a tower that will fall

    @property
    def surface_z(self) -> float:
        return self.table_height if self.surface == "table" else 0.0

    def by_id(self, object_id: str) -> ObjectSpec:
        return next(o for o in self.objects if o.id == object_id)


def _fail(src: str, msg: str, oid: str | None = None) -> SceneError:
    text = f"{src}: object {clip_text(oid, 40)}: {msg}" if oid is not None else f"{src}: {msg}"
    return SceneError(clip_text(text, 600))


def _numbers(value: Any, n: int, src: str, oid: str, key: str) -> tuple[float, ...]:
    ok = isinstance(value, (list, tuple)) and len(value) == n and all(
        isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value)
    if not ok:
        raise _fail(src, f"'{key}' must be a list of {n} numbers, got {clip(value)}", oid)
    return tuple(float(v) for v in value)


LABEL_ALIASES = {"grey": "gray", "darkgreen": "dark green", "lightblue": "light blue", "clear": "transparent"}


def _label(word: str | None) -> str | None:
    """Canonical spelling of a label: lower case, '_'/'-' as spaces, a few aliases (grey -> gray)."""
    if word is None:
        return None
    w = " ".join(word.strip().lower().replace("_", " ").replace("-", " ").split())
    return LABEL_ALIASES.get(w, w)


def _parse_object(item: Any, index: int, src: str) -> ObjectSpec:
    if not isinstance(item, dict):
        raise _fail(src, f"objects[{index}] must be a mapping with id, name, color and at or on, got {clip(item)}")
    oid = item.get("id")
    if oid is None or isinstance(oid, (dict, list, bool)) or str(oid).strip() == "":
        raise _fail(src, f"objects[{index}] has no 'id'; give every object a unique id such as o{index + 1}")
    oid = str(oid)
    if len(oid) > MAX_ID or any(c.isspace() for c in oid):
        raise _fail(src, f"objects[{index}] id {clip(oid)} must be one word of at most {MAX_ID} characters")
    for key in item:
        if key not in OBJECT_KEYS:
            raise _fail(src, f"unknown key {clip(key, 40)} (known keys: {', '.join(OBJECT_KEYS)})", oid)
    for key in ("name", "color"):
        if key not in item:
            raise _fail(src, f"missing '{key}'", oid)
    for key in ("name", "color", "material", "shape", "on"):
        if key in item and item[key] is not None and not isinstance(item[key], str):
            raise _fail(src, f"'{key}' must be a word, got {clip(item[key])}", oid)
        if key in item and isinstance(item[key], str) and len(item[key]) > (MAX_ID if key == "on" else MAX_LABEL):
            raise _fail(src, f"'{key}' is {len(item[key]):,} characters long ({clip(item[key], 40)}); "
                             "use a catalogue word or an object id", oid)
    if ("at" in item) == ("on" in item):
        raise _fail(src, "give exactly one of 'at: [x, y]' or 'on: <object id>'", oid)
    yaw = item.get("yaw_deg", 0.0)
    if isinstance(yaw, bool) or not isinstance(yaw, (int, float)) or not math.isfinite(yaw):
        raise _fail(src, f"'yaw_deg' must be a number of degrees, got {clip(yaw)}", oid)
    spec = ObjectSpec(
        id=oid, name=_label(item["name"]), color=_label(item["color"]), material=_label(item.get("material")), shape=_label(item.get("shape")),
        size=_numbers(item["size"], 3, src, oid, "size") if item.get("size") is not None else None,
        at=_numbers(item["at"], 2, src, oid, "at") if "at" in item else None,
        on=str(item["on"]) if "on" in item else None, yaw_deg=float(yaw))
    try:
        spec.resolved()
    except CatalogueError as e:
        raise _fail(src, str(e), oid) from None
    return spec


def parse_scene(data: Any, source: str = "<scene>") -> SceneSpec:
    """Validate a scene mapping (as loaded from YAML) into a SceneSpec, or raise SceneError."""
    src = source
    if not isinstance(data, dict):
        raise _fail(src, "a scene must be a mapping with 'surface' and 'objects'")
    for key in data:
        if key not in SCENE_KEYS:
            raise _fail(src, f"unknown key {clip(key, 40)} (known keys: {', '.join(SCENE_KEYS)})")
    surface = data.get("surface", "ground")
    if not isinstance(surface, str) or surface not in SURFACES:
        raise _fail(src, f"unknown surface {clip(surface)} (known: {', '.join(SURFACES)})")
    th = data.get("table_height", 0.4)
    if isinstance(th, bool) or not isinstance(th, (int, float)) or not 0.05 <= th <= 1.0:
        raise _fail(src, f"'table_height' must be a number of metres in [0.05, 1.0], got {clip(th)}")
    items = data.get("objects")
    if not isinstance(items, list):
        raise _fail(src, "'objects' must be a list of objects")
    if len(items) > MAX_OBJECTS:
        raise _fail(src, f"{len(items):,} objects; a scene holds at most {MAX_OBJECTS:,}")
    objects = [_parse_object(it, i, src) for i, it in enumerate(items)]
    spec = SceneSpec(surface, float(th), objects, src)
    validate_layout(spec)
    spec.warnings = tower_warnings(spec, geometry_key, lambda name: NAMES[name].container)
    return spec


ROUND_GEOMETRIES = ("cylinder", "can", "jar", "bottle", "ring", "bowl", "bucket", "cup", "ellipsoid", "apple", "pear")


def footprint(o: ObjectSpec) -> np.ndarray:
    """(K, 2) convex footprint polygon of an object on the surface: an ellipse (16-gon) for
    round objects, else the rotated rectangle of its x, y extents."""
    _, shape, size = o.resolved()
    hx, hy = size[0] / 2, size[1] / 2
    if geometry_key(o.name, shape) in ROUND_GEOMETRIES:
        a = np.linspace(0, 2 * np.pi, 16, endpoint=False)
        k = 1.0 / np.cos(np.pi / 16)          # circumscribe, so the polygon contains the ellipse
        corners = np.column_stack([hx * k * np.cos(a), hy * k * np.sin(a)])
    else:
        corners = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    c, s = math.cos(math.radians(o.yaw_deg)), math.sin(math.radians(o.yaw_deg))
    return corners @ np.array([[c, s], [-s, c]]) + np.asarray(o.at)


def polygons_overlap(a: np.ndarray, b: np.ndarray, tol: float = 1e-6) -> bool:
    """Separating-axis test of two convex polygons (touching does not count)."""
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        axes = np.column_stack([-edges[:, 1], edges[:, 0]])
        axes /= np.linalg.norm(axes, axis=1, keepdims=True)
        pa, pb = a @ axes.T, b @ axes.T
        if np.any((pa.max(axis=0) <= pb.min(axis=0) + tol) | (pb.max(axis=0) <= pa.min(axis=0) + tol)):
            return False
    return True


def validate_layout(spec: SceneSpec) -> None:
    """Ids unique, ``on:`` targets exist without cycles, centres in the workspace, no overlaps."""
    src = spec.source
    ids: dict[str, ObjectSpec] = {}
    for o in spec.objects:
        if o.id in ids:
            raise _fail(src, "duplicate id (every object needs its own id)", o.id)
        ids[o.id] = o
    for o in spec.objects:
        if o.on is not None and o.on not in ids:
            known = ", ".join(list(ids)[:10]) + (", ..." if len(ids) > 10 else "")
            raise _fail(src, f"'on: {clip_text(o.on, 40)}' names no object in this scene (ids: {known})", o.id)
    for o in spec.objects:          # every target exists (checked above), so chains never KeyError
        if o.on is not None:
            seen, cur = {o.id}, o
            while cur.on is not None:
                if cur.on in seen:
                    raise _fail(src, f"'on:' chain loops back to {cur.on}", o.id)
                seen.add(cur.on)
                cur = ids[cur.on]
    stacked = {}
    for o in spec.objects:
        if o.on is not None and not NAMES[ids[o.on].name].container:
            if o.on in stacked:
                raise _fail(src, f"'on: {o.on}' but {stacked[o.on]} is already stacked on {o.on}; "
                                 "only containers hold several objects", o.id)
            stacked[o.on] = o.id
    ground = [o for o in spec.objects if o.at is not None]
    for o in ground:
        x, y = o.at
        if not (WORKSPACE_X[0] - 1e-9 <= x <= WORKSPACE_X[1] + 1e-9 and WORKSPACE_Y[0] - 1e-9 <= y <= WORKSPACE_Y[1] + 1e-9):
            raise _fail(src, f"'at: [{x:g}, {y:g}]' is outside the workspace x in [{WORKSPACE_X[0]}, "
                             f"{WORKSPACE_X[1]}], y in [{WORKSPACE_Y[0]}, {WORKSPACE_Y[1]}]", o.id)
    pair = overlapping_pair([o.id for o in ground], [footprint(o) for o in ground], polygons_overlap)
    if pair is not None:
        raise _fail(src, f"'at' footprint overlaps object {clip_text(pair[1], 40)}; move one of them apart", pair[0])
    placements(spec)          # containers: contents must fit


@dataclass
class Placement:
    """Where an object is spawned: bottom-centre position and yaw (radians)."""

    position: tuple[float, float, float]
    yaw: float


def placements(spec: SceneSpec) -> dict[str, Placement]:
    """Spawn pose of every object (stacks on tops, contents laid out on container floors)."""
    ids = {o.id: o for o in spec.objects}
    out: dict[str, Placement] = {}
    contents: dict[str, list[ObjectSpec]] = {}
    for o in spec.objects:
        if o.on is not None and NAMES[ids[o.on].name].container:
            contents.setdefault(o.on, []).append(o)

    def place(o: ObjectSpec) -> Placement:
        if o.id in out:
            return out[o.id]
        yaw = math.radians(o.yaw_deg)
        if o.at is not None:
            pl = Placement((o.at[0], o.at[1], spec.surface_z + DROP_GAP), yaw)
        else:
            base = ids[o.on]
            bp = place(base)
            _, bshape, bsize = base.resolved()
            if NAMES[base.name].container:
                dx, dy = _slot(spec.source, base, bshape, bsize, contents[base.id], o)
                c, s = math.cos(bp.yaw), math.sin(bp.yaw)
                floor = build_geometry(base.name, bshape, bsize).floor or 0.0
                pl = Placement((bp.position[0] + c * dx - s * dy, bp.position[1] + s * dx + c * dy,
                                bp.position[2] + floor + DROP_GAP), yaw)
            else:
                pl = Placement((bp.position[0], bp.position[1], bp.position[2] + bsize[2] + DROP_GAP), yaw)
        out[o.id] = pl
        return pl

    for o in spec.objects:
        place(o)
    return out


def _slot(src: str, box: ObjectSpec, shape: str, size, items: list[ObjectSpec], item: ObjectSpec) -> tuple[float, float]:
    """Offset of ``item`` among a container's contents: one row along x, then two rows."""
    geo = build_geometry(box.name, shape, size)
    wall = geo.floor or 0.0
    inner_x = size[0] - 2 * wall - 0.004
    inner_y = size[1] - 2 * wall - 0.004
    if box.name == "bowl":
        inner_x, inner_y = 0.7 * size[0], 0.7 * size[1]
    elif box.name == "bucket":
        inner_x, inner_y = 1.6 * size[0] / 2 - 0.01, 1.6 * size[1] / 2 - 0.01
    feet = [it.resolved()[2] for it in items]
    for rows in (1, 2, 3):
        per_row = math.ceil(len(items) / rows)
        row_w = [sum(f[0] for f in feet[r * per_row:(r + 1) * per_row]) + 0.004 * (per_row - 1) for r in range(rows)]
        row_d = [max((f[1] for f in feet[r * per_row:(r + 1) * per_row]), default=0.0) for r in range(rows)]
        if max(row_w) <= inner_x and sum(row_d) + 0.004 * (rows - 1) <= inner_y:
            k = items.index(item)
            r, j = divmod(k, per_row)
            row = feet[r * per_row:(r + 1) * per_row]
            x = -row_w[r] / 2 + sum(f[0] for f in row[:j]) + 0.004 * j + row[j][0] / 2
            y = -(sum(row_d) + 0.004 * (rows - 1)) / 2 + sum(row_d[:r]) + 0.004 * r + row_d[r] / 2
            return x, y
    others = [i.id for i in items if i is not item]
    listed = ", ".join(others[:6]) + (f" and {len(others) - 6} more" if len(others) > 6 else "")
    raise SceneError(f"{src}: object {item.id}: does not fit in {box.name} {box.id} together with "
                     f"{listed}; use a bigger {box.name} or fewer objects")


def read_contract_file(path: str | Path, error: type[RobotAssistantError], what: str) -> Any:
    """Parse a contract YAML file (scene, dialog script) with robot.yamlio's limits; a missing,
    oversized, non-UTF-8, too deep, aliased or malformed file raises ``error`` naming the file."""
    return read_yaml_file(path, error, what)


def load_scene(path: str | Path) -> SceneSpec:
    """Read and validate a scene file."""
    return parse_scene(read_contract_file(path, SceneError, "scene file"), str(path))


def scene_to_dict(spec: SceneSpec) -> dict:
    data: dict[str, Any] = {"surface": spec.surface}
    if spec.surface == "table":
        data["table_height"] = spec.table_height
    data["objects"] = []
    for o in spec.objects:
        d: dict[str, Any] = {"id": o.id, "name": o.name, "color": o.color}
        for key in ("material", "shape"):
            if getattr(o, key) is not None:
                d[key] = getattr(o, key)
        if o.size is not None:
            d["size"] = [round(v, 5) for v in o.size]
        if o.at is not None:
            d["at"] = [round(v, 5) for v in o.at]
        else:
            d["on"] = o.on
        if o.yaw_deg:
            d["yaw_deg"] = round(o.yaw_deg, 3)
        data["objects"].append(d)
    return data


def save_scene(spec: SceneSpec, path: str | Path) -> None:
    """Write ``spec`` as a scene file (atomically)."""
    atomic_write(path, yaml.safe_dump(scene_to_dict(spec), sort_keys=False, default_flow_style=None))
