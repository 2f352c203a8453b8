"""Top-down inverse kinematics for the LWA3 that can be trusted: DLS on pybullet Jacobians, FK-verified.

pybullet's ``calculateInverseKinematics`` returns wrong or limit-violating answers without a
warning (NOTES.md), so this module solves and checks on a private kinematic copy of the robot:
an analytic elbow-up seed (exact for the LWA's collinear links), then damped least squares on
``calculateJacobian`` with joint-limit clamping and a null-space pull to the seed, seeded random
restarts if needed, and a final forward-kinematics check (position, tilt from vertical, yaw,
joint limits, floor and base clearance). Anything that fails the check raises UnreachableError.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pybullet as p
from scipy.spatial.transform import Rotation

from robot import lwa3
from robot.config import ArmConfig
from robot.body import IKSolution, JointTarget, Pose
from robot.errors import UnreachableError


def top_down_rotation(yaw: float) -> np.ndarray:
    """Gripper frame pointing straight down with its closing axis (x) at ``yaw`` in the floor plane."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]])


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def yaw_error_mod_pi(a: float, b: float) -> float:
    d = (a - b + math.pi / 2) % math.pi - math.pi / 2
    return abs(d)


class KinematicModel:
    """A private DIRECT pybullet client with a copy of the robot: FK and Jacobians off the live world."""

    def __init__(self, urdf: Path, geometry: lwa3.MobileLWA3Geometry) -> None:
        self.geometry = geometry
        self.client = p.connect(p.DIRECT)
        self.uid = p.loadURDF(str(urdf), useFixedBase=True, physicsClientId=self.client)
        floor = p.createCollisionShape(p.GEOM_BOX, halfExtents=[5, 5, 0.05], physicsClientId=self.client)
        self.floor = p.createMultiBody(0, floor, basePosition=[0, 0, -0.05], physicsClientId=self.client)
        names: dict[str, int] = {}
        links: dict[str, int] = {}
        self.movable: list[int] = []
        lower, upper = [], []
        for j in range(p.getNumJoints(self.uid, physicsClientId=self.client)):
            info = p.getJointInfo(self.uid, j, physicsClientId=self.client)
            names[info[1].decode()] = j
            links[info[12].decode()] = j
            if info[2] != p.JOINT_FIXED:
                self.movable.append(j)
                lower.append(info[8])
                upper.append(info[9])
        self.joint_index = names
        self.link_index = links
        self.arm = [names[n] for n in lwa3.ARM_JOINTS]
        self.base = [names[n] for n in lwa3.BASE_JOINTS]
        self.fingers = [names[n] for n in lwa3.FINGER_JOINTS]
        self.tcp = links[lwa3.TCP_LINK]
        self.base_link = links["base_link"]
        col = {j: i for i, j in enumerate(self.movable)}
        self._arm_cols = [col[j] for j in self.arm]
        self._lower = dict(zip(self.movable, lower))
        self._upper = dict(zip(self.movable, upper))
        self.arm_lower = np.array([self._lower[j] for j in self.arm])
        self.arm_upper = np.array([self._upper[j] for j in self.arm])
        self.base_lower = np.array([self._lower[j] for j in self.base])
        self.base_upper = np.array([self._upper[j] for j in self.base])
        self._state = np.zeros(len(self.movable))
        # links whose floor clearance and base clearance are checked
        self.checked_links = [j for j in range(p.getNumJoints(self.uid, physicsClientId=self.client))
                              if j > self.arm[1]]
        self.finger_links = set(self.fingers)

    def set(self, base: np.ndarray, q: np.ndarray, fingers: float = 0.0) -> None:
        vals = {**dict(zip(self.base, base)), **dict(zip(self.arm, q)), **{f: fingers for f in self.fingers}}
        for i, j in enumerate(self.movable):
            self._state[i] = vals[j]
            p.resetJointState(self.uid, j, vals[j], physicsClientId=self.client)

    def tcp_pose(self) -> Pose:
        st = p.getLinkState(self.uid, self.tcp, computeForwardKinematics=True, physicsClientId=self.client)
        rot = np.array(p.getMatrixFromQuaternion(st[5], physicsClientId=self.client)).reshape(3, 3)
        return Pose(np.array(st[4]), rot)

    def link_pose(self, link: int) -> Pose:
        st = p.getLinkState(self.uid, link, computeForwardKinematics=True, physicsClientId=self.client)
        rot = np.array(p.getMatrixFromQuaternion(st[5], physicsClientId=self.client)).reshape(3, 3)
        return Pose(np.array(st[4]), rot)

    def jacobian(self) -> np.ndarray:
        """6x7 geometric Jacobian of the TCP (linear rows, then angular) for the arm joints."""
        zeros = [0.0] * len(self.movable)
        lin, ang = p.calculateJacobian(self.uid, self.tcp, [0.0, 0.0, 0.0], list(self._state), zeros, zeros,
                                       physicsClientId=self.client)
        jac = np.vstack([np.array(lin), np.array(ang)])
        return jac[:, self._arm_cols]

    def min_link_z(self, include_fingers: bool = True, horizon: float = 0.05) -> float:
        """Smallest distance from any checked link to the floor (exact, from closest points)."""
        best = horizon
        for j in self.checked_links:
            if not include_fingers and j in self.finger_links:
                continue
            for c in p.getClosestPoints(self.uid, self.floor, horizon, linkIndexA=j, physicsClientId=self.client):
                best = min(best, c[8])
        return float(best)

    def hits_base(self, margin: float = 0.005) -> bool:
        """True if a link beyond the shoulder comes within ``margin`` of the base body (box, mast)."""
        for j in self.checked_links:
            if j <= self.arm[2]:
                continue
            pts = p.getClosestPoints(self.uid, self.uid, margin, linkIndexA=j, linkIndexB=self.base_link,
                                     physicsClientId=self.client)
            if pts:
                return True
        return False

    def close(self) -> None:
        if self.client >= 0 and p.isConnected(self.client):
            p.disconnect(self.client)
        self.client = -1


