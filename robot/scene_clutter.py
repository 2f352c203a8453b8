"""Cluttered random scenes: up to 20 objects, gaps down to 1 cm, stacks and filled containers.

``clutter_scene(n, seed)`` is ``random_scene``'s dense sibling (the RBT-SCENE-sim-20 benchmark
subset): besides objects on the surface it builds stacks of 2-3 blocks (each block no wider
than the one below it, same yaw, so the stack stands; robot.scene_checks finds no tower that
falls) and open containers (box, bowl) holding 1-2 small objects (the contents must fit by
robot.scene.placements). The surface objects keep ``min_gap`` (1 cm by default) between their
footprints. Everything comes from one seeded generator; every loop is capped and raises
SceneError naming the scene when it runs out. Physical validity in pybullet (settled, nothing
fell) is checked by ``robot.sim.settle_check``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robot.catalogue import NAMES, geometry_key, random_size
from robot.errors import SceneError
from robot.scene import ObjectSpec, SceneSpec, placements, validate_layout
from robot.scene_checks import tower_warnings
from robot.scene_gen import draw_object, layout

CONTAINER_NAMES = ("box", "bowl")                 # open and shallow enough for the camera to see inside
CONTENT_NAMES = ("block", "apple", "orange", "tape")
STACK_SHAPE = "cuboid"                            # flat tops: what a stack of blocks needs
FIT_TRIES = 30                                    # redraws of a stack or a container's contents


@dataclass(frozen=True)
class ClutterOptions:
    """How a cluttered scene is composed (ranges are inclusive, drawn per scene)."""

    min_gap: float = 0.01                         # m between surface footprints
    stacks: tuple[int, int] = (1, 2)              # stacks per scene
    stack_height: tuple[int, int] = (2, 3)        # blocks per stack
    filled: tuple[int, int] = (1, 2)              # containers holding something
    contents: tuple[int, int] = (1, 2)            # objects per filled container
    max_tries: int = 300                          # positions tried per surface object
    restarts: int = 20                            # whole layouts tried


def _between(rng: np.random.Generator, bounds: tuple[int, int]) -> int:
    return int(rng.integers(bounds[0], bounds[1] + 1))


def _pick(rng: np.random.Generator, options) -> str:
    return str(options[int(rng.integers(len(options)))])


def _is_container(name: str) -> bool:
    return NAMES[name].container


def _block(rng: np.random.Generator, oid: str, on: str | None, below: ObjectSpec | None) -> ObjectSpec:
    """A cuboid block; on ``below`` it is no wider or deeper than it and takes its yaw."""
    entry = NAMES["block"]
    size = random_size("block", STACK_SHAPE, rng)
    yaw = round(float(rng.uniform(-90.0, 90.0)), 1)
    if below is not None:
        size = (min(size[0], below.size[0]), min(size[1], below.size[1]), size[2])
        yaw = below.yaw_deg
    return ObjectSpec(oid, "block", _pick(rng, entry.typical_colors), _pick(rng, entry.typical_materials),
                      STACK_SHAPE, size, (0.0, 0.7) if on is None else None, on, yaw)


def _stack(rng: np.random.Generator, ids: list[str], height: int, what: str) -> list[ObjectSpec]:
    """``height`` blocks, the first on the surface, each on the one before; redrawn until no
    tower warning (robot.scene_checks) is left, at most FIT_TRIES times."""
    for _ in range(FIT_TRIES):
        blocks = [_block(rng, ids[0], None, None)]
        for oid in ids[1:]:
            blocks.append(_block(rng, oid, blocks[-1].id, blocks[-1]))
        probe = SceneSpec("ground", 0.4, blocks, what)
        if not tower_warnings(probe, geometry_key, _is_container):
            return blocks
    raise SceneError(f"{what}: no stable stack of {height} blocks in {FIT_TRIES} draws; lower stack_height")


def _content(rng: np.random.Generator, oid: str, box: ObjectSpec) -> ObjectSpec:
    """A small object for ``box``, turned with it (its slot is laid out in the box's frame)."""
    name = _pick(rng, CONTENT_NAMES)
    entry = NAMES[name]
    shape = entry.default_shape if rng.random() < 0.6 else _pick(rng, list(entry.shapes))
    if NAMES[name].shapes[shape].geometry in ("prism", "arch"):
        shape = entry.default_shape                       # keep contents simple to lie flat
    return ObjectSpec(oid, name, _pick(rng, entry.typical_colors), _pick(rng, entry.typical_materials), shape,
                      random_size(name, shape, rng), None, box.id, box.yaw_deg)


def _filled(rng: np.random.Generator, ids: list[str], what: str) -> list[ObjectSpec]:
    """An open container (``ids[0]``) and its contents (the other ids), redrawn until they fit."""
    for _ in range(FIT_TRIES):
        box = draw_object(rng, ids[0], CONTAINER_NAMES, [], max_containers=1)
        box = ObjectSpec(box.id, box.name, box.color, box.material, box.shape, box.size, (0.0, 0.7), None,
                         box.yaw_deg)
        inside = [_content(rng, oid, box) for oid in ids[1:]]
        try:
            placements(SceneSpec("ground", 0.4, [box, *inside], what))
        except SceneError:
            continue                                       # contents too big for this container
        return [box, *inside]
    raise SceneError(f"{what}: {len(ids) - 1} object(s) did not fit in a container in {FIT_TRIES} draws; "
                     "lower ClutterOptions.contents")


def clutter_scene(n: int, seed: int, options: ClutterOptions = ClutterOptions()) -> SceneSpec:
    """``n`` objects (stacks, filled containers, the rest single on the ground), deterministic
    from ``seed``; SceneError when ``n`` is too small for the structure drawn or no layout with
    ``options.min_gap`` is found within the capped attempts."""
    what = f"clutter_scene(n={n}, seed={seed})"
    rng = np.random.default_rng(seed)
    heights = [_between(rng, options.stack_height) for _ in range(_between(rng, options.stacks))]
    counts = [_between(rng, options.contents) for _ in range(_between(rng, options.filled))]
    on_top = sum(h - 1 for h in heights) + sum(counts)
    surface = n - on_top
    if surface < len(heights) + len(counts):
        raise SceneError(f"{what}: {n} objects are too few for {len(heights)} stack(s) of {heights} and "
                         f"{len(counts)} container(s) holding {counts}; ask for at least "
                         f"{on_top + len(heights) + len(counts)} objects or use robot.scene_gen.random_scene")
    ids = iter(f"o{k + 1}" for k in range(n))
    groups: list[list[ObjectSpec]] = []
    for h in heights:
        groups.append(_stack(rng, [next(ids) for _ in range(h)], h, what))
    for c in counts:
        groups.append(_filled(rng, [next(ids) for _ in range(c + 1)], what))
    singles: list[ObjectSpec] = []
    pool = [nm for nm in NAMES if not _is_container(nm)]
    for _ in range(surface - len(groups)):
        singles.append(draw_object(rng, next(ids), pool, singles, max_containers=0))
    ground = [g[0] for g in groups] + singles
    placed = {o.id: o for o in layout(ground, rng, options.min_gap, options.max_tries, options.restarts, what)}
    objects = [placed.get(o.id, o) for g in groups for o in g] + [placed[o.id] for o in singles]
    objects.sort(key=lambda o: int(o.id[1:]))
    spec = SceneSpec("ground", 0.4, objects, f"<clutter_scene n={n} seed={seed}>")
    validate_layout(spec)
    spec.warnings = tower_warnings(spec, geometry_key, _is_container)
    if spec.warnings:                                      # _stack rules these out; a guard, not a path
        raise SceneError(f"{what}: {spec.warnings[0]}")
    return spec


def structure(spec: SceneSpec) -> dict[str, list[list[str]]]:
    """The scene's stacks (ids bottom to top) and filled containers (container id first)."""
    ids = {o.id: o for o in spec.objects}
    above = {o.on: o.id for o in spec.objects if o.on is not None and not _is_container(ids[o.on].name)}
    stacks = []
    for o in spec.objects:
        if o.at is not None and o.id in above:
            chain = [o.id]
            while chain[-1] in above:
                chain.append(above[chain[-1]])
            stacks.append(chain)
    filled = []
    for o in spec.objects:
        inside = [c.id for c in spec.objects if c.on == o.id and _is_container(o.name)]
        if inside:
            filled.append([o.id, *inside])
    return {"stacks": stacks, "filled": filled}
