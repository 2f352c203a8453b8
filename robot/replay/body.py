"""A recording behind robot.body's protocols: perception, grounding and the dialog run on it.

The camera hands out the recorded frames in order (then keeps handing out the last one: the
scene a recording shows does not change after it ends); the arm reports the joint state and
jaw opening recorded with the frame last captured, and the clock its time. A replay cannot
move: every motion or grasp raises BodyCannotMoveError, so a command is answered with the
reason and nothing is pretended. It has no world truth (``Body.truth`` is None).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable

import numpy as np

from robot import lwa3
from robot.body import Body, GraspReport, HoldInfo, IKSolution, JointTarget, Pose
from robot.config import Config
from robot.errors import BodyCannotMoveError
from robot.replay.recording import RecordedFrame, load_frame, read_manifest
from robot.rgbd import Frame, Intrinsics


class Cursor:
    """Which recorded frame is current; shared by a replay body's parts."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.entries = read_manifest(self.path)
        self.index = -1                      # nothing captured yet: the first frame's state
        self.frames_played = 0

    @property
    def entry(self) -> dict:
        return self.entries[max(self.index, 0)]

    def next(self) -> RecordedFrame:
        """The next recorded frame (the last one again once the recording has ended)."""
        self.index = min(self.index + 1, len(self.entries) - 1)
        self.frames_played += 1
        return load_frame(self.entries[self.index])


def _cannot(what: str, path: Path) -> BodyCannotMoveError:
    return BodyCannotMoveError(f"I can't {what}: this body replays the recording {path} and cannot move "
                               "(run on the simulator, or on a real arm, to act)")


class ReplayCamera:
    """``robot.body.Camera`` playing the recorded frames."""

    def __init__(self, cursor: Cursor) -> None:
        self.cursor = cursor

    @property
    def intrinsics(self) -> Intrinsics:
        return self.cursor.entry["intrinsics"]

    @property
    def camera_to_base(self) -> np.ndarray:
        return self.cursor.entry["camera_to_base"].copy()

    def capture(self, rng: np.random.Generator | None = None) -> Frame:
        """The next recorded frame (``rng`` is unused: the recorded noise is the real one)."""
        return self.cursor.next().frame

    def preview(self, k: Intrinsics) -> np.ndarray | None:
        """The current recorded colour image resampled (nearest pixel) to the intrinsics ``k``."""
        if self.cursor.index < 0:
            return None
        src = load_frame(self.cursor.entry).frame
        s = src.intrinsics
        u = ((np.arange(k.width) - k.cx) / k.fx * s.fx + s.cx).round().astype(int).clip(0, s.width - 1)
        v = ((np.arange(k.height) - k.cy) / k.fy * s.fy + s.cy).round().astype(int).clip(0, s.height - 1)
        return src.rgb[v[:, None], u[None, :]]


class ReplayArm:
    """``robot.body.Manipulator`` reporting the recorded arm state; it cannot plan or move."""

    model = None                              # no kinematic model: nothing is planned on a replay

    def __init__(self, cursor: Cursor, config: Config) -> None:
        self.cursor = cursor
        self.config = config
        self.geometry = lwa3.geometry_for(config)
        self.park_q = np.array(config.arm.park, float)
        self.on_step: Callable[[], None] | None = None
        self.held_body: int | None = None     # a replay holds nothing it could act on
        self.held_info: HoldInfo | None = None

    # -- state (recorded) --------------------------------------------------------------------
    def current(self) -> JointTarget:
        j = self.cursor.entry["joints"]
        return JointTarget(j.base.copy(), j.q.copy())

    def opening(self) -> float:
        return float(self.cursor.entry["opening"])

    def grasp_report(self) -> GraspReport:
        return GraspReport(frozenset(), frozenset(), self.opening())

    # -- everything that plans or moves ------------------------------------------------------
    def tcp_pose(self) -> Pose:
        raise _cannot("compute my hand's pose (no kinematic model on a replay)", self.cursor.path)

    def base_for(self, xyz, z_top: float | None = None) -> np.ndarray:
        raise _cannot("plan a move", self.cursor.path)

    def solve_top_down(self, xyz, yaw: float, base=None, seed_q: np.ndarray | None = None) -> IKSolution:
        raise _cannot("plan a move", self.cursor.path)

    def plan_linear(self, start, end, yaw: float, base, seed_q: np.ndarray) -> list[JointTarget]:
        raise _cannot("plan a move", self.cursor.path)

    def follow(self, path: list[JointTarget], what: str = "the arm", linear: bool = False,
               max_steps: int | None = None) -> int:
        raise _cannot("move", self.cursor.path)

    def follow_until(self, path: list[JointTarget], stop: Callable[[], bool], what: str = "the arm",
                     max_steps: int | None = None) -> int:
        raise _cannot("move", self.cursor.path)

    def home(self) -> None:
        raise _cannot("move", self.cursor.path)

    def stop(self) -> None:
        """Nothing moves on a replay: stopping is always done."""

    def open_gripper(self, opening: float | None = None) -> None:
        raise _cannot("open my gripper", self.cursor.path)

    def close_gripper(self) -> GraspReport:
        raise _cannot("close my gripper", self.cursor.path)

    def attach(self, body: int, info: HoldInfo | None = None) -> None:
        raise _cannot("hold anything", self.cursor.path)

    def release(self) -> None:
        """Nothing is held on a replay."""

    def held_position(self, body: int) -> np.ndarray:
        raise _cannot("sense a held object", self.cursor.path)

    def offset_from_palm(self, body: int) -> np.ndarray:
        raise _cannot("sense a held object", self.cursor.path)

    def support_force(self, body: int) -> float:
        raise _cannot("sense a held object", self.cursor.path)


class ReplayWorkcell:
    """``robot.body.Workcell``: the clock is the recorded time of the frame last captured."""

    def __init__(self, cursor: Cursor, config: Config) -> None:
        self.cursor = cursor
        self.config = config

    @property
    def sim_time(self) -> float:
        return float(self.cursor.entry["time"])

    def settle(self, bodies: Iterable[int], max_steps: int | None = None, what: str = "the scene") -> int:
        """Nothing in a recording moves: settled at once (0 steps)."""
        return 0


def replay_body(config: Config, path: str | Path) -> Body:
    """A fresh replay of the recording at ``path`` from its first frame (RecordingError if bad)."""
    cursor = Cursor(path)
    return Body(workcell=ReplayWorkcell(cursor, config), arm=ReplayArm(cursor, config),
                camera=ReplayCamera(cursor), truth=None)


@dataclass
class ReplayBodyFactory:
    """``robot.body.BodyFactory``: every scene load restarts the recording (the spec is ignored:
    a recording brings its own scene)."""

    config: Config
    path: Path

    def __call__(self, spec=None, on_step: Callable[[], None] | None = None) -> Body:
        body = replay_body(self.config, self.path)
        body.arm.on_step = on_step
        return body
