"""Scene-layout checks that must stay fast on large scenes: footprint overlap and tower stability.

``overlapping_pair`` bins footprints' bounding boxes into a uniform grid, so only objects whose
boxes share a cell reach the exact separating-axis test (1,632 objects: milliseconds, not the
minute the all-pairs test took). ``tower_warnings`` states, per stack, why it will fall, by
these rules (warnings, not errors: physics may still hold it for a while):

- the support's top is not flat (apple, orange, pear, banana, bottle neck, bag, triangular
  block): whatever is put on it rolls or slides off;
- the tower is slender: objects are centred on their supports (robot.scene.placements), so the
  centre of mass leaves the base's footprint only when the tower tilts; when the centre of
  mass of everything above the ground object is higher than ``SLENDER_RATIO`` times that
  object's smallest half-width, a tilt of atan(1/SLENDER_RATIO) (~5 degrees) is enough.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

NON_FLAT_TOPS = ("apple", "banana", "ellipsoid", "pear", "prism", "bottle", "bag")
SLENDER_RATIO = 12.0          # measured in pybullet: 5 cm blocks stand 11 high, 12 and more fall


def overlapping_pair(ids: Sequence[str], feet: Sequence[np.ndarray],
                     overlap: Callable[[np.ndarray, np.ndarray], bool]) -> tuple[str, str] | None:
    """A pair (earlier, later in file order) of overlapping footprints, or None; grid-prefiltered,
    so each footprint is tested only against earlier ones whose bounding boxes share a cell."""
    if len(feet) < 2:
        return None
    lo = np.array([f.min(axis=0) for f in feet])
    hi = np.array([f.max(axis=0) for f in feet])
    cell = max(float(np.median(hi - lo)) * 2.0, 1e-3)
    grid: dict[tuple[int, int], list[int]] = {}
    for i in range(len(feet)):
        x0, y0 = np.floor(lo[i] / cell).astype(int)
        x1, y1 = np.floor(hi[i] / cell).astype(int)
        if (x1 - x0 + 1) * (y1 - y0 + 1) > 10_000:      # an absurdly large footprint: test all earlier
            near: set[int] = set(range(i))
        else:
            near = set()
            for gx in range(x0, x1 + 1):
                for gy in range(y0, y1 + 1):
                    bucket = grid.setdefault((gx, gy), [])
                    near.update(bucket)
                    bucket.append(i)
        for j in sorted(near):
            if np.all(lo[i] < hi[j]) and np.all(lo[j] < hi[i]) and overlap(feet[j], feet[i]):
                return ids[j], ids[i]
    return None


def tower_warnings(spec, geometry: Callable[[str, str], str],
                   is_container: Callable[[str], bool]) -> list[str]:
    """One sentence per stack that will fall (see the module rules); ``spec`` is a SceneSpec."""
    ids = {o.id: o for o in spec.objects}
    above: dict[str, str] = {}                 # support id -> the object stacked on it (not in containers)
    for o in spec.objects:
        if o.on is not None and not is_container(ids[o.on].name):
            above[o.on] = o.id
    warnings: list[str] = []
    for base in spec.objects:
        if base.at is None or base.id not in above:
            continue
        chain = [base]
        while chain[-1].id in above:
            chain.append(ids[above[chain[-1].id]])
        sizes = [o.resolved()[2] for o in chain]
        for k, support in enumerate(chain[:-1]):
            geo = geometry(support.name, support.resolved()[1])
            if geo in NON_FLAT_TOPS:
                warnings.append(f"{spec.source}: object {chain[k + 1].id} is on {support.id} (a {support.name}), "
                                f"whose top is not flat: it will roll or slide off; put it on the surface or a block")
                break
        else:
            warning = _balance(spec.source, chain, sizes)
            if warning:
                warnings.append(warning)
    return warnings


def _balance(src: str, chain, sizes) -> str | None:
    """The tilt rule of one stack (objects centred on their supports, mass ~ volume)."""
    base = chain[0]
    masses = [max(s[0] * s[1] * s[2], 1e-9) for s in sizes]
    z_bottom = np.concatenate([[0.0], np.cumsum([s[2] for s in sizes])[:-1]])
    m_above = sum(masses[1:])
    com_z = sum(masses[i] * (z_bottom[i] + sizes[i][2] / 2) for i in range(1, len(chain))) / m_above
    half = min(sizes[0][0], sizes[0][1]) / 2
    if com_z <= SLENDER_RATIO * half:
        return None
    height = sum(s[2] for s in sizes)
    return (f"{src}: the stack of {len(chain)} objects on {base.id} is {height:.2f} m tall on a "
            f"{2 * half:.3f} m base (centre of mass {com_z:.2f} m up, over {SLENDER_RATIO:g} x its half-width): "
            f"a tilt of {math.degrees(math.atan(half / com_z)):.0f} degrees puts the centre of mass outside the "
            "support and it falls; make it lower or put it on a wider base")
