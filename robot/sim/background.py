"""TinyRenderer passes of the simulated Kinect, and the floor behind its frames rendered once.

Why (docs/PERCEPTION.md, "Capture time"): of a 640x480 capture, TinyRenderer spent about a third
on its shadow map and almost half on shading the 6 x 6 m floor, which fills every pixel the
objects leave and does not change while the camera and the light stay put.

* Shadows. At the Kinect's light (4 m from the origin) pybullet's shadow map darkens every
  surface it covers to ``SHADOW_FACTOR`` of its diffuse and specular light and casts no visible
  shadow: its depth comparison puts a surface in its own shadow (measured: one floor colour over
  the whole frame, with or without objects in front of the light). ``render_pass`` without the
  shadow map folds that factor into the light's coefficients instead, which draws the same
  floor, depth and segmentation; the only pixels that change are object pixels whose shadow-map
  texel holds something farther away (streaks along edges towards the light, 2-3 % of the
  object pixels), which the shadow map had left undarkened.
* The floor. ``floor_background`` renders the world's floor alone in a private client, memoised
  by everything the pass depends on (a pure function: a cached background equals a fresh one);
  ``render_over_floor`` hides the floor, renders the rest and lays it over that background by
  depth. It equals the one-pass render pixel for pixel (tests/robot/test_render_fast.py).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pybullet as p

from robot.errors import SimulationError

AMBIENT, DIFFUSE, SPECULAR = 0.55, 0.55, 0.45   # TinyRenderer light coefficients of every capture
LIGHT_DISTANCE = 4.0                            # m, where the shadow map's light camera stands
SHADOW_FACTOR = 0.8                             # TinyRenderer's share of diffuse + specular in shadow
SEG_OBJECT_BITS = (1 << 24) - 1                 # pybullet packs the link index above the body uid


@dataclass(frozen=True)
class View:
    """What a pass depends on besides the bodies: image size, GL matrices (column-major), light."""

    width: int
    height: int
    view: tuple[float, ...]
    proj: tuple[float, ...]
    light_direction: tuple[float, ...]
    shadows: bool


@dataclass(frozen=True)
class RawImage:
    """One pass's buffers: colour, TinyRenderer's non-linear depth (0..1), body uid or -1."""

    rgb: np.ndarray                  # (H, W, 3) uint8
    depth_buffer: np.ndarray         # (H, W) float32
    seg: np.ndarray                  # (H, W) int32


@dataclass(frozen=True)
class FloorSpec:
    """A floor slab as pybullet reports it: enough to build the same one in another client."""

    half_extents: tuple[float, ...]
    rgba: tuple[float, ...]
    position: tuple[float, ...]
    orientation: tuple[float, ...]


def render_pass(client: int, v: View, shadow_map: bool) -> RawImage:
    """One TinyRenderer ``getCameraImage`` of every visible body on ``client``.

    With ``v.shadows`` and ``shadow_map`` TinyRenderer draws its shadow map (about a third of the
    time); without ``shadow_map`` the shadow factor is folded into the diffuse and specular light.
    """
    fold = SHADOW_FACTOR if v.shadows and not shadow_map else 1.0
    _, _, rgba, buf, seg = p.getCameraImage(
        v.width, v.height, list(v.view), list(v.proj),
        shadow=1 if v.shadows and shadow_map else 0, lightDirection=list(v.light_direction),
        lightColor=[1.0, 1.0, 1.0], lightDistance=LIGHT_DISTANCE, lightAmbientCoeff=AMBIENT,
        lightDiffuseCoeff=DIFFUSE * fold, lightSpecularCoeff=SPECULAR * fold,
        renderer=p.ER_TINY_RENDERER, physicsClientId=client)
    h, w = v.height, v.width
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3]
    seg = np.asarray(seg, dtype=np.int32).reshape(h, w)
    return RawImage(rgb, np.asarray(buf, dtype=np.float32).reshape(h, w),
                    np.where(seg < 0, np.int32(-1), seg & np.int32(SEG_OBJECT_BITS)))


def floor_spec(client: int, uid: int) -> FloorSpec | None:
    """The floor body ``uid`` as a FloorSpec; None unless it is one box (then it is drawn as is)."""
    shapes = p.getVisualShapeData(uid, physicsClientId=client)
    if len(shapes) != 1 or shapes[0][2] != p.GEOM_BOX or any(shapes[0][5]) or tuple(shapes[0][6]) != (0, 0, 0, 1):
        return None
    pos, orn = p.getBasePositionAndOrientation(uid, physicsClientId=client)
    return FloorSpec(tuple(d / 2 for d in shapes[0][3]), tuple(shapes[0][7]), tuple(pos), tuple(orn))


@functools.lru_cache(maxsize=4)
def floor_background(v: View, floor: FloorSpec) -> RawImage:
    """The floor alone through view ``v``, rendered in a client of its own (memoised; read-only)."""
    from robot.sim.world import make_floor

    client = p.connect(p.DIRECT)
    if client < 0:
        raise SimulationError("could not start a pybullet client for the floor background")
    try:
        uid = make_floor(client, floor.half_extents, floor.rgba)
        p.resetBasePositionAndOrientation(uid, list(floor.position), list(floor.orientation), physicsClientId=client)
        img = render_pass(client, v, shadow_map=False)
    finally:
        p.disconnect(client)
    seg = np.where(img.seg == uid, np.int32(0), np.int32(-1))      # 0: floor, whoever's uid it has
    for a in (img.rgb, img.depth_buffer, seg):
        a.setflags(write=False)
    return RawImage(img.rgb, img.depth_buffer, seg)


def composite(front: RawImage, back: RawImage, floor_uid: int) -> RawImage:
    """``front`` (every body but the floor) over the floor ``back``: the nearer surface wins, as in
    one pass where the floor is drawn first (an object wins a depth tie)."""
    wins = front.seg >= 0
    wins &= front.depth_buffer <= back.depth_buffer
    rgb, depth = back.rgb.copy(), back.depth_buffer.copy()     # objects cover a few % of the pixels:
    seg = np.where(back.seg == 0, np.int32(floor_uid), np.int32(-1))
    rgb[wins] = front.rgb[wins]                                 # copy the floor, then write them
    depth[wins] = front.depth_buffer[wins]
    seg[wins] = front.seg[wins]
    return RawImage(rgb, depth, seg)


def render_over_floor(client: int, floor_uid: int, v: View) -> RawImage:
    """The frame of ``render_pass(client, v, shadow_map=False)``, with the floor from the memo."""
    spec = floor_spec(client, floor_uid)
    if spec is None or spec.rgba[3] == 0:
        return render_pass(client, v, shadow_map=False)
    back = floor_background(v, spec)
    p.changeVisualShape(floor_uid, -1, rgbaColor=[*spec.rgba[:3], 0.0], physicsClientId=client)   # TinyRenderer skips it
    try:
        front = render_pass(client, v, shadow_map=False)
    finally:
        p.changeVisualShape(floor_uid, -1, rgbaColor=list(spec.rgba), physicsClientId=client)
    return composite(front, back, floor_uid)