class TopDownIK:
    """Solve and verify top-down TCP poses for a given base offset."""

    def __init__(self, model: KinematicModel, config: ArmConfig, seed: int) -> None:
        self.model = model
        self.cfg = config
        self.seed = seed
        self.margin = 1e-3   # keep answers strictly inside the joint limits

    # -- seeds ---------------------------------------------------------------------------
    def shoulder(self, base: np.ndarray) -> np.ndarray:
        g = self.model.geometry
        return np.array([g.mount_xy[0] + base[0], g.mount_xy[1] + base[1], g.shoulder_height])

    def analytic_seed(self, xyz: np.ndarray, yaw: float, base: np.ndarray,
                      near_q7: float | None = None) -> np.ndarray | None:
        """Elbow-up closed form in the vertical plane through shoulder and target (None if out of reach).

        The wrist roll has two answers (yaw and yaw + pi grip alike): the one nearer ``near_q7``
        (default 0) is taken, so consecutive waypoints never flip the hand.
        """
        g = self.model.geometry
        a = g.d_j2_j3 + g.d_j3_j4
        b = g.d_j4_j5 + g.d_j5_j6
        wrist = np.asarray(xyz, float) + np.array([0.0, 0.0, g.d_j6_j7 + g.d_j7_flange + g.flange_to_tcp])
        rel = wrist - self.shoulder(base)
        r = math.hypot(rel[0], rel[1])
        h = rel[2]
        d = math.hypot(r, h)
        c4 = (d * d - a * a - b * b) / (2 * a * b)
        if not -1.0 <= c4 <= 1.0:
            return None
        q4 = math.acos(c4)
        q1 = math.atan2(rel[1], rel[0]) if r > 1e-6 else 0.0
        q2 = math.atan2(r, h) - math.atan2(b * math.sin(q4), a + b * math.cos(q4))
        q6 = math.pi - q2 - q4
        # gripper x = -(cos(q1 - q7), sin(q1 - q7)); the parallel gripper is symmetric under yaw + pi
        ref = 0.0 if near_q7 is None else near_q7
        q7 = min((wrap(q1 + math.pi - yaw), wrap(q1 - yaw)), key=lambda v: abs(v - ref))
        return np.array([q1, q2, 0.0, q4, 0.0, q6, q7])

    # -- solver --------------------------------------------------------------------------
    def _refine(self, q0: np.ndarray, xyz: np.ndarray, yaw: float, base: np.ndarray,
                rest: np.ndarray) -> tuple[np.ndarray, int]:
        """DLS from ``q0`` toward the top-down pose; of yaw and yaw + pi (the same grip for a
        parallel gripper) it aims at the one nearer the starting hand heading."""
        m = self.model
        lo, hi = m.arm_lower + self.margin, m.arm_upper - self.margin
        q = np.clip(q0, lo, hi)
        m.set(base, q)
        start_yaw = m.tcp_pose().yaw
        if abs(wrap(start_yaw - yaw)) > math.pi / 2:
            yaw = wrap(yaw + math.pi)
        rot = top_down_rotation(yaw)
        lam2 = self.cfg.ik_damping ** 2
        for it in range(self.cfg.ik_max_iterations):
            m.set(base, q)
            pose = m.tcp_pose()
            e_pos = xyz - pose.position
            e_rot = Rotation.from_matrix(rot @ pose.rotation.T).as_rotvec()
            if np.linalg.norm(e_pos) < 2e-4 and np.linalg.norm(e_rot) < 2e-3:
                return q, it
            e = np.concatenate([e_pos, 0.5 * e_rot])
            jac = m.jacobian()
            jac[3:] *= 0.5
            jjt = jac @ jac.T + lam2 * np.eye(6)
            dq = jac.T @ np.linalg.solve(jjt, e)
            null = np.eye(7) - jac.T @ np.linalg.solve(jjt, jac)
            dq += null @ (0.1 * (rest - q))
            step = np.linalg.norm(dq)
            if step > 0.3:
                dq *= 0.3 / step
            q = np.clip(q + dq, lo, hi)
        return q, self.cfg.ik_max_iterations

    def verify(self, target: JointTarget, xyz: np.ndarray, yaw: float, iterations: int = 0) -> IKSolution:
        """Forward kinematics of ``target`` measured against the request; raise if out of tolerance."""
        m = self.model
        m.set(target.base, target.q)
        pose = m.tcp_pose()
        pos_err = float(np.linalg.norm(pose.position - xyz))
        yaw_err = math.degrees(yaw_error_mod_pi(pose.yaw, yaw))
        min_z = m.min_link_z()
        sol = IKSolution(target, pose, pos_err, pose.tilt_deg, yaw_err, iterations, min_z)
        problems = []
        if pos_err > self.cfg.ik_position_tolerance:
            problems.append(f"position off by {pos_err * 1000:.0f} mm")
        if sol.tilt_deg > self.cfg.ik_angle_tolerance_deg:
            problems.append(f"gripper {sol.tilt_deg:.0f} deg from vertical")
        if yaw_err > self.cfg.ik_angle_tolerance_deg:
            problems.append(f"yaw off by {yaw_err:.0f} deg")
        if np.any(target.q < m.arm_lower - 1e-9) or np.any(target.q > m.arm_upper + 1e-9):
            problems.append("outside the joint limits")
        if np.any(target.base < m.base_lower - 1e-9) or np.any(target.base > m.base_upper + 1e-9):
            problems.append("base outside its travel")
        if min_z < self.cfg.floor_clearance:
            problems.append(f"a link would go {max(0.0, -min_z) * 1000:.0f} mm into the floor")
        elif m.min_link_z(include_fingers=False) < self.cfg.floor_clearance + 0.01:
            problems.append("the palm would touch the floor")
        if m.hits_base():
            problems.append("the arm would hit its own base or mast")
        if problems:
            raise UnreachableError(self._message(xyz, "; ".join(problems)))
        return sol

    def solve(self, xyz, yaw: float, base, seed_q: np.ndarray | None = None) -> IKSolution:
        """A verified top-down configuration reaching TCP position ``xyz`` with closing axis ``yaw``."""
        xyz = np.asarray(xyz, float)
        base = np.asarray(base, float)
        analytic = self.analytic_seed(xyz, yaw, base, None if seed_q is None else float(seed_q[6]))
        seeds = [s for s in (analytic, seed_q) if s is not None]
        rest = analytic if analytic is not None else (seed_q if seed_q is not None else np.zeros(7))
        rng = np.random.default_rng(self.seed)
        m = self.model
        for _ in range(self.cfg.ik_restarts):
            seeds.append(rng.uniform(m.arm_lower, m.arm_upper))
        last: UnreachableError | None = None
        total = 0
        for s in seeds:
            q, it = self._refine(np.asarray(s, float), xyz, yaw, base, rest)
            total += it
            try:
                return self.verify(JointTarget(base.copy(), q), xyz, yaw, total)
            except UnreachableError as e:
                last = e
        assert last is not None
        raise last

    @staticmethod
    def _message(xyz: np.ndarray, why: str) -> str:
        return (f"the arm cannot reach ({xyz[0]:.3f}, {xyz[1]:.3f}, {xyz[2]:.3f}) m with the gripper pointing "
                f"down: {why}")
