"""The object catalogue (paper Table 3): 15 names, each with shapes, materials, colors, sizes.

``NAMES`` is the one registry of object kinds; colors, materials and shapes live in
robot/materials.py. ``robot.sim.objects.spawn_object`` builds a body in a World from (name, color, material,
shape, size): a textured procedural mesh and a collision made of convex parts.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robot.errors import CatalogueError
from robot.geometry import GEOMETRIES, Geometry
from robot.materials import COLORS, MATERIALS, SHAPES

Size = tuple[float, float, float]


@dataclass(frozen=True)
class ShapeSpec:
    """How a name looks in one shape: the geometry builder and its size range (x, y, z metres)."""

    geometry: str          # key of robot.geometry.GEOMETRIES
    default_size: Size
    min_size: Size
    max_size: Size


@dataclass(frozen=True)
class ObjectType:
    """One catalogue name."""

    name: str
    shapes: dict[str, ShapeSpec]          # first entry is the default shape
    default_material: str
    typical_materials: tuple[str, ...]
    typical_colors: tuple[str, ...]
    container: bool = False               # open container things can be put into

    @property
    def default_shape(self) -> str:
        return next(iter(self.shapes))


def _s(geometry: str, default: Size, lo: Size, hi: Size) -> ShapeSpec:
    return ShapeSpec(geometry, default, lo, hi)


_BLOCK_COLORS = ("red", "green", "blue", "yellow", "orange", "purple", "pink", "white", "black",
                 "light blue", "dark green", "brown")

NAMES: dict[str, ObjectType] = {o.name: o for o in [
    ObjectType("apple", {"ellipsoid": _s("apple", (0.060, 0.060, 0.056), (0.052, 0.052, 0.046), (0.066, 0.066, 0.064))},
               "natural", ("natural", "plastic"), ("red", "green", "yellow")),
    ObjectType("bag", {"bag": _s("bag", (0.10, 0.055, 0.08), (0.08, 0.045, 0.06), (0.14, 0.062, 0.11)),
                       "rectangle": _s("cuboid", (0.12, 0.06, 0.02), (0.08, 0.045, 0.01), (0.16, 0.062, 0.03))},
               "fabric", ("fabric", "paper", "plastic"), ("brown", "white", "blue", "red", "pink", "black")),
    ObjectType("banana", {"ellipsoid": _s("banana", (0.16, 0.05, 0.032), (0.13, 0.04, 0.028), (0.19, 0.06, 0.036))},
               "natural", ("natural", "plastic"), ("yellow", "green")),
    ObjectType("block", {"cuboid": _s("cuboid", (0.05, 0.05, 0.05), (0.03, 0.03, 0.025), (0.065, 0.065, 0.08)),
                         "triangular": _s("prism", (0.05, 0.05, 0.045), (0.035, 0.03, 0.025), (0.065, 0.065, 0.07)),
                         "arch": _s("arch", (0.06, 0.045, 0.04), (0.045, 0.03, 0.03), (0.08, 0.065, 0.06)),
                         "cylinder": _s("cylinder", (0.05, 0.05, 0.05), (0.03, 0.03, 0.025), (0.065, 0.065, 0.08)),
                         "rectangle": _s("cuboid", (0.06, 0.045, 0.015), (0.04, 0.03, 0.008), (0.08, 0.065, 0.025)),
                         "circular": _s("cylinder", (0.055, 0.055, 0.015), (0.035, 0.035, 0.008), (0.07, 0.07, 0.025))},
               "wood", ("wood", "plastic", "foam"), _BLOCK_COLORS),
    ObjectType("bottle", {"cylinder": _s("bottle", (0.05, 0.05, 0.15), (0.04, 0.04, 0.11), (0.062, 0.062, 0.19))},
               "plastic", ("plastic", "glass"), ("transparent", "green", "blue", "white", "light blue")),
    ObjectType("bowl", {"bowl": _s("bowl", (0.14, 0.14, 0.06), (0.12, 0.12, 0.045), (0.18, 0.18, 0.08))},
               "ceramic", ("ceramic", "plastic", "metal", "wood"), ("white", "blue", "red", "green", "black", "pink"),
               container=True),
    ObjectType("box", {"cuboid": _s("open_box", (0.15, 0.12, 0.07), (0.12, 0.10, 0.05), (0.22, 0.18, 0.10)),
                       "rectangle": _s("open_box", (0.16, 0.12, 0.03), (0.12, 0.10, 0.02), (0.22, 0.18, 0.04))},
               "paper", ("paper", "wood", "plastic"), ("brown", "white", "red", "blue"), container=True),
    ObjectType("bucket", {"cylinder": _s("bucket", (0.14, 0.14, 0.11), (0.12, 0.12, 0.09), (0.18, 0.18, 0.15))},
               "plastic", ("plastic", "metal"), ("blue", "red", "yellow", "green", "gray", "silver", "orange"),
               container=True),
    ObjectType("can", {"cylinder": _s("can", (0.052, 0.052, 0.09), (0.045, 0.045, 0.06), (0.058, 0.058, 0.12))},
               "metal", ("metal",), ("red", "silver", "blue", "green", "yellow")),
    ObjectType("cup", {"cylinder": _s("cup", (0.058, 0.058, 0.08), (0.05, 0.05, 0.06), (0.065, 0.065, 0.10))},
               "ceramic", ("ceramic", "plastic", "paper", "glass"), ("white", "red", "blue", "yellow", "pink", "transparent")),
    ObjectType("jar", {"cylinder": _s("jar", (0.06, 0.06, 0.075), (0.05, 0.05, 0.055), (0.066, 0.066, 0.10))},
               "glass", ("glass", "plastic"), ("transparent", "white", "brown")),
    ObjectType("mug", {"cylinder": _s("mug", (0.075, 0.055, 0.075), (0.068, 0.05, 0.065), (0.085, 0.062, 0.09))},
               "ceramic", ("ceramic", "metal", "plastic"), ("white", "black", "blue", "red", "gray")),
    ObjectType("orange", {"ellipsoid": _s("ellipsoid", (0.062, 0.062, 0.058), (0.054, 0.054, 0.05), (0.066, 0.066, 0.064))},
               "natural", ("natural", "plastic"), ("orange",)),
    ObjectType("pear", {"ellipsoid": _s("pear", (0.058, 0.058, 0.085), (0.05, 0.05, 0.072), (0.064, 0.064, 0.10))},
               "natural", ("natural", "plastic"), ("green", "yellow", "brown")),
    ObjectType("tape", {"circular": _s("ring", (0.065, 0.065, 0.025), (0.05, 0.05, 0.015), (0.07, 0.07, 0.03))},
               "paper", ("paper", "plastic"), ("white", "yellow", "brown", "silver", "black", "blue")),
]}

CONTAINERS = tuple(n for n, o in NAMES.items() if o.container)

# A shape label a name does not list (a scene may say "a cuboid apple") still builds: the
# generic geometry of that shape, sized from the name's default size.
GENERIC_GEOMETRY = {"arch": "arch", "bag": "bag", "bowl": "bowl", "circular": "cylinder", "cuboid": "cuboid",
                    "cylinder": "cylinder", "ellipsoid": "ellipsoid", "rectangle": "cuboid", "triangular": "prism"}


def shape_spec(name: str, shape: str) -> ShapeSpec:
    """The geometry and size range of ``name`` in ``shape`` (generic for an unlisted shape)."""
    entry = NAMES[name]
    if shape in entry.shapes:
        return entry.shapes[shape]
    base = entry.shapes[entry.default_shape]

    def adapt(size: Size) -> Size:
        x, y, z = size
        if shape in ("circular", "rectangle"):
            z = min(z, 0.3 * max(x, y))
        if shape in ("circular", "cylinder", "ellipsoid", "bowl"):
            x = y = max(x, y) if shape != "ellipsoid" else (x + y) / 2
        return (x, y, z)

    return ShapeSpec(GENERIC_GEOMETRY[shape], adapt(base.default_size), adapt(base.min_size), adapt(base.max_size))


def geometry_key(name: str, shape: str) -> str:
    return shape_spec(name, shape).geometry


def _known(kind: str, value: str, registry: dict) -> None:
    if value not in registry:
        raise CatalogueError(f"unknown {kind} '{value}' (known: {', '.join(registry)})")


def resolve(name: str, color: str, material: str | None = None, shape: str | None = None,
            size: Size | None = None) -> tuple[ObjectType, str, str, Size]:
    """Check labels against the catalogue and fill defaults: (type, material, shape, size)."""
    _known("name", name, NAMES)
    _known("color", color, COLORS)
    entry = NAMES[name]
    material = entry.default_material if material is None else material
    _known("material", material, MATERIALS)
    shape = entry.default_shape if shape is None else shape
    _known("shape", shape, SHAPES)
    if size is None:
        size = shape_spec(name, shape).default_size
    size = tuple(float(v) for v in size)
    if len(size) != 3 or any(not (0.005 <= v <= 0.5) for v in size):
        raise CatalogueError(f"size {list(size)} must be three extents between 0.005 and 0.5 m")
    return entry, material, shape, size


def build_geometry(name: str, shape: str, size: Size) -> Geometry:
    return GEOMETRIES[shape_spec(name, shape).geometry](np.asarray(size, float))


def random_size(name: str, shape: str, rng: np.random.Generator) -> Size:
    """A size drawn uniformly from the catalogue range (seeded)."""
    spec = shape_spec(name, shape)
    lo, hi = np.array(spec.min_size), np.array(spec.max_size)
    if spec.geometry in ("cylinder", "can", "jar", "bottle", "bowl", "bucket", "cup", "ring", "ellipsoid", "apple", "pear"):
        d = rng.uniform(lo[0], hi[0])
        return (round(d, 4), round(d, 4), round(float(rng.uniform(lo[2], hi[2])), 4))
    return tuple(round(float(v), 4) for v in rng.uniform(lo, hi))
