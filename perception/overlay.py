"""Paper Fig. 2-like pictures of a Percept: boxes, internal names Obj_1.., top labels; and PLY.

``overlay_image`` draws on the RGB frame (segment pixels tinted, a bounding box per object,
"Obj_k" and its most probable color / material / name); ``write_ply`` saves the segmented
points (world frame, object colours) as an ASCII PLY any viewer opens.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from perception.records import Percept

PALETTE = [(230, 25, 75), (60, 180, 75), (255, 225, 25), (0, 130, 200), (245, 130, 48), (145, 30, 180),
           (70, 240, 240), (240, 50, 230), (210, 245, 60), (250, 190, 212), (0, 128, 128), (170, 110, 40)]


def internal_name(index: int) -> str:
    """The paper's internal object names: Obj_1, Obj_2, ..."""
    return f"Obj_{index + 1}"


def top_label(labels: dict[str, dict[str, float]]) -> str:
    """'red wood block' from the most probable color, material and name."""
    words = [max(labels[k], key=labels[k].get) for k in ("color", "material", "name") if labels.get(k)]
    return " ".join(words)


def overlay_image(rgb: np.ndarray, percept: Percept, scale: int = 2, margin: int | None = 60) -> Image.Image:
    """The frame with one box and caption per object, cropped to the objects plus ``margin``
    pixels (None: whole frame) and upscaled ``scale``x so the captions stay legible."""
    img = rgb.astype(np.float32).copy()
    for o in percept.objects:
        if o.pixel_mask is not None:
            edge = o.pixel_mask & ~_eroded(o.pixel_mask)
            img[edge] = PALETTE[o.segment % len(PALETTE)]
    h, w = rgb.shape[:2]
    ox, oy, ex, ey = 0, 0, w, h
    if margin is not None and percept.objects:
        ox = max(0, min(o.bbox[0] for o in percept.objects) - margin)
        oy = max(0, min(o.bbox[1] for o in percept.objects) - margin)
        ex = min(w, max(o.bbox[2] for o in percept.objects) + margin)
        ey = min(h, max(o.bbox[3] for o in percept.objects) + margin)
    crop = img.clip(0, 255).astype(np.uint8)[oy:ey, ox:ex]
    im = Image.fromarray(crop).resize(((ex - ox) * scale, (ey - oy) * scale), Image.NEAREST)
    draw = ImageDraw.Draw(im)
    font = ImageFont.load_default()
    for o in percept.objects:
        col = PALETTE[o.segment % len(PALETTE)]
        x0, y0, x1, y1 = ((o.bbox[0] - ox) * scale, (o.bbox[1] - oy) * scale,
                          (o.bbox[2] - ox) * scale, (o.bbox[3] - oy) * scale)
        draw.rectangle([x0 - 2, y0 - 2, x1 + 1, y1 + 1], outline=col, width=2)
        text = internal_name(o.segment)
        if o.labels:
            text += ": " + top_label(o.labels)
        tw = draw.textlength(text, font=font)
        ty = max(0, y0 - 14)
        draw.rectangle([x0 - 2, ty, x0 + tw + 2, ty + 12], fill=(0, 0, 0))
        draw.text((x0, ty), text, fill=col, font=font)
    return im


def _eroded(mask: np.ndarray) -> np.ndarray:
    out = mask.copy()
    out[1:] &= mask[:-1]
    out[:-1] &= mask[1:]
    out[:, 1:] &= mask[:, :-1]
    out[:, :-1] &= mask[:, 1:]
    return out


def write_ply(percept: Percept, path: str | Path) -> Path:
    """ASCII PLY of every object's points (world frame) with their RGB colours."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    pts = [o.points for o in percept.objects]
    cols = [o.colors for o in percept.objects]
    P = np.vstack(pts) if pts else np.zeros((0, 3))
    C = np.vstack(cols).astype(np.uint8) if cols else np.zeros((0, 3), np.uint8)
    header = ("ply\nformat ascii 1.0\n"
              f"element vertex {len(P)}\nproperty float x\nproperty float y\nproperty float z\n"
              "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n")
    with open(path, "w") as f:
        f.write(header)
        rows = np.column_stack([P.astype(np.float64), C.astype(np.float64)])
        np.savetxt(f, rows, fmt=["%.4f", "%.4f", "%.4f", "%d", "%d", "%d"])
    return path
