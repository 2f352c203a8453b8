"""What the page draws, as plain data: the Kinect image with segment outlines, and the top-down map.

Images go as JPEG data URLs; outlines are convex polygons of each segment's pixels (image
coordinates of the full-size colour image); the map is in world metres (x right, y away from the
robot): the workspace, the perceived objects, the arm base and the camera's field of view on the
floor.
"""
from __future__ import annotations

import base64
import io

import numpy as np

from assistant.dialog.explain import object_json
from perception.records import PerceivedObject, Percept

JPEG_QUALITY = 80
OUTLINE_POINTS = 400          # pixels sampled per segment for its hull


def jpeg_data_url(rgb: np.ndarray, quality: int = JPEG_QUALITY) -> str:
    """An (H, W, 3) uint8 image as a ``data:image/jpeg;base64,...`` URL."""
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb, dtype=np.uint8)).save(buf, format="JPEG", quality=quality)
    return "data:image/jpeg;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def outline(obj: PerceivedObject) -> list[list[int]]:
    """The segment's outline in image pixels: the convex hull of its mask, else its bounding box."""
    x0, y0, x1, y1 = (int(v) for v in obj.bbox)
    box = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
    mask = obj.pixel_mask
    if mask is None or not mask.any():
        return box
    ys, xs = np.nonzero(mask)
    pts = np.stack([xs, ys], axis=1).astype(float)
    if len(pts) > OUTLINE_POINTS:                 # the hull of a spread sample is nearly the same
        keep = np.linspace(0, len(pts) - 1, OUTLINE_POINTS).astype(int)
        extremes = [int(np.argmin(xs)), int(np.argmax(xs)), int(np.argmin(ys)), int(np.argmax(ys))]
        pts = pts[np.unique(np.concatenate([keep, extremes]))]
    try:
        from scipy.spatial import ConvexHull

        hull = ConvexHull(pts)
    except Exception:  # noqa: BLE001 - degenerate (a line of pixels): the box will do
        return box
    return [[int(round(pts[i, 0])), int(round(pts[i, 1]))] for i in hull.vertices]


def workspace_region(kinect, margin: int = 40, height: float = 0.25) -> tuple[int, int, int, int]:
    """The image box (x0, y0, x1, y1) that holds the workspace (and objects up to ``height`` m), 4:3."""
    from robot.body import WORKSPACE_X, WORKSPACE_Y

    k = kinect.intrinsics
    corners = np.array([[x, y, z] for x in WORKSPACE_X for y in WORKSPACE_Y for z in (0.0, height)], float)
    uv = kinect.project(corners)[:, :2]
    x0, y0 = np.floor(uv.min(axis=0)) - margin
    x1, y1 = np.ceil(uv.max(axis=0)) + margin
    w = max(x1 - x0, (y1 - y0) * 4 / 3)              # keep the page's 4:3 frame
    h = w * 3 / 4
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    w, h = min(w, k.width), min(h, k.height)
    x0 = int(np.clip(cx - w / 2, 0, k.width - w))
    y0 = int(np.clip(cy - h / 2, 0, k.height - h))
    return x0, y0, int(x0 + w), int(y0 + h)


def perception_view(rgb: np.ndarray, percept: Percept, seq: int,
                    region: tuple[int, int, int, int] | None = None) -> dict:
    """The perceived image (cut to ``region``) and its objects (outline, top labels with probabilities,
    position); outlines stay in full-image pixels, ``region`` says which part the image shows."""
    objects = []
    for o in percept.objects:
        d = object_json(o)
        d["outline"] = outline(o)
        objects.append(d)
    h, w = rgb.shape[:2]
    x0, y0, x1, y1 = region or (0, 0, w, h)
    return {"seq": seq, "image": jpeg_data_url(rgb[y0:y1, x0:x1]), "width": int(w), "height": int(h),
            "region": [int(x0), int(y0), int(x1), int(y1)], "objects": objects,
            "timing_ms": {k: round(float(v), 1) for k, v in percept.timing_ms.items()}}


def camera_footprint(kinect) -> list[list[float]]:
    """Where the image corners' rays meet the floor (z = 0), world x, y; far rays are cut at 3 m."""
    k = kinect.intrinsics
    pose = np.asarray(kinect.camera_to_base, float)
    eye = pose[:3, 3]
    out = []
    for u, v in ((0, 0), (k.width, 0), (k.width, k.height), (0, k.height)):
        ray = pose[:3, :3] @ np.array([(u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0])
        t = -eye[2] / ray[2] if ray[2] < -1e-6 else 3.0 / max(float(np.linalg.norm(ray)), 1e-6)
        t = min(t, 3.0 / max(float(np.linalg.norm(ray)), 1e-6))
        p = eye + t * ray
        out.append([round(float(p[0]), 3), round(float(p[1]), 3)])
    return out


def map_view(body) -> dict:
    """The fixed parts of the map: workspace, camera position and field of view, the arm base."""
    from robot.body import WORKSPACE_X, WORKSPACE_Y

    out: dict = {"workspace": {"x": list(WORKSPACE_X), "y": list(WORKSPACE_Y)}, "base": [0.0, 0.0],
                 "camera": None, "fov": []}
    if body.kinect is not None:
        eye = np.asarray(body.kinect.camera_to_base, float)[:3, 3]
        out["camera"] = [round(float(eye[0]), 3), round(float(eye[1]), 3)]
        out["fov"] = camera_footprint(body.kinect)
    out["base"] = base_position(body)
    return out


def base_position(body) -> list[float]:
    """The mobile base's x, y (its two prismatic joints' offsets from home)."""
    if body.arm is None:
        return [0.0, 0.0]
    try:
        b = body.arm.current().base
    except Exception:  # noqa: BLE001 - a closed world mid-reload: home
        return [0.0, 0.0]
    return [round(float(b[0]), 3), round(float(b[1]), 3)]
