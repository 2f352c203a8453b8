"""Procedural textures per material, tinted by the object's color.

One style per material (registry ``TEXTURE_STYLES``): wood grain, brushed metal, fabric weave,
paper fibres, foam speckle, glossy ceramic, glass, natural fruit skin, smooth plastic. Every
image is deterministic for its (material, color) pair and cached as a PNG, then loaded once
per pybullet client. TinyRenderer ignores alpha, so "transparent"/glass is shown by low
saturation, a tint of the floor behind it and bright rim and streak highlights.
"""
from __future__ import annotations

import os
import zlib
from pathlib import Path
from typing import Callable

import numpy as np
import pybullet as p
from PIL import Image

from robot.materials import COLORS, MATERIALS

SIZE = 128
VERSION = 2          # bump when a style changes: cached PNGs are keyed by it
FLOOR_RGB = np.array([158.0, 153.0, 143.0])   # what glass lets through (the floor of robot/world.py)


def _noise(rng: np.random.Generator, cells: int, size: int = SIZE) -> np.ndarray:
    """Smooth value noise in [0, 1] with about ``cells`` blobs per side."""
    grid = rng.random((cells + 1, cells + 1)).astype(np.float32)
    img = Image.fromarray(grid, mode="F").resize((size, size), Image.BICUBIC)
    a = np.asarray(img, dtype=np.float64)
    return (a - a.min()) / max(a.max() - a.min(), 1e-9)


def _coords(size: int = SIZE) -> tuple[np.ndarray, np.ndarray]:
    v, u = np.mgrid[0:size, 0:size] / float(size)
    return u, v


def _grain(base: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    u, v = _coords()
    warp = _noise(rng, 3) * 0.9 + _noise(rng, 10) * 0.12
    rings = 0.5 + 0.5 * np.sin(2 * np.pi * (v * 9.0 + warp))
    fine = rng.standard_normal(SIZE)[None, :] * 0.03          # fibre lines along the grain
    shade = 0.74 + 0.3 * rings ** 4 + fine + 0.05 * _noise(rng, 40)
    return base * shade[..., None]


def _brushed(base: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    u, v = _coords()
    streak = rng.standard_normal(SIZE)[:, None] * 0.07 + rng.standard_normal((SIZE, SIZE)) * 0.02
    band = 0.35 * np.exp(-((v - 0.32) / 0.07) ** 2) + 0.2 * np.exp(-((u - 0.7) / 0.06) ** 2)
    img = base * (0.86 + streak)[..., None] + 255.0 * band[..., None] * 0.6
    return img


def _weave(base: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    u, v = _coords()
    f = 24.0
    warp = np.sin(2 * np.pi * u * f)
    weft = np.sin(2 * np.pi * v * f)
    over = (np.floor(u * f * 2) + np.floor(v * f * 2)) % 2
    thread = np.where(over > 0, np.abs(warp), np.abs(weft))
    shade = 0.62 + 0.38 * thread + 0.05 * rng.standard_normal((SIZE, SIZE))
    return base * shade[..., None]


def _fibres(base: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    shade = 0.93 + 0.07 * _noise(rng, 30) + 0.03 * rng.standard_normal((SIZE, SIZE))
    img = base * shade[..., None]
    for _ in range(60):                       # short dark fibres
        r, c = rng.integers(0, SIZE, 2)
        length = int(rng.integers(4, 12))
        img[r, c:c + length] *= 0.82
    return img


def _speckle(base: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    pores = rng.random((SIZE, SIZE))
    shade = np.where(pores < 0.16, 0.62, 1.0) * np.where(pores > 0.95, 1.12, 1.0)
    shade = shade * (0.9 + 0.1 * _noise(rng, 20))
    return base * shade[..., None]


def _glossy(base: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    u, v = _coords()
    glaze = 1.0 + 0.05 * (_noise(rng, 3) - 0.5)
    spot = 0.55 * np.exp(-(((u - 0.25) / 0.05) ** 2 + ((v - 0.3) / 0.12) ** 2))
    return base * glaze[..., None] + 255.0 * spot[..., None] * 0.7


def _glass(base: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    u, v = _coords()
    grey = base.mean()
    desat = 0.35 * base + 0.65 * grey
    img = 0.45 * desat + 0.55 * FLOOR_RGB
    rim = np.exp(-(v / 0.05) ** 2) + np.exp(-((1 - v) / 0.05) ** 2)
    streak = 0.9 * np.exp(-((u - 0.2) / 0.025) ** 2) + 0.6 * np.exp(-((u - 0.62) / 0.02) ** 2)
    light = np.clip(rim + streak, 0, 1.2)
    return img * (0.95 + 0.05 * _noise(rng, 6))[..., None] + (255.0 - img) * light[..., None] * 0.8


def _skin(base: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    blotch = _noise(rng, 5)
    shade = 0.82 + 0.26 * blotch
    img = base * shade[..., None]
    warm = np.array([1.08, 0.96, 0.7])          # yellowish/darker patches as on real fruit
    mix = (_noise(rng, 8) > 0.7)[..., None] * 0.25
    img = img * (1 - mix) + img * warm * mix
    dots = rng.random((SIZE, SIZE)) < 0.012      # lenticels / pores
    img[dots] = img[dots] * 0.7 + 255.0 * 0.2
    return img


def _smooth(base: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    u, v = _coords()
    shade = 0.96 + 0.06 * (1 - v) + 0.01 * rng.standard_normal((SIZE, SIZE))
    return base * shade[..., None]


TEXTURE_STYLES: dict[str, Callable[[np.ndarray, np.random.Generator], np.ndarray]] = {
    "grain": _grain, "brushed": _brushed, "weave": _weave, "fibres": _fibres, "speckle": _speckle,
    "glossy": _glossy, "glass": _glass, "skin": _skin, "smooth": _smooth,
}


def texture_image(material: str, color: str) -> np.ndarray:
    """(SIZE, SIZE, 3) uint8 texture of ``material`` tinted by ``color``; deterministic."""
    rng = np.random.default_rng(zlib.crc32(f"{material}/{color}".encode()))
    base = np.broadcast_to(np.array(COLORS[color].rgb, dtype=np.float64), (SIZE, SIZE, 3)).copy()
    style = "glass" if color == "transparent" else MATERIALS[material].texture
    img = TEXTURE_STYLES[style](base, rng)
    return np.clip(img, 0, 255).astype(np.uint8)


def texture_file(material: str, color: str, cache_dir: Path) -> Path:
    """The cached PNG of a texture (written atomically on first use)."""
    cache_dir.mkdir(parents=True, exist_ok=True)
    path = cache_dir / f"{material}_{color.replace(' ', '-')}_v{VERSION}.png"
    if not path.exists():
        tmp = path.with_suffix(f".{os.getpid()}.tmp.png")
        Image.fromarray(texture_image(material, color)).save(tmp)
        os.replace(tmp, path)
    return path


def load_texture(world, material: str, color: str) -> int:
    """pybullet texture id for (material, color) in ``world``'s client, loaded once per world."""
    ids: dict[tuple[str, str], int] = world.__dict__.setdefault("texture_ids", {})
    key = (material, color)
    if key not in ids:
        path = texture_file(material, color, world.config.resolve(".cache/textures"))
        ids[key] = p.loadTexture(str(path), physicsClientId=world.client)
    return ids[key]
