"""The robot's body as the skills, perception and the dialog see it: typed records and protocols.

Four parts, each a small ``typing.Protocol`` a body implements (``robot/sim/`` is the simulator
behind them, ``robot/replay/`` plays a recording; docs/ROBOTS.md says how a real LWA3 + Kinect
or a ROS 2 driver would):

- ``Arm``: joint state, planning (top-down IK verified on a kinematic model), moves along a
  joint path or a straight Cartesian column (optionally guarded), home, stop;
- ``Gripper``: open to a width, close (at the configured force) with a contact report, hold
  and let go, and what the hand senses of the held object (its pose, the force bearing it up);
- ``Camera``: capture an RGB-D ``Frame`` with its intrinsics and pose;
- ``Workcell``: the body's clock and "wait until this object is still".

``WorldTruth`` is the world's true state: tests, evaluation and fault injection only, never
read by the robot's own decisions. Nothing here imports the simulator.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Iterable, Protocol, runtime_checkable

import numpy as np

from robot.config import Config
from robot.rgbd import Frame, Intrinsics

WORKSPACE_X = (-0.30, 0.30)     # object centres, world frame (m): where the cell's objects may be
WORKSPACE_Y = (0.50, 0.92)


# -- records ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class JointTarget:
    """A whole-robot configuration: base offset (x, y) from home and the 7 arm joint angles."""

    base: np.ndarray   # (2,) m
    q: np.ndarray      # (7,) rad


@dataclass(frozen=True)
class Pose:
    """A frame in the world: position (3,) and rotation matrix (3, 3) whose columns are its axes."""

    position: np.ndarray
    rotation: np.ndarray

    @property
    def tilt_deg(self) -> float:
        """Angle between the frame's z axis and straight down (the top-down approach direction)."""
        return math.degrees(math.acos(float(np.clip(-self.rotation[2, 2], -1.0, 1.0))))

    @property
    def yaw(self) -> float:
        """Heading of the frame's x axis (the fingers' closing direction) in the floor plane."""
        return math.atan2(self.rotation[1, 0], self.rotation[0, 0])


@dataclass(frozen=True)
class IKSolution:
    """A verified answer: the configuration and the errors FK measured for it."""

    target: JointTarget
    pose: Pose
    position_error: float      # m
    tilt_deg: float            # gripper axis from vertical
    yaw_error_deg: float       # modulo pi: the parallel gripper is symmetric
    iterations: int
    min_link_z: float          # lowest point of any arm or gripper link (m)


@dataclass(frozen=True)
class GraspReport:
    """Which objects each finger pad touches after closing, and the remaining opening (m).

    Objects are the body's own handles (ints); a real gripper without tactile pads reports the
    one object it closed on (jaws stopped short of closed) on both sides, or nothing."""

    left: frozenset[int]
    right: frozenset[int]
    opening: float

    @property
    def both(self) -> frozenset[int]:
        """Objects touched by both pads (a candidate grasp)."""
        return self.left & self.right

    @property
    def body(self) -> int | None:
        """The one object held between the pads, or None (nothing, or ambiguous)."""
        return next(iter(self.both)) if len(self.both) == 1 else None


@dataclass(frozen=True)
class HoldInfo:
    """What the grasp planner knew about the held object, for placing it again."""

    below_tcp: float        # m from the TCP down to the object's bottom
    radius: float           # m, horizontal radius of its footprint
    label: str = "it"       # how to name it in a sentence ("the red block")
    yaw: float = 0.0        # fingers' closing direction when it was grasped (rad)


# -- protocols -------------------------------------------------------------------------------
class Kinematics(Protocol):
    """A kinematic copy of the robot for checks off the live arm (no motion)."""

    def set(self, base: np.ndarray, q: np.ndarray, fingers: float = 0.0) -> None: ...

    def tcp_pose(self) -> Pose: ...

    def hits_base(self, margin: float = 0.005) -> bool: ...


