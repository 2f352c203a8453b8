"""The mobile LWA3 + PG70 in a World: verified top-down IK, velocity-limited motion, grasping.

``Arm`` is the simulator's ``robot.body.Manipulator`` (the Arm and Gripper protocols in one).

Every motion is planned (IK verified by forward kinematics) before anything moves, follows a
joint-space trajectory at the joint and base speed limits under position control, and is
capped: a target not reached within ``arm.settle_steps`` raises SimulationError.

Holding: once BOTH finger pads touch the same body, ``attach(body)`` adds a pybullet fixed
constraint between the palm and that body at their current relative pose, so the object cannot
slip out while the arm moves fast (the fingers keep squeezing as well); ``release()`` removes it
before the fingers open. Grasp success itself is decided by the caller from the finger contacts
of ``close_gripper()`` and the measured lift of the body, never assumed.
"""
from __future__ import annotations

import math
import tempfile
import weakref
from pathlib import Path
from typing import Callable, Iterator

import numpy as np
import pybullet as p

from robot import lwa3
from robot.base import placement as base_placement
from robot.config import Config
from robot.errors import ConfigError, SimulationError, UnreachableError
from robot.body import GraspReport, HoldInfo, IKSolution, JointTarget, Pose
from robot.ik import KinematicModel, TopDownIK
from robot.lwa3 import geometry_for
from robot.sim.world import World


