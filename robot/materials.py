"""Attribute vocabularies of the catalogue (paper Table 3): colors, materials and shapes.

One registry per kind, keyed by the label a person says. A color carries its sRGB value; a
material carries how it looks (texture style, specular strength), so that color and material
show in the rendered pixels rather than only in the scene file.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Color:
    """A color label and the sRGB (0-255) it renders with."""

    name: str
    rgb: tuple[int, int, int]


@dataclass(frozen=True)
class Material:
    """A material label and its look: texture style (see robot/textures.py) and highlights."""

    name: str
    texture: str          # style key of robot.textures.TEXTURE_STYLES
    specular: float       # 0..1 strength of specular highlights (pybullet specularColor)
    density: float        # kg/m^3 of the solid, for body masses


@dataclass(frozen=True)
class Shape:
    """A shape label (what a person calls the object's form)."""

    name: str
    description: str


COLORS: dict[str, Color] = {c.name: c for c in [
    Color("red", (200, 28, 32)),
    Color("orange", (245, 125, 20)),
    Color("yellow", (238, 212, 36)),
    Color("green", (70, 190, 60)),
    Color("dark green", (18, 88, 36)),
    Color("blue", (28, 58, 205)),
    Color("light blue", (120, 185, 240)),
    Color("purple", (118, 45, 160)),
    Color("pink", (245, 135, 185)),
    Color("brown", (118, 72, 36)),
    Color("black", (24, 24, 26)),
    Color("white", (242, 242, 236)),
    Color("gray", (118, 118, 120)),
    Color("silver", (196, 200, 208)),
    Color("transparent", (206, 220, 226)),
]}

MATERIALS: dict[str, Material] = {m.name: m for m in [
    Material("ceramic", "glossy", 0.9, 2300.0),
    Material("fabric", "weave", 0.0, 300.0),
    Material("foam", "speckle", 0.0, 60.0),
    Material("glass", "glass", 1.0, 2500.0),
    Material("metal", "brushed", 1.0, 2700.0),
    Material("natural", "skin", 0.25, 900.0),
    Material("paper", "fibres", 0.02, 700.0),
    Material("plastic", "smooth", 0.45, 1000.0),
    Material("wood", "grain", 0.08, 600.0),
]}

SHAPES: dict[str, Shape] = {s.name: s for s in [
    Shape("arch", "a block with a half-round opening underneath"),
    Shape("bag", "a soft pouch, wider at the bottom, crimped at the top"),
    Shape("bowl", "an open round vessel, wider than tall"),
    Shape("circular", "flat and round: a disc or a ring"),
    Shape("cuboid", "six rectangular faces"),
    Shape("cylinder", "round cross-section, straight sides"),
    Shape("ellipsoid", "rounded in every direction (fruit-like)"),
    Shape("rectangle", "flat and rectangular (a thin plate)"),
    Shape("triangular", "a prism with a triangular cross-section"),
]}


def rgb01(color: str) -> tuple[float, float, float]:
    """The color's sRGB in 0..1."""
    r, g, b = COLORS[color].rgb
    return r / 255.0, g / 255.0, b / 255.0
