"""PNG writers for camera frames: the RGB image and a colour-mapped depth image."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image


def save_rgb(frame, path: str | Path) -> Path:
    """Write ``frame.rgb`` as a PNG."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.asarray(frame.rgb, np.uint8)).save(path)
    return path


def depth_colormap(depth: np.ndarray, lo: float | None = None, hi: float | None = None) -> np.ndarray:
    """(H, W, 3) uint8 turbo-style colouring of metric depth; 0 (no reading) is black."""
    from matplotlib import colormaps

    d = np.asarray(depth, np.float64)
    valid = d > 0
    if not valid.any():
        return np.zeros(d.shape + (3,), np.uint8)
    lo = float(np.percentile(d[valid], 1)) if lo is None else lo
    hi = float(np.percentile(d[valid], 99)) if hi is None else hi
    t = np.clip((d - lo) / max(hi - lo, 1e-6), 0, 1)
    rgb = (colormaps["turbo"](t)[..., :3] * 255).astype(np.uint8)
    rgb[~valid] = 0
    return rgb


def save_depth_colormap(frame, path: str | Path) -> Path:
    """Write ``frame.depth`` colour-mapped (near blue, far red; no reading black) as a PNG."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(depth_colormap(frame.depth)).save(path)
    return path


def save_depth_mm(frame, path: str | Path) -> Path:
    """Write depth as a 16-bit PNG in millimetres (readable by ``perceive --depth``)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    mm = np.clip(np.round(np.asarray(frame.depth) * 1000.0), 0, 65535).astype(np.uint16)
    Image.fromarray(mm).save(path)
    return path
