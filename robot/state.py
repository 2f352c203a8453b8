"""Simulator truth about the scene objects, for dialog-script checks and scoring only.

Perception never reads this: it works from the camera's pixels and depth. The relation helpers
decide from axis-aligned bounding boxes with small tolerances (a few millimetres of contact
margin and settling), and from the simulator's contacts where a tilted object's box misleads.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robot.catalogue import NAMES

CONTACT_TOL = 0.012     # m, gap between a bottom and a supporting top still counted as resting on it
OVERHANG_TOL = 0.01     # m, how far a centre may lie outside the supporter's footprint
SUPPORT_NORMAL_Z = 0.7  # a contact whose normal (towards the object) is this close to vertical bears it


@dataclass
class ObjectState:
    """Where one scene object truly is (world frame, metres) and what it is."""

    id: str
    name: str
    color: str
    shape: str
    material: str
    position: np.ndarray        # (3,) centre of the bounding box
    yaw: float                  # radians about z
    aabb_min: np.ndarray        # (3,)
    aabb_max: np.ndarray        # (3,)
    size: tuple[float, float, float]   # catalogue extents (x, y, z) of the object
    surface_z: float = 0.0      # height of the scene's support surface (floor or table top)
    uid: int = -1               # the simulator's body handle
    supported_by: tuple[str, ...] = ()   # scene objects bearing it from below (simulator contacts)

    @property
    def bottom(self) -> float:
        return float(self.aabb_min[2])

    @property
    def top(self) -> float:
        return float(self.aabb_max[2])

    @property
    def container(self) -> bool:
        return NAMES[self.name].container


def _container_box(pos: np.ndarray, yaw: float, size, bottom: float) -> tuple[np.ndarray, np.ndarray]:
    """A container's axis-aligned box from its pose and size: pybullet's AABB of a compound
    collision shape (floor slab + walls) covers only part of it (a 17 x 11 cm bucket measured
    15 x 6 cm), which put objects standing inside its walls "above the rim"."""
    c, s = abs(np.cos(yaw)), abs(np.sin(yaw))
    hx = 0.5 * (size[0] * c + size[1] * s)
    hy = 0.5 * (size[0] * s + size[1] * c)
    return (np.array([pos[0] - hx, pos[1] - hy, bottom]), np.array([pos[0] + hx, pos[1] + hy, bottom + size[2]]))


def _over(a: ObjectState, b: ObjectState, tol: float = OVERHANG_TOL) -> bool:
    """a's centre lies over b's footprint."""
    x, y = a.position[:2]
    return (b.aabb_min[0] - tol <= x <= b.aabb_max[0] + tol) and (b.aabb_min[1] - tol <= y <= b.aabb_max[1] + tol)


def on_top_of(a: ObjectState, b: ObjectState) -> bool:
    """a rests on b's top (stacked), not inside it: its centre over b's footprint, and its bottom
    at b's top or b (not a container: that is ``inside``) bearing it by contact (tilted
    boxes overlap in height)."""
    return a.id != b.id and _over(a, b) and (abs(a.bottom - b.top) <= CONTACT_TOL
                                            or (b.id in a.supported_by and not b.container))


def inside(a: ObjectState, container: ObjectState) -> bool:
    """a is within an open container: centre over its floor, and its bottom below the rim or,
    for a tilted object (whose axis-aligned box reaches below the floor), its centre below it."""
    if a.id == container.id or not container.container or not _over(a, container, tol=0.0):
        return False
    upright = container.bottom - CONTACT_TOL <= a.bottom < container.top - 0.005
    tilted = container.bottom <= a.position[2] < container.top - 0.005
    return upright or tilted


def container_of(a: ObjectState, state: dict[str, ObjectState]) -> str | None:
    """The container ``a`` is in: directly, or resting on a pile that stands in it (a block on a
    block in a bowl is in the bowl) with its centre over the container."""
    cur, seen = a, {a.id}
    for _ in range(len(state)):
        home = next((c.id for c in state.values() if inside(cur, c)), None)
        if home is not None:
            return home if _over(a, state[home], tol=0.0) else None
        support = next((o for o in state.values()           # a container's rim is no pile in it
                        if o.id not in seen and not o.container and on_top_of(cur, o)), None)
        if support is None:
            return None
        seen.add(support.id)
        cur = support
    return None


def in_container(a: ObjectState, container: ObjectState, state: dict[str, ObjectState]) -> bool:
    return container_of(a, state) == container.id


def on_ground(a: ObjectState) -> bool:
    """a stands on the scene's support surface (the floor, or the table top)."""
    return abs(a.bottom - a.surface_z) <= CONTACT_TOL


def moved(before: ObjectState, after: ObjectState, tol: float = 0.01) -> bool:
    """The object moved by more than ``tol`` metres (for ``unchanged: true`` checks)."""
    return float(np.linalg.norm(after.position - before.position)) > tol
