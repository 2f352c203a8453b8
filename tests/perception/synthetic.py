"""Hand-built point sets for segmentation tests: a box's visible surfaces, a block's top face."""
from __future__ import annotations

import numpy as np

STEP = 0.004     # m between synthetic surface points (about a Kinect pixel at the robot's range)


def grid(x0: float, x1: float, y0: float, y1: float, z: float) -> np.ndarray:
    xs, ys = np.meshgrid(np.arange(x0, x1, STEP), np.arange(y0, y1, STEP))
    return np.column_stack([xs.ravel(), ys.ravel(), np.full(xs.size, z)])


def box(w: float = 0.15, d: float = 0.14, h: float = 0.07, cx: float = 0.0, cy: float = 0.0) -> np.ndarray:
    """Floor at 5 mm and the four walls' top rims and inner faces (the parts a camera above sees)."""
    floor = grid(-w / 2 + 0.005, w / 2 - 0.005, -d / 2 + 0.005, d / 2 - 0.005, 0.005)
    walls = []
    xs, ys = np.arange(-w / 2, w / 2, STEP), np.arange(-d / 2, d / 2, STEP)
    for z in np.arange(0.01, h, STEP):
        walls.append(np.column_stack([xs, np.full(len(xs), d / 2), np.full(len(xs), z)]))
        walls += [np.column_stack([np.full(len(ys), x), ys, np.full(len(ys), z)]) for x in (-w / 2, w / 2)]
    return np.vstack([floor, *walls]) + [cx, cy, 0.0]


def block(cx: float, cy: float, side: float = 0.05, top: float = 0.055) -> np.ndarray:
    return grid(cx - side / 2, cx + side / 2, cy - side / 2, cy + side / 2, top)