@runtime_checkable
class Arm(Protocol):
    """The mobile arm: state, verified planning, and capped motion (SimulationError past a cap)."""

    config: Config
    geometry: object                 # robot.lwa3.MobileLWA3Geometry: links, finger stroke, camera mount
    park_q: np.ndarray               # (7,) the parking pose (out of the camera's view)
    model: Kinematics
    on_step: Callable[[], None] | None

    def current(self) -> JointTarget: ...

    def tcp_pose(self) -> Pose: ...

    def base_for(self, xyz, z_top: float | None = None) -> np.ndarray: ...

    def solve_top_down(self, xyz, yaw: float, base=None, seed_q: np.ndarray | None = None) -> IKSolution: ...

    def plan_linear(self, start, end, yaw: float, base, seed_q: np.ndarray) -> list[JointTarget]: ...

    def follow(self, path: list[JointTarget], what: str = "the arm", linear: bool = False,
               max_steps: int | None = None) -> int: ...

    def follow_until(self, path: list[JointTarget], stop: Callable[[], bool], what: str = "the arm",
                     max_steps: int | None = None) -> int: ...

    def home(self) -> None: ...

    def stop(self) -> None: ...


@runtime_checkable
class Gripper(Protocol):
    """The parallel gripper and what it senses of the object it holds."""

    held_body: int | None
    held_info: HoldInfo | None

    def opening(self) -> float: ...

    def open_gripper(self, opening: float | None = None) -> None: ...

    def close_gripper(self) -> GraspReport: ...

    def grasp_report(self) -> GraspReport: ...

    def attach(self, body: int, info: HoldInfo | None = None) -> None: ...

    def release(self) -> None: ...

    def held_position(self, body: int) -> np.ndarray:
        """World xyz of the grasped object (a lift check: did it rise with the hand?)."""
        ...

    def offset_from_palm(self, body: int) -> np.ndarray:
        """The grasped object's position in the palm frame (constant while it is held)."""
        ...

    def support_force(self, body: int) -> float:
        """N pushing the held object up from below (it has touched down): a wrist F/T reading."""
        ...


class Manipulator(Arm, Gripper, Protocol):
    """An arm with its gripper, driven as one (the LWA3 + PG70): what ``SkillContext.arm`` is."""


@runtime_checkable
class Camera(Protocol):
    """An RGB-D camera with known intrinsics and pose in the world (= base) frame."""

    intrinsics: Intrinsics
    camera_to_base: np.ndarray

    def capture(self, rng: np.random.Generator | None = None) -> Frame: ...

    def preview(self, k: Intrinsics) -> np.ndarray | None:
        """A quick colour image at intrinsics ``k`` from the camera's pose (a live view), or None."""
        ...


class Workcell(Protocol):
    """The body's clock (s since it started; simulated time in the simulator) and waits."""

    config: Config
    sim_time: float

    def settle(self, bodies: Iterable[int], max_steps: int | None = None, what: str = "the scene") -> int:
        """Wait (capped) until ``bodies`` are at rest; SimulationError past the cap."""
        ...


class WorldTruth(Protocol):
    """The world's true state: tests, evaluation and fault injection only, never the robot's
    decisions. ``ObjectState`` is robot.state's record."""

    def true_state(self) -> dict: ...

    def holding(self, held_body: int | None) -> str | None:
        """The scene id of the object with handle ``held_body`` (None if none)."""
        ...

    def object_ids(self) -> dict[str, int]:
        """Scene id -> object handle."""
        ...

    def displace(self, scene_id: str, dx: float, dy: float, keep_still: int | None = None) -> None:
        """Push an object aside (an injected fault), then let the scene settle."""
        ...


@dataclass
class Body:
    """One body: its parts, and its truth when it has one (the simulator; a replay has none).
    ``close`` releases whatever the implementation holds (a physics client, files)."""

    workcell: Workcell
    arm: Manipulator
    camera: Camera
    truth: WorldTruth | None = None
    closer: Callable[[], None] | None = None

    def close(self) -> None:
        if self.closer is not None:
            self.closer()
        self.closer = None


class BodyFactory(Protocol):
    """Builds a fresh body for a scene (the simulator builds the spec; a replay ignores it)."""

    def __call__(self, spec) -> Body: ...
