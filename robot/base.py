"""Where the mobile base drives before the arm works on a spot.

The LWA3's wrist centre can only be 0.408-0.7245 m from its shoulder (elbow limit +-1.97 rad),
too thin a shell for the 0.60 x 0.42 m floor workspace plus a 0.44 m grasp column from one
fixed mount (see robot/lwa3.py). So before each column the base drives (x, y on its prismatic
joints) until the shoulder is straight behind the target at a distance that keeps the wrist
mid-shell at the column's bottom and top; it returns home before the camera looks again.
"""
from __future__ import annotations

import math

import numpy as np

from robot.lwa3 import MobileLWA3Geometry

SHELL_MARGIN = 0.03      # m kept from the inner and outer reach limits


def reach_shell(g: MobileLWA3Geometry) -> tuple[float, float]:
    """(min, max) shoulder-to-wrist-centre distance allowed by the link lengths and elbow limit."""
    a, b = g.d_j2_j3 + g.d_j3_j4, g.d_j4_j5 + g.d_j5_j6
    return math.sqrt(a * a + b * b + 2 * a * b * math.cos(g.pitch_limit)), a + b


def placement(g: MobileLWA3Geometry, lower: np.ndarray, upper: np.ndarray, reach_radius: float,
              xyz, z_top: float | None = None) -> np.ndarray:
    """Base offset (x, y) from home for a top-down visit of ``xyz`` .. ``z_top`` (TCP heights).

    The shoulder goes ``reach_radius`` straight behind the target when both ends of the column
    then lie inside the shell with margin; otherwise at the distance with the largest margin.
    The result is clipped to the base travel, which keeps the base out of the workspace.
    """
    lo = float(xyz[2])
    hi = lo if z_top is None else float(z_top)
    wrist = g.d_j6_j7 + g.d_j7_flange + g.flange_to_tcp - g.shoulder_height
    dz = np.array([lo + wrist, hi + wrist])
    d_min, d_max = reach_shell(g)
    radii = np.arange(0.20, 0.70, 0.005)
    d = np.sqrt(radii[:, None] ** 2 + dz[None, :] ** 2)
    margin = np.minimum(d_max - SHELL_MARGIN - d.max(axis=1), d.min(axis=1) - d_min - SHELL_MARGIN)
    nominal = int(np.argmin(np.abs(radii - reach_radius)))
    r = reach_radius if margin[nominal] >= 0 else float(radii[np.argmax(margin)])
    bxy = np.array([xyz[0] - g.mount_xy[0], xyz[1] - r - g.mount_xy[1]])
    return np.clip(bxy, lower, upper)
