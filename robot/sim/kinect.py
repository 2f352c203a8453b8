"""Kinect v1 RGB-D camera model on top of the mobile base, rendered by pybullet's TinyRenderer.

``Kinect`` is the simulator's ``robot.body.Camera``.

The projection matrix is built from the pinhole intrinsics (fx, fy, cx, cy), so a pixel (u, v)
with metric depth z back-projects as X = (u - cx) z / fx, Y = (v - cy) z / fy, Z = z in the
camera's optical frame (x right, y down, z forward, OpenCV convention). ``Frame.camera_to_base``
maps optical-frame points to the world (= base) frame.

Depth noise follows Khoshelham & Elberink (2012): Gaussian axial noise with
sigma_z = 1.425e-3 z^2 m, then the disparity d = f b / z is quantised to 1/8 px with the 7.5 cm
baseline; readings outside [near, far] are 0 (no reading), as on the real sensor.

The TinyRenderer passes (``camera.render``: ``fast``, the objects over a floor rendered once per
camera and light, or ``full``, one pass of everything; the same pixels) are
robot/sim/background.py.
"""
from __future__ import annotations

import time

import numpy as np
import pybullet as p

from robot.rgbd import Frame, Intrinsics
from robot.config import CameraConfig
from robot.errors import SimulationError
from robot.sim.background import RawImage, View, render_over_floor, render_pass


def look_at_pose(eye: np.ndarray, target: np.ndarray, up: np.ndarray | None = None) -> np.ndarray:
    """4x4 optical-frame -> world transform of a camera at ``eye`` looking at ``target``."""
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    up = np.array([0.0, 0.0, 1.0]) if up is None else np.asarray(up, float)
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, up)
    if np.linalg.norm(x) < 1e-6:      # looking straight down: image up = world +y
        x = np.cross(z, np.array([0.0, 1.0, 0.0]))
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    t = np.eye(4)
    t[:3, 0], t[:3, 1], t[:3, 2], t[:3, 3] = x, y, z, eye
    return t


def projection_matrix(k: Intrinsics, near: float, far: float) -> list[float]:
    """OpenGL projection (column-major, as pybullet wants) equivalent to the pinhole model.

    Pixel centre (u, v) maps to NDC ((2u + 1)/W - 1, 1 - (2v + 1)/H), so cx = (W - 1)/2 is the
    exact image centre.
    """
    w, h = k.width, k.height
    m = np.zeros((4, 4))
    m[0, 0] = 2.0 * k.fx / w
    m[0, 2] = 1.0 - (2.0 * k.cx + 1.0) / w
    m[1, 1] = 2.0 * k.fy / h
    m[1, 2] = (2.0 * k.cy + 1.0) / h - 1.0
    m[2, 2] = -(far + near) / (far - near)
    m[2, 3] = -2.0 * far * near / (far - near)
    m[3, 2] = -1.0
    return m.T.reshape(-1).tolist()


def view_matrix(camera_to_base: np.ndarray) -> list[float]:
    """OpenGL view matrix (column-major) of an optical-frame pose (GL camera: y up, looks -z)."""
    gl_from_optical = np.diag([1.0, -1.0, -1.0, 1.0])
    world_to_gl = gl_from_optical @ np.linalg.inv(camera_to_base)
    return world_to_gl.T.reshape(-1).tolist()


def depth_buffer_to_metres(buf: np.ndarray, near: float, far: float) -> np.ndarray:
    """pybullet's non-linear depth buffer (0..1) to metric optical-axis depth (computed in float64)."""
    b = np.asarray(buf, np.float64)
    return (far * near / (far - (far - near) * b)).astype(np.float32)


def apply_kinect_noise(depth: np.ndarray, cam: CameraConfig, rng: np.random.Generator) -> np.ndarray:
    """Axial Gaussian noise sigma = coeff z^2, then disparity quantised to ``disparity_step`` px.

    One standard normal per valid pixel in row-major order, float32 throughout; computed in place
    on one work array, in the same order of operations as the plain expression (the same values).
    """
    valid = depth > 0
    every = bool(valid.all())
    z = depth.astype(np.float32) if every else depth[valid].astype(np.float32)
    work = rng.standard_normal(z.shape, dtype=np.float32)
    work *= np.float32(cam.depth_sigma_coeff)
    work *= z
    work *= z
    work += z                                            # noisy depth
    fb = np.float32(cam.fx * cam.baseline)
    step = np.float32(cam.disparity_step)
    np.maximum(work, np.float32(1e-3), out=work)
    np.divide(fb, work, out=work)
    work /= step
    np.round(work, out=work)
    work *= step                                         # quantised disparity
    positive = work > 0
    np.maximum(work, np.float32(1e-6), out=work)
    np.divide(fb, work, out=work)
    work[~positive] = 0.0
    if every:
        return work
    out = np.zeros(depth.shape, np.float32)
    out[valid] = work
    return out