class Arm:
    """Loads base + arm + gripper on ``world.client`` and moves them."""

    def __init__(self, world: World, config: Config) -> None:
        self.world = world
        self.config = config
        self.cfg = config.arm
        self.client = world.client
        self.geometry = geometry_for(config)
        self.urdf = self._urdf_path()
        self.uid = p.loadURDF(str(self.urdf), useFixedBase=True, flags=p.URDF_USE_INERTIA_FROM_FILE,
                              physicsClientId=self.client)
        self.model = KinematicModel(self.urdf, self.geometry)
        weakref.finalize(self, self.model.close)      # the private client goes when the Arm does
        self.ik = TopDownIK(self.model, self.cfg, config.seed)
        m = self.model
        self.arm_joints, self.base_joints, self.finger_joints = m.arm, m.base, m.fingers
        self.palm = m.link_index[lwa3.PALM_LINK]
        self.tcp = m.tcp
        self.finger_links = tuple(m.link_index[n] for n in lwa3.FINGER_LINKS)
        self.efforts = np.array(self.geometry.efforts)
        for f in self.finger_links:
            p.changeDynamics(self.uid, f, lateralFriction=1.2, spinningFriction=0.02, frictionAnchor=1,
                             physicsClientId=self.client)
        # the two fingers move as one (PG70: one drive, mirrored jaws); without this coupling the
        # jaws drift together along the closing axis and push a squeezed object across the floor
        gear = p.createConstraint(self.uid, self.finger_joints[0], self.uid, self.finger_joints[1], p.JOINT_GEAR,
                                  [1, 0, 0], [0, 0, 0], [0, 0, 0], physicsClientId=self.client)
        p.changeConstraint(gear, gearRatio=-1, erp=0.1, maxForce=100, physicsClientId=self.client)
        self.park_q = np.array(self.cfg.park, float)
        if self.park_q.shape != (7,):
            raise ConfigError(f"{config.source}: 'arm.park' must list 7 joint angles, got {len(self.park_q)}")
        self._constraint: int | None = None
        self.held_body: int | None = None
        self.held_info: HoldInfo | None = None
        self._finger_target = self.geometry.finger_stroke
        self.on_step: Callable[[], None] | None = None     # optional: called after every motion step (a viewer)
        self._reset(JointTarget(np.zeros(2), self.park_q), self.geometry.finger_stroke)

    # -- set-up ------------------------------------------------------------------------------
    def _urdf_path(self) -> Path:
        if self.geometry == lwa3.MobileLWA3Geometry():
            return self.config.resolve(self.cfg.urdf)
        out = Path(tempfile.mkdtemp(prefix="lwa3_")) / "lwa3_mobile.urdf"
        return lwa3.write_urdf(out, self.geometry)

    def _reset(self, target: JointTarget, fingers: float) -> None:
        for j, v in zip(self.base_joints, target.base):
            p.resetJointState(self.uid, j, v, physicsClientId=self.client)
        for j, v in zip(self.arm_joints, target.q):
            p.resetJointState(self.uid, j, v, physicsClientId=self.client)
        for j in self.finger_joints:
            p.resetJointState(self.uid, j, fingers, physicsClientId=self.client)
        self._command(target)
        self._command_fingers(fingers)

    def close(self) -> None:
        """Close the private kinematics client (the robot body lives and dies with the world)."""
        self.model.close()

    def _step(self) -> None:
        """One simulation step of a motion, then the optional ``on_step`` hook."""
        self.world.step()
        if self.on_step is not None:
            self.on_step()

    # -- state -------------------------------------------------------------------------------
    def current(self) -> JointTarget:
        """Measured base offset and arm joint angles."""
        st = p.getJointStates(self.uid, self.base_joints + self.arm_joints, physicsClientId=self.client)
        v = np.array([s[0] for s in st])
        return JointTarget(v[:2], v[2:])

    def tcp_pose(self) -> Pose:
        st = p.getLinkState(self.uid, self.tcp, computeForwardKinematics=True, physicsClientId=self.client)
        rot = np.array(p.getMatrixFromQuaternion(st[5], physicsClientId=self.client)).reshape(3, 3)
        return Pose(np.array(st[4]), rot)

    def opening(self) -> float:
        st = p.getJointStates(self.uid, self.finger_joints, physicsClientId=self.client)
        return float(sum(s[0] for s in st))

    def fk(self, q: np.ndarray, base: np.ndarray | None = None) -> Pose:
        """TCP pose for arm angles ``q`` (and base offset, default: where the base is now)."""
        b = self.current().base if base is None else np.asarray(base, float)
        self.model.set(b, np.asarray(q, float))
        return self.model.tcp_pose()

    # -- planning (no motion) ----------------------------------------------------------------
    def base_for(self, xyz, z_top: float | None = None) -> np.ndarray:
        """Base offset for a top-down visit of the column ``xyz``..``z_top`` (see robot/base.py)."""
        return base_placement(self.geometry, self.model.base_lower, self.model.base_upper,
                              self.cfg.reach_radius, xyz, z_top)

    def solve_top_down(self, xyz, yaw: float, base=None, seed_q: np.ndarray | None = None) -> IKSolution:
        """A verified configuration with the TCP at ``xyz``, gripper pointing down, closing along ``yaw``."""
        b = self.base_for(xyz) if base is None else np.asarray(base, float)
        return self.ik.solve(xyz, yaw, b, self.current().q if seed_q is None else seed_q)

    def plan_linear(self, start, end, yaw: float, base, seed_q: np.ndarray) -> list[JointTarget]:
        """IK waypoints every ``cartesian_step`` along the straight TCP segment start -> end."""
        start, end = np.asarray(start, float), np.asarray(end, float)
        n = max(1, int(math.ceil(np.linalg.norm(end - start) / self.cfg.cartesian_step)))
        path, q = [], np.asarray(seed_q, float)
        for k in range(1, n + 1):
            sol = self.ik.solve(start + (end - start) * k / n, yaw, base, q)
            if np.max(np.abs(sol.target.q - q)) > 0.5:
                raise UnreachableError(self.ik._message(sol.pose.position, "the straight-line path flips the arm"))
            q = sol.target.q
            path.append(sol.target)
        return path

    # -- motion ------------------------------------------------------------------------------
    def _command(self, t: JointTarget) -> None:
        c = self.client
        p.setJointMotorControlArray(self.uid, self.base_joints, p.POSITION_CONTROL, targetPositions=list(t.base),
                                    forces=[2000.0, 2000.0], positionGains=[0.3, 0.3], physicsClientId=c)
        p.setJointMotorControlArray(self.uid, self.arm_joints, p.POSITION_CONTROL, targetPositions=list(t.q),
                                    forces=list(self.efforts), positionGains=[0.3] * 7, physicsClientId=c)

    def _command_fingers(self, opening_each: float) -> None:
        self._finger_target = opening_each
        for j in self.finger_joints:
            p.setJointMotorControl2(self.uid, j, p.POSITION_CONTROL, targetPosition=opening_each,
                                    force=self.cfg.finger_force, maxVelocity=self.geometry.finger_speed,
                                    positionGain=0.05, physicsClientId=self.client)

    def _timing(self, path: list[JointTarget], start: JointTarget, linear: bool) -> list[int]:
        """Steps per waypoint at the joint, base (and, for ``linear``, TCP) speed limits."""
        dt = self.config.world.time_step
        min_dur = self.cfg.cartesian_step / self.cfg.cartesian_speed if linear else dt
        out, cur = [], start
        for wp in path:
            dur = max(float(np.max(np.abs(wp.q - cur.q))) / self.cfg.joint_speed,
                      float(np.max(np.abs(wp.base - cur.base))) / self.cfg.base_speed, min_dur)
            out.append(int(math.ceil(dur / dt)))
            cur = wp
        return out

    def _drive(self, path: list[JointTarget], linear: bool, max_steps: int | None, what: str) -> Iterator[int]:
        """Command ``path`` at the speed limits one simulation step at a time; yields the number
        of waypoints fully reached after every step."""
        cur = self.current()
        timing = self._timing(path, cur, linear)
        if max_steps is not None and sum(timing) > max_steps:
            raise SimulationError(f"{what} would take {sum(timing)} steps, more than the cap of {max_steps} "
                                  "(skills.max_motion_steps)")
        for i, (wp, n) in enumerate(zip(path, timing)):
            for k in range(1, n + 1):
                a = k / n
                self._command(JointTarget(cur.base + (wp.base - cur.base) * a, cur.q + (wp.q - cur.q) * a))
                self._step()
                yield i + (k == n)
            cur = wp

    def _settle_on(self, goal: JointTarget, what: str, stop: Callable[[], bool] | None = None) -> int:
        """Hold ``goal`` until reached (or ``stop``), capped at ``arm.settle_steps``; steps taken."""
        for i in range(self.cfg.settle_steps):
            now = self.current()
            err = max(float(np.max(np.abs(now.q - goal.q))), float(np.max(np.abs(now.base - goal.base))))
            if err < self.cfg.motion_tolerance or (stop is not None and stop()):
                return i
            self._command(goal)
            self._step()
        raise SimulationError(f"{what} did not reach its target within {self.cfg.settle_steps} steps "
                              f"(still {err:.3f} rad/m off); something blocks it, or raise arm.settle_steps")

    def follow(self, path: list[JointTarget], what: str = "the arm", linear: bool = False,
               max_steps: int | None = None) -> int:
        """Drive through ``path`` at the speed limits, then wait (capped) until the last point is reached.

        ``linear``: the points are a straight-line TCP segment; also cap the TCP speed.
        ``max_steps``: refuse (before moving) a trajectory longer than this many steps.
        """
        steps = sum(1 for _ in self._drive(path, linear, max_steps, what))
        return steps + self._settle_on(path[-1] if path else self.current(), what)

    def follow_until(self, path: list[JointTarget], stop: Callable[[], bool], what: str = "the arm",
                     max_steps: int | None = None) -> int:
        """``follow`` a straight-line ``path`` but halt where it is as soon as ``stop()`` is true (a
        guarded move: a held object touching down). Returns the waypoints fully reached."""
        reached = 0
        for reached in self._drive(path, True, max_steps, what):
            if stop():
                self.stop()
                return reached
        if path:
            self._settle_on(path[-1], what, stop)
        return len(path)

    def move_to_q(self, target: JointTarget | np.ndarray, what: str = "the arm") -> int:
        """Move to a configuration (a bare 7-vector keeps the base where it is)."""
        if not isinstance(target, JointTarget):
            target = JointTarget(self.current().base, np.asarray(target, float))
        return self.follow([target], what)

    def move_top_down(self, xyz, yaw: float, base=None) -> IKSolution:
        sol = self.solve_top_down(xyz, yaw, base)
        self.follow([sol.target])
        return sol

    def move_linear(self, xyz, yaw: float) -> list[JointTarget]:
        """Straight-line TCP motion from here to ``xyz`` with the base still (planned fully first)."""
        cur = self.current()
        path = self.plan_linear(self.tcp_pose().position, xyz, yaw, cur.base, cur.q)
        self.follow(path, "the arm", linear=True)
        return path

    def stop(self) -> None:
        """Hold where the arm is now (the next motion starts from here)."""
        self._command(self.current())

    def home(self) -> None:
        """Arm to its parking pose (out of the camera's view), then the base back to the origin."""
        cur = self.current()
        self.follow([JointTarget(cur.base, self.park_q), JointTarget(np.zeros(2), self.park_q)], "homing")

    # -- gripper -----------------------------------------------------------------------------
    def _wait_fingers(self, done, what: str) -> None:
        """Step until ``done`` or the jaws stop (moved < 0.1 mm in 20 steps), capped."""
        cap = int(math.ceil(2.0 * self.geometry.finger_stroke / self.geometry.finger_speed / self.config.world.time_step))
        cap += self.cfg.settle_steps
        history: list[np.ndarray] = []
        for _ in range(cap):
            self._step()
            st = p.getJointStates(self.uid, self.finger_joints, physicsClientId=self.client)
            if done(st):
                return
            history.append(np.array([s[0] for s in st]))
            if len(history) > 20 and float(np.max(np.abs(history[-1] - history[-21]))) < 1e-4:
                return
        raise SimulationError(f"the gripper did not finish {what} within {cap} steps (jaws still moving)")

    def open_gripper(self, opening: float | None = None) -> None:
        """Open to ``opening`` metres between the pads (default: fully, 69 mm)."""
        if self.held_body is not None:
            self.release()
        each = self.geometry.finger_stroke if opening is None else min(opening / 2, self.geometry.finger_stroke)
        self._command_fingers(each)
        self._wait_fingers(lambda st: all(abs(s[0] - each) < 1e-3 for s in st), "opening")

    def close_gripper(self) -> GraspReport:
        """Close until the fingers stop (on an object or on each other); report the pad contacts."""
        self._command_fingers(0.0)
        self._wait_fingers(lambda st: all(s[0] < 5e-4 for s in st), "closing")
        return self.grasp_report()

    def grasp_report(self) -> GraspReport:
        sides = []
        for f in self.finger_links:
            pts = p.getContactPoints(bodyA=self.uid, linkIndexA=f, physicsClientId=self.client)
            sides.append(frozenset(c[2] for c in pts if c[2] not in (self.uid, self.world.floor)))
        return GraspReport(sides[0], sides[1], self.opening())

    def attach(self, body: int, info: HoldInfo | None = None) -> None:
        """Hold ``body`` with a fixed palm-to-body constraint at their current relative pose."""
        if self._constraint is not None:
            raise SimulationError("attach: the gripper already holds a body; release() it first")
        ps = p.getLinkState(self.uid, self.palm, computeForwardKinematics=True, physicsClientId=self.client)
        bpos, born = p.getBasePositionAndOrientation(body, physicsClientId=self.client)
        inv_pos, inv_orn = p.invertTransform(ps[0], ps[1])   # constraint frames are CoM frames
        rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, bpos, born)
        self._constraint = p.createConstraint(self.uid, self.palm, body, -1, p.JOINT_FIXED, [0, 0, 0],
                                              rel_pos, [0, 0, 0], rel_orn, [0, 0, 0, 1],
                                              physicsClientId=self.client)
        p.changeConstraint(self._constraint, maxForce=300.0, physicsClientId=self.client)
        self.held_body = body
        self.held_info = info

    def release(self) -> None:
        """Drop the holding constraint (the fingers still touch until opened)."""
        if self._constraint is not None:
            p.removeConstraint(self._constraint, physicsClientId=self.client)
        self._constraint = None
        self.held_body = None
        self.held_info = None

    # -- what the hand senses of the held object ---------------------------------------------
    def held_position(self, body: int) -> np.ndarray:
        """World xyz of ``body`` (the simulator measures it; a real hand would infer it)."""
        return np.array(p.getBasePositionAndOrientation(body, physicsClientId=self.client)[0])

    def offset_from_palm(self, body: int) -> np.ndarray:
        """Where ``body`` is relative to the palm, in the palm's frame (constant while it is held)."""
        ps = p.getLinkState(self.uid, self.palm, computeForwardKinematics=True, physicsClientId=self.client)
        bpos, _ = p.getBasePositionAndOrientation(body, physicsClientId=self.client)
        inv_pos, inv_orn = p.invertTransform(ps[0], ps[1])
        rel, _ = p.multiplyTransforms(inv_pos, inv_orn, bpos, [0, 0, 0, 1])
        return np.array(rel)

    def support_force(self, body: int) -> float:
        """N of upward contact force on ``body`` from anything but the arm (it rests on something)."""
        return float(sum(c[9] * c[7][2] for c in p.getContactPoints(bodyA=body, physicsClientId=self.client)
                         if c[2] != self.uid))
