"""The RGB-D capture records every camera hands to perception: intrinsics and a frame."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from robot.config import CameraConfig


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of the (registered) depth and colour images, in pixels."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    @classmethod
    def from_config(cls, cam: CameraConfig) -> "Intrinsics":
        return cls(cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy)

    def matrix(self) -> np.ndarray:
        """The 3x3 camera matrix K."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])


@dataclass
class Frame:
    """One RGB-D capture. ``segmentation`` and ``body_ids`` are the simulator's truth (scoring
    only): a recorded or real frame has none (an empty segmentation, no ids)."""

    rgb: np.ndarray                  # (H, W, 3) uint8
    depth: np.ndarray                # (H, W) float32 metres along the optical axis, 0 = no reading
    intrinsics: Intrinsics
    camera_to_base: np.ndarray       # (4, 4) optical frame -> world (= base) frame
    segmentation: np.ndarray = field(repr=False)   # (H, W) int32 object handle, -1 = background
    body_ids: dict[int, str] = field(default_factory=dict)  # object handle -> scene object id
    render_ms: float = 0.0

    def points_world(self) -> np.ndarray:
        """(H, W, 3) world-frame points of every pixel (NaN where depth is 0)."""
        k = self.intrinsics
        h, w = self.depth.shape
        u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
        z = self.depth.astype(np.float64)
        pts = np.stack([(u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z], axis=-1)
        out = pts @ self.camera_to_base[:3, :3].T + self.camera_to_base[:3, 3]
        out[z <= 0] = np.nan
        return out

    def mask_of(self, scene_id: str) -> np.ndarray:
        """Boolean pixel mask of a scene object (simulator truth, for scoring)."""
        uids = [u for u, s in self.body_ids.items() if s == scene_id]
        return np.isin(self.segmentation, uids)