class Kinect:
    """A Kinect v1 fixed on the base, pose from ``camera.mount_xyz`` / ``camera.look_at``."""

    def __init__(self, world, camera_config: CameraConfig | None = None) -> None:
        self.world = world
        self.cam = camera_config if camera_config is not None else world.config.camera
        if not (0 < self.cam.render_near < self.cam.near < self.cam.far < self.cam.render_far):
            raise SimulationError("config.yaml: camera needs 0 < render_near < near < far < render_far "
                                  f"(got {self.cam.render_near}, {self.cam.near}, {self.cam.far}, "
                                  f"{self.cam.render_far})")
        self.intrinsics = Intrinsics.from_config(self.cam)
        self.camera_to_base = look_at_pose(np.array(self.cam.mount_xyz), np.array(self.cam.look_at))
        self._view = view_matrix(self.camera_to_base)
        self._proj = projection_matrix(self.intrinsics, self.cam.render_near, self.cam.render_far)
        self._pass = View(self.intrinsics.width, self.intrinsics.height, tuple(self._view), tuple(self._proj),
                          tuple(float(x) for x in self.cam.light_direction), bool(self.cam.shadows))

    def project(self, points_world: np.ndarray) -> np.ndarray:
        """(N, 3) world points -> (N, 3) pixel u, v and optical depth z."""
        pts = np.atleast_2d(np.asarray(points_world, float))
        inv = np.linalg.inv(self.camera_to_base)
        c = pts @ inv[:3, :3].T + inv[:3, 3]
        k = self.intrinsics
        return np.stack([k.fx * c[:, 0] / c[:, 2] + k.cx, k.fy * c[:, 1] / c[:, 2] + k.cy, c[:, 2]], axis=1)

    def capture(self, rng: np.random.Generator | None = None, noise: bool | None = None) -> Frame:
        """Render one RGB-D frame; noise is seeded from ``rng`` (default: the world's rng)."""
        cam, k = self.cam, self.intrinsics
        t0 = time.perf_counter()
        raw = self._render()
        render_ms = (time.perf_counter() - t0) * 1000.0
        depth = depth_buffer_to_metres(raw.depth_buffer, cam.render_near, cam.render_far)
        seg = raw.seg
        rng = self.world.rng if rng is None else rng
        if (cam.noise if noise is None else noise):
            depth = apply_kinect_noise(depth, cam, rng)
            depth = self._glass_dropout(depth, seg, rng)
        depth[(depth < cam.near) | (depth > cam.far)] = 0.0
        objects = getattr(self.world, "objects", {}) or {}
        body_ids = {int(uid): sid for sid, uid in objects.items()}
        return Frame(np.ascontiguousarray(raw.rgb), depth, k, self.camera_to_base.copy(), seg, body_ids, render_ms)

    def _render(self) -> RawImage:
        """``camera.render``: fast (the floor from its memo, robot/sim/background.py) or full (one
        pass); the same pixels either way. A GUI world renders in one pass (no moving floor)."""
        w = self.world
        floor, drawn = getattr(w, "floor", None), getattr(w, "floor_visual", None)
        raw = None
        if self.cam.render == "fast" and drawn is not None and not getattr(w, "gui", False):
            raw = render_over_floor(w.client, drawn, w.shadow_floor, self._pass)
        if raw is None:
            raw = render_pass(w.client, self._pass)
        if drawn is not None:
            raw.seg[raw.seg == drawn] = floor                 # the floor's pixels are the floor body's
        return raw

    def preview(self, k: Intrinsics) -> np.ndarray:
        """A quick colour image (no depth, no noise) at other intrinsics ``k`` from the same pose:
        the browser's live view while the robot acts."""
        _, _, rgba, _, _ = p.getCameraImage(k.width, k.height, self._view,
                                            projection_matrix(k, self.cam.render_near, self.cam.render_far),
                                            renderer=p.ER_TINY_RENDERER, flags=p.ER_NO_SEGMENTATION_MASK,
                                            physicsClientId=self.world.client)
        return np.asarray(rgba, dtype=np.uint8).reshape(k.height, k.width, 4)[:, :, :3]

    def _glass_dropout(self, depth: np.ndarray, seg: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Real Kinects lose part of the depth on glass: drop a seeded fraction of those pixels."""
        glass = [int(u) for u in getattr(self.world, "glass_bodies", ())]
        if not glass or self.cam.glass_dropout <= 0:
            return depth
        draw = rng.random(depth.shape)              # one draw per pixel, glass or not (a stable stream)
        on_glass = seg == glass[0]
        for uid in glass[1:]:
            on_glass |= seg == uid
        depth = depth.copy()
        depth[on_glass & (draw < self.cam.glass_dropout)] = 0.0
        return depth
