"""TinyRenderer passes of the simulated Kinect, and the floor behind its frames rendered once.

Why (docs/PERCEPTION.md, "Capture time"): in one 640x480 pass TinyRenderer spends most of its
time on the 6 x 6 m floor, which fills every pixel the objects leave, twice: shading it, and
drawing it into the shadow map (it scans every triangle's bounding box, and the floor's covers
the whole image and the whole shadow map). The floor does not change while the camera and the
light stay put, so ``render_over_floor`` draws it once per camera and light (``floor_background``,
alone in a private client, memoised by everything the pass depends on: a pure function) and
draws the rest each frame without it, laid over that background by depth.

The objects' own pixels need the floor in the shadow map where it lies within a few centimetres
of them (TinyRenderer's depth test has a 5 cm bias; farther floor and no floor look the same), so
the world's ``shadow_floor``, an invisible square under the workspace, stands in for the floor in
that pass: TinyRenderer draws alpha-0 bodies into the shadow map only. The floor and the square
are moved, never removed: they are visual-only bodies, out of the physics.

The frame equals the one-pass frame pixel for pixel (colour, depth and segmentation; held by
tests/robot/test_render_fast.py on benchmark scenes, training views and the dialog's world).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pybullet as p

from robot.errors import SimulationError

AMBIENT, DIFFUSE, SPECULAR = 0.55, 0.55, 0.45   # TinyRenderer light coefficients of every capture
LIGHT_DISTANCE = 4.0                            # m, where the shadow map's light camera stands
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

    def looks_down(self) -> bool:
        """Camera and light both point down: a body parked high above is behind both."""
        forward_z = -self.view[10]          # world z of the GL camera's -z axis (row 2 of R, column-major)
        return forward_z < 0 and self.light_direction[2] > 0


@dataclass(frozen=True)
class RawImage:
    """One pass's buffers: colour, TinyRenderer's non-linear depth (0..1), body uid or -1."""

    rgb: np.ndarray                  # (H, W, 3) uint8
    depth_buffer: np.ndarray         # (H, W) float32
    seg: np.ndarray                  # (H, W) int32


@dataclass(frozen=True)
class FloorSpec:
    """A box floor as pybullet reports it: enough to build the same one in another client."""

    half_extents: tuple[float, ...]
    rgba: tuple[float, ...]
    position: tuple[float, ...]
    orientation: tuple[float, ...]


def render_pass(client: int, v: View) -> RawImage:
    """One TinyRenderer ``getCameraImage`` of every visible body on ``client`` (with the shadow
    map when ``v.shadows``)."""
    _, _, rgba, buf, seg = p.getCameraImage(
        v.width, v.height, list(v.view), list(v.proj),
        shadow=1 if v.shadows else 0, lightDirection=list(v.light_direction),
        lightColor=[1.0, 1.0, 1.0], lightDistance=LIGHT_DISTANCE, lightAmbientCoeff=AMBIENT,
        lightDiffuseCoeff=DIFFUSE, lightSpecularCoeff=SPECULAR,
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
    """The floor alone through view ``v``, rendered in a client of its own (memoised; read-only;
    segmentation 0 on the floor, -1 elsewhere)."""
    from robot.sim.world import make_floor_visual

    client = p.connect(p.DIRECT)
    if client < 0:
        raise SimulationError("could not start a pybullet client for the floor background")
    try:
        uid = make_floor_visual(client, floor.half_extents, floor.rgba)
        p.resetBasePositionAndOrientation(uid, list(floor.position), list(floor.orientation), physicsClientId=client)
        img = render_pass(client, v)
    finally:
        p.disconnect(client)
    seg = np.where(img.seg == uid, np.int32(0), np.int32(-1))
    rgb = np.ascontiguousarray(img.rgb)
    for a in (rgb, img.depth_buffer, seg):
        a.setflags(write=False)
    return RawImage(rgb, img.depth_buffer, seg)


def composite(front: RawImage, back: RawImage, floor_uid: int) -> RawImage:
    """``front`` (every body but the floor) over the floor ``back``: the nearer surface wins, as in
    one pass where the floor is drawn first (an object wins a depth tie)."""
    wins = front.seg >= 0
    wins &= front.depth_buffer <= back.depth_buffer
    rows, cols = np.nonzero(wins)                               # objects cover a few % of the pixels:
    rgb, depth = back.rgb.copy(), back.depth_buffer.copy()     # copy the floor, then write them
    seg = np.where(back.seg == 0, np.int32(floor_uid), np.int32(-1))
    rgb[rows, cols] = front.rgb[rows, cols]
    depth[rows, cols] = front.depth_buffer[rows, cols]
    seg[rows, cols] = front.seg[rows, cols]
    return RawImage(rgb, depth, seg)


def render_over_floor(client: int, floor_visual: int, shadow_floor: int, v: View) -> RawImage | None:
    """The one-pass frame through ``v``, the floor from the memo; None where that does not apply
    (a floor that is not one box, a camera or light that does not point down)."""
    spec = floor_spec(client, floor_visual)
    if spec is None or not v.looks_down():
        return None
    back = floor_background(v, spec)
    parked, _ = p.getBasePositionAndOrientation(shadow_floor, physicsClientId=client)
    p.resetBasePositionAndOrientation(floor_visual, list(parked), list(spec.orientation), physicsClientId=client)
    p.resetBasePositionAndOrientation(shadow_floor, [0, 0, 0], [0, 0, 0, 1], physicsClientId=client)
    try:
        front = render_pass(client, v)
    finally:
        p.resetBasePositionAndOrientation(shadow_floor, list(parked), [0, 0, 0, 1], physicsClientId=client)
        p.resetBasePositionAndOrientation(floor_visual, list(spec.position), list(spec.orientation),
                                          physicsClientId=client)
    return composite(front, back, floor_visual)
