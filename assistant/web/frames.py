"""Frames while the robot acts: a small colour render from the Kinect's pose, at most ``fps`` a second.

``FrameStreamer.tick`` is the robot body's per-motion-step hook (``RobotBody.on_step``): it
renders only when ``1 / fps`` seconds of wall time have passed since the last frame, so the
simulation is slowed by the renders alone. Rendering never touches the world's random
generator, so a session streamed to a page plays out as the same session unviewed.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from assistant.web.views import base_position, jpeg_data_url
from robot.rgbd import Intrinsics

DEFAULT_FPS = 6.0
SCALE = 0.6                     # of the Kinect's pixels (of the region the page shows)


@dataclass
class FrameStats:
    """How many frames were sent and over how long (for the page's fps and the tests)."""

    frames: int = 0
    first: float | None = None
    last: float | None = None

    def rate(self) -> float:
        if self.first is None or self.last is None or self.last <= self.first or self.frames < 2:
            return 0.0
        return (self.frames - 1) / (self.last - self.first)


class FrameStreamer:
    """Renders the live camera view for ``publish`` (a function taking one server message)."""

    def __init__(self, publish: Callable[[dict], None], fps: float = DEFAULT_FPS, scale: float = SCALE) -> None:
        self.publish = publish
        self.period = 1.0 / fps
        self.scale = scale
        self.body = None
        self.region: tuple[int, int, int, int] | None = None
        self._next = 0.0
        self.stats = FrameStats()

    def attach(self, body, region: tuple[int, int, int, int] | None = None) -> None:
        """Stream from ``body`` (a RobotBody), the part ``region`` of the full image; after every scene load."""
        self.body = body
        self.region = region
        body.on_step = self.tick

    def start(self) -> None:
        """A new action: the next step renders at once, and the rate is counted afresh."""
        self._next = 0.0
        self.stats = FrameStats()

    def tick(self) -> None:
        now = time.perf_counter()
        if now < self._next:
            return
        self._next = now + self.period
        self.send()

    def render(self) -> np.ndarray | None:
        """The current colour image of ``region`` at ``scale`` (None without a scene); an off-centre
        frustum renders only those pixels."""
        body = self.body
        if body is None or body.kinect is None:
            return None
        k = body.kinect.intrinsics
        s = self.scale
        x0, y0, x1, y1 = self.region or (0, 0, k.width, k.height)      # render only the part shown
        small = Intrinsics(int((x1 - x0) * s), int((y1 - y0) * s), k.fx * s, k.fy * s,
                           (k.cx - x0 + 0.5) * s - 0.5, (k.cy - y0 + 0.5) * s - 0.5)
        return body.kinect.preview(small)

    def send(self) -> None:
        rgb = self.render()
        if rgb is None:
            return
        now = time.perf_counter()
        st = self.stats
        st.frames += 1
        st.first = now if st.first is None else st.first
        st.last = now
        self.publish({"type": "frame", "image": jpeg_data_url(rgb, quality=70), "base": base_position(self.body),
                      "n": st.frames, "fps": round(st.rate(), 1)})
