"""Contact sheet of the catalogue as the Kinect sees it: ``python -m robot.contact_sheet docs/catalogue.png``.

Rows: the 15 names (default shape, material and a typical color), the block's other shapes and
the box tray, the 15 colors and the 9 materials (on blocks), then one full 640x480 frame of
``scenes/ten_objects.yaml`` with its colour-mapped depth. Close-ups are rendered from the
Kinect's mount with a longer focal length (up to 4x) so that textures are visible.
"""
from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np
import pybullet as p
from PIL import Image, ImageDraw

from robot.catalogue import NAMES
from robot.sim.objects import spawn_object
from robot.config import Config, load_config
from robot.images import depth_colormap
from robot.sim.kinect import Kinect
from robot.materials import COLORS, MATERIALS
from robot.scene import load_scene
from robot.sim.scene import build_scene, clear_scene
from robot.sim.world import World

TILE = 160


def _closeup(world: World, target: tuple[float, float, float], extent: float) -> np.ndarray:
    distance = float(np.linalg.norm(np.array(world.config.camera.mount_xyz) - np.array(target)))
    f = min(2100.0, 0.6 * TILE * distance / max(extent, 1e-3))
    cam = dataclasses.replace(world.config.camera, width=TILE, height=TILE, fx=f, fy=f,
                              cx=(TILE - 1) / 2, cy=(TILE - 1) / 2, look_at=list(target))
    return Kinect(world, cam).capture(noise=False).rgb


def _tiles(world: World, items: list[tuple[str, dict]]) -> list[tuple[str, np.ndarray]]:
    out = []
    for label, kw in items:
        uid = spawn_object(world, position=(0.0, 0.71, 0.0), **kw)
        world.objects = {"x": uid}
        world.settle([uid], max_steps=600)
        lo, hi = (np.array(v) for v in p.getAABB(uid, physicsClientId=world.client))
        out.append((label, _closeup(world, tuple((lo + hi) / 2), float(np.max(hi - lo)))))
        clear_scene(world)
    return out


def _sheet(rows: list[tuple[str, list[tuple[str, np.ndarray]]]], extra: list[tuple[str, np.ndarray]]) -> Image.Image:
    cols = max(len(r[1]) for r in rows)
    cols = min(cols, 8)
    lines = []
    for title, tiles in rows:
        for i in range(0, len(tiles), cols):
            lines.append((title if i == 0 else "", tiles[i:i + cols]))
    label_h, title_h = 16, 18
    width = cols * TILE
    extra_h = max(im.shape[0] for _, im in extra) + label_h if extra else 0
    height = sum((title_h if t else 0) + TILE + label_h for t, _ in lines) + extra_h
    sheet = Image.new("RGB", (max(width, sum(im.shape[1] for _, im in extra)), height), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    y = 0
    for title, tiles in lines:
        if title:
            draw.text((4, y + 2), title, fill=(0, 0, 0))
            y += title_h
        for j, (label, img) in enumerate(tiles):
            sheet.paste(Image.fromarray(img), (j * TILE, y))
            draw.text((j * TILE + 4, y + TILE + 2), label, fill=(0, 0, 0))
        y += TILE + label_h
    x = 0
    for label, img in extra:
        sheet.paste(Image.fromarray(img), (x, y))
        draw.text((x + 4, y + img.shape[0] + 2), label, fill=(0, 0, 0))
        x += img.shape[1]
    return sheet


def render_contact_sheet(config: Config, path: str | Path) -> Path:
    """Render every catalogue name, the block shapes, colors and materials into one PNG."""
    with World(config, gui=False, seed=0) as world:
        names = [(f"{n} ({o.typical_colors[0]}, {o.default_material})",
                  dict(name=n, color=o.typical_colors[0])) for n, o in NAMES.items()]
        shapes = [(f"{n} {s}", dict(name=n, color="blue" if n == "block" else "brown", shape=s))
                  for n, o in NAMES.items() for s in list(o.shapes)[1:]]
        colors = [(c, dict(name="block", color=c, material="plastic")) for c in COLORS]
        mats = [(f"{m}", dict(name="block", color="red" if m != "glass" else "transparent", material=m))
                for m in MATERIALS]
        rows = [("names (default shape)", _tiles(world, names)), ("other shapes", _tiles(world, shapes)),
                ("colors (plastic blocks)", _tiles(world, colors)), ("materials (red blocks; glass transparent)", _tiles(world, mats))]
        build_scene(world, load_scene(config.resolve("scenes/ten_objects.yaml")))
        frame = Kinect(world).capture()
        extra = [(f"Kinect frame, scenes/ten_objects.yaml ({frame.render_ms:.0f} ms render)", frame.rgb),
                 ("depth (noisy, metres, turbo colormap; black = no reading)", depth_colormap(frame.depth))]
    sheet = _sheet(rows, extra)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(path)
    return path


if __name__ == "__main__":
    print(render_contact_sheet(load_config(), sys.argv[1] if len(sys.argv) > 1 else "docs/catalogue.png"))
