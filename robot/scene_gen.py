"""Random scenes of catalogue objects: deterministic per seed, footprints kept apart.

Used for training views and benchmarks. Every object's centre lies in the workspace and the
gap between any two footprint rectangles is at least ``min_gap`` (6 cm by default).
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from robot.catalogue import NAMES, random_size
from robot.errors import SceneError
from robot.materials import COLORS, MATERIALS, SHAPES
from robot.scene import WORKSPACE_X, WORKSPACE_Y, ObjectSpec, SceneSpec, footprint, polygons_overlap, validate_layout


def _points_to_edges(points: np.ndarray, poly: np.ndarray) -> float:
    """Smallest distance from any of ``points`` (K, 2) to the edges of polygon ``poly`` (E, 2)."""
    a = poly
    ab = np.roll(poly, -1, axis=0) - a                               # (E, 2)
    ap = points[:, None, :] - a[None, :, :]                          # (K, E, 2)
    t = np.clip((ap * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12), 0.0, 1.0)
    d = ap - t[..., None] * ab
    return float(np.sqrt((d * d).sum(-1)).min())


def footprint_gap(a: np.ndarray, b: np.ndarray) -> float:
    """Smallest distance between two convex footprint polygons (0 if they overlap)."""
    if polygons_overlap(a, b):
        return 0.0
    return min(_points_to_edges(a, b), _points_to_edges(b, a))


def _clear(foot: np.ndarray, centre: np.ndarray, radius: float, inner: float,
           feet: list[tuple[np.ndarray, np.ndarray, float, float]], min_gap: float) -> bool:
    """Footprint ``foot`` keeps ``min_gap`` to all ``feet`` (circle bounds first, exact test only if needed)."""
    for f, c, r, ri in feet:
        d = float(np.hypot(*(centre - c)))
        if d >= radius + r + min_gap:
            continue
        if d - inner - ri < min_gap or footprint_gap(foot, f) < min_gap:
            return False
    return True


def _pick(rng: np.random.Generator, options: Sequence[str]) -> str:
    return str(options[int(rng.integers(len(options)))])


def random_scene(n: int, seed: int, names: Sequence[str] | None = None, colors: Sequence[str] | None = None,
                 shapes: Sequence[str] | None = None, materials: Sequence[str] | None = None,
                 surface: str = "ground", min_gap: float = 0.06, max_containers: int = 2,
                 max_tries: int = 150, restarts: int = 12) -> SceneSpec:
    """``n`` random catalogue objects on the surface, the same scene for the same arguments.

    ``names`` / ``colors`` / ``shapes`` / ``materials`` restrict the draws (a name keeps only
    the shapes it can take); otherwise colors and materials come from each name's typical ones.
    At most ``max_containers`` open containers (box, bowl, bucket) are drawn when others remain.
    """
    for kind, values, registry in (("name", names, NAMES), ("color", colors, COLORS),
                                   ("shape", shapes, SHAPES), ("material", materials, MATERIALS)):
        for v in values or ():
            if v not in registry:
                raise SceneError(f"random_scene: unknown {kind} '{v}' (known: {', '.join(registry)})")
    rng = np.random.default_rng(seed)
    pool = list(names) if names else list(NAMES)
    if shapes:
        pool = [nm for nm in pool if any(s in NAMES[nm].shapes for s in shapes)]
        if not pool:
            raise SceneError(f"random_scene: no catalogue name takes the shapes {list(shapes)}")
    drawn: list[ObjectSpec] = []
    for k in range(n):
        drawn.append(draw_object(rng, f"o{k + 1}", pool, drawn, colors, shapes, materials, max_containers))
    objects = layout(drawn, rng, min_gap, max_tries, restarts, f"random_scene(n={n}, seed={seed})")
    spec = SceneSpec(surface, 0.4, objects, f"<random_scene n={n} seed={seed}>")
    validate_layout(spec)
    return spec


def draw_object(rng: np.random.Generator, oid: str, pool: Sequence[str], drawn: Sequence[ObjectSpec],
                colors: Sequence[str] | None = None, shapes: Sequence[str] | None = None,
                materials: Sequence[str] | None = None, max_containers: int = 2) -> ObjectSpec:
    """One random catalogue object (not yet placed: ``at`` is (0, 0)); at most ``max_containers``
    open containers among ``drawn`` and it when other names remain."""
    name = _pick(rng, pool)
    if NAMES[name].container and sum(NAMES[o.name].container for o in drawn) >= max_containers:
        others = [nm for nm in pool if not NAMES[nm].container]
        name = _pick(rng, others) if others else name
    entry = NAMES[name]
    shape_opts = [s for s in entry.shapes if not shapes or s in shapes]
    shape = entry.default_shape if (not shapes and rng.random() < 0.6) else _pick(rng, shape_opts)
    color_opts = [c for c in entry.typical_colors if not colors or c in colors] or list(colors or COLORS)
    color = _pick(rng, color_opts)
    mat_opts = [m for m in entry.typical_materials if not materials or m in materials] or list(materials or MATERIALS)
    material = _pick(rng, mat_opts)
    if color == "transparent" and not materials:
        material = "glass" if "glass" in entry.typical_materials else material
    size = random_size(name, shape, rng)
    yaw = round(float(rng.uniform(-90.0, 90.0)), 1)
    return ObjectSpec(oid, name, color, material, shape, size, (0.0, 0.0), None, yaw)


def layout(drawn: Sequence[ObjectSpec], rng: np.random.Generator, min_gap: float, max_tries: int = 150,
           restarts: int = 12, what: str = "random_scene") -> list[ObjectSpec]:
    """``drawn`` placed in the workspace (same order), ``min_gap`` between any two footprints:
    biggest footprints first, ``max_tries`` positions each; a dead end starts the layout again,
    at most ``restarts`` times, then SceneError."""
    n = len(drawn)
    order = sorted(range(n), key=lambda i: -drawn[i].size[0] * drawn[i].size[1])
    for _attempt in range(restarts):
        placed: dict[int, ObjectSpec] = {}
        feet: list[tuple[np.ndarray, np.ndarray, float, float]] = []
        for i in order:
            o = drawn[i]
            radius = 0.5 * math.hypot(o.size[0], o.size[1])       # circumscribed
            inner = 0.5 * min(o.size[0], o.size[1])               # inscribed
            for _ in range(max_tries):
                at = (round(float(rng.uniform(*WORKSPACE_X)), 4), round(float(rng.uniform(*WORKSPACE_Y)), 4))
                cand = ObjectSpec(o.id, o.name, o.color, o.material, o.shape, o.size, at, None, o.yaw_deg)
                foot, centre = footprint(cand), np.array(at)
                if _clear(foot, centre, radius, inner, feet, min_gap):
                    placed[i] = cand
                    feet.append((foot, centre, radius, inner))
                    break
            else:
                break
        if len(placed) == n:
            return [placed[i] for i in range(n)]
    raise SceneError(f"{what}: no room for {n} objects with {min_gap * 100:g} cm between footprints "
                     f"({restarts} layouts of {max_tries} tries per object); ask for fewer or smaller objects")
