"""URDF generator for the mobile LWA3 manipulator: base, mast + Kinect box, 7-DOF arm, PG70 gripper.

Dimensions follow the public Schunk LWA description (joint offsets 0.250 / 0.408 / 0.3165 /
0.1927 m, axes z y z y z y z, pitch limits +-1.97 rad, roll +-3.14 rad, 2.0 rad/s, efforts
370/370/176/176/41.6/20.1/9.6 N m) and the PG70 gripper (two prismatic fingers, 34.5 mm stroke
each, 0-69 mm opening, <= 83 mm/s). Geometry is simple cylinders and boxes.

Why a planar base: with the elbow limited to +-1.97 rad the wrist centre can only be between
0.408 and 0.7245 m from the shoulder, a shell 0.32 m thick; the floor workspace is 0.42 m deep
and a grasp column spans 0.44 m in height, so no fixed mount reaches it all top-down. The base
therefore drives on two prismatic joints (x, y) of a world-fixed anchor, like a holonomic base
in PR2/Fetch simulations, and returns home before the camera images the workspace.

Run ``python -m robot.lwa3`` to rewrite ``robot/urdf/lwa3_mobile.urdf`` (the default build).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

URDF_DIR = Path(__file__).resolve().parent / "urdf"
DEFAULT_URDF = URDF_DIR / "lwa3_mobile.urdf"

ARM_JOINTS = tuple(f"arm_{i}_joint" for i in range(1, 8))
BASE_JOINTS = ("base_x_joint", "base_y_joint")
FINGER_JOINTS = ("finger_left_joint", "finger_right_joint")
TCP_LINK = "tcp_link"
PALM_LINK = "gripper_palm_link"
FINGER_LINKS = ("finger_left_link", "finger_right_link")


@dataclass(frozen=True)
class MobileLWA3Geometry:
    """Every dimension of the generated robot (metres, kg, rad)."""

    # mobile base box (base frame = world frame at home): x half-width, y span, z span
    base_half_x: float = 0.25
    base_y: tuple[float, float] = (-0.36, 0.07)
    base_z: tuple[float, float] = (0.04, 0.30)
    base_mass: float = 40.0
    wheel_radius: float = 0.04
    base_x_limits: tuple[float, float] = (-0.36, 0.36)
    base_y_limits: tuple[float, float] = (-0.25, 0.26)
    base_speed: float = 0.4
    # arm mount on the base top, and the Schunk LWA offsets
    mount_xy: tuple[float, float] = (0.0, -0.02)
    d_base_j2: float = 0.250
    d_j2_j3: float = 0.204
    d_j3_j4: float = 0.204            # J2->J4 = 0.408
    d_j4_j5: float = 0.160
    d_j5_j6: float = 0.1565           # J4->J6 = 0.3165
    d_j6_j7: float = 0.100
    d_j7_flange: float = 0.0927       # J6->flange = 0.1927
    link_radius: tuple[float, ...] = (0.065, 0.06, 0.06, 0.055, 0.05, 0.045, 0.04)
    link_mass: tuple[float, ...] = (3.6, 3.2, 2.6, 2.2, 1.8, 1.2, 0.6)
    pitch_limit: float = 1.97
    roll_limit: float = 3.1415
    joint_velocity: float = 2.0
    efforts: tuple[float, ...] = (370.0, 370.0, 176.0, 176.0, 41.6, 20.1, 9.6)
    # PG70-like gripper
    palm_size: tuple[float, float, float] = (0.09, 0.07, 0.09)   # x (closing), y, z (along axis)
    palm_mass: float = 1.4
    finger_size: tuple[float, float, float] = (0.012, 0.022, 0.055)
    finger_mass: float = 0.06
    finger_stroke: float = 0.0345
    finger_speed: float = 0.083
    finger_effort: float = 60.0
    tcp_above_tip: float = 0.012      # TCP sits this far above the finger tips, between the pads
    # camera mast (world frame at home)
    mast_xy: tuple[float, float] = (0.0, -0.30)
    camera_xyz: tuple[float, float, float] = (0.0, 0.05, 1.30)
    camera_look_at: tuple[float, float, float] = (0.0, 0.71, 0.0)
    camera_box: tuple[float, float, float] = (0.28, 0.065, 0.045)  # Kinect v1 shell: width, depth, height

    @property
    def shoulder_height(self) -> float:
        return self.base_z[1] + self.d_base_j2

    @property
    def flange_to_tcp(self) -> float:
        return self.palm_size[2] + self.finger_size[2] - self.tcp_above_tip


def _inertia_cyl(m: float, r: float, h: float) -> tuple[float, float, float]:
    ixx = m * (3 * r * r + h * h) / 12.0
    return ixx, ixx, m * r * r / 2.0


def _inertia_box(m: float, sx: float, sy: float, sz: float) -> tuple[float, float, float]:
    return m * (sy * sy + sz * sz) / 12, m * (sx * sx + sz * sz) / 12, m * (sx * sx + sy * sy) / 12


def _f(*v: float) -> str:
    return " ".join(f"{x:.6g}" for x in v)


def _inertial(m: float, i: tuple[float, float, float], xyz=(0, 0, 0)) -> str:
    return (f'    <inertial><origin xyz="{_f(*xyz)}"/><mass value="{m:.6g}"/>'
            f'<inertia ixx="{i[0]:.6g}" iyy="{i[1]:.6g}" izz="{i[2]:.6g}" ixy="0" ixz="0" iyz="0"/></inertial>\n')


def _shape(kind: str, geom: str, xyz=(0, 0, 0), rpy=(0, 0, 0), material: str | None = None) -> str:
    mat = f'<material name="{material}"/>' if material else ""
    return (f'    <{kind}><origin xyz="{_f(*xyz)}" rpy="{_f(*rpy)}"/><geometry>{geom}</geometry>{mat}</{kind}>\n')


def _cyl(r: float, h: float) -> str:
    return f'<cylinder radius="{r:.6g}" length="{h:.6g}"/>'


def _box(sx: float, sy: float, sz: float) -> str:
    return f'<box size="{_f(sx, sy, sz)}"/>'


def _joint(name: str, kind: str, parent: str, child: str, xyz, axis=(0, 0, 1), rpy=(0, 0, 0),
           lower=0.0, upper=0.0, effort=0.0, velocity=0.0) -> str:
    s = f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/><child link="{child}"/>\n'
    s += f'    <origin xyz="{_f(*xyz)}" rpy="{_f(*rpy)}"/>\n'
    if kind != "fixed":
        s += f'    <axis xyz="{_f(*axis)}"/>\n'
        s += f'    <limit lower="{lower:.6g}" upper="{upper:.6g}" effort="{effort:.6g}" velocity="{velocity:.6g}"/>\n'
        s += '    <dynamics damping="0.5" friction="0.0"/>\n'
    return s + "  </joint>\n"


def _camera_rpy(g: MobileLWA3Geometry) -> tuple[float, float, float]:
    """Roll-pitch-yaw turning a box's +y face toward the look-at point (box x stays horizontal)."""
    d = np.asarray(g.camera_look_at, float) - np.asarray(g.camera_xyz, float)
    yaw = math.atan2(-d[0], d[1])
    pitch_down = math.atan2(-d[2], math.hypot(d[0], d[1]))
    return (-pitch_down, 0.0, yaw)


def build_urdf(g: MobileLWA3Geometry = MobileLWA3Geometry()) -> str:
    """The robot as URDF text: anchor -> base_x -> base_y -> base (+mast, camera) -> 7 arm links -> gripper."""
    out = ['<?xml version="1.0"?>\n<robot name="mobile_lwa3">\n']
    for name, rgba in (("base_grey", "0.30 0.32 0.36 1"), ("wheel_black", "0.08 0.08 0.08 1"),
                       ("schunk_blue", "0.16 0.33 0.62 1"), ("joint_grey", "0.72 0.72 0.74 1"),
                       ("gripper_dark", "0.20 0.20 0.22 1"), ("pad_rubber", "0.05 0.05 0.05 1"),
                       ("kinect_black", "0.06 0.06 0.07 1")):
        out.append(f'  <material name="{name}"><color rgba="{rgba}"/></material>\n')
    tiny = _inertial(0.5, (1e-3, 1e-3, 1e-3))
    out.append(f'  <link name="anchor">\n{_inertial(0.0, (0, 0, 0))}  </link>\n')
    out.append(f'  <link name="base_x_link">\n{tiny}  </link>\n')
    out.append(_joint("base_x_joint", "prismatic", "anchor", "base_x_link", (0, 0, 0), (1, 0, 0),
                      lower=g.base_x_limits[0], upper=g.base_x_limits[1], effort=2000, velocity=g.base_speed))
    # base body: box, four wheels (visual), mast and Kinect
    y0, y1 = g.base_y
    z0, z1 = g.base_z
    bx, by, bz = 2 * g.base_half_x, y1 - y0, z1 - z0
    bc = (0.0, (y0 + y1) / 2, (z0 + z1) / 2)
    base = f'  <link name="base_link">\n{_inertial(g.base_mass, _inertia_box(g.base_mass, bx, by, bz), bc)}'
    base += _shape("visual", _box(bx, by, bz), bc, material="base_grey")
    base += _shape("collision", _box(bx, by, bz), bc)
    for sx in (-1, 1):
        for wy in (y0 + 0.07, y1 - 0.07):
            base += _shape("visual", _cyl(g.wheel_radius, 0.04), (sx * (g.base_half_x - 0.03), wy, g.wheel_radius),
                           (0, math.pi / 2, 0), material="wheel_black")
    cam = np.asarray(g.camera_xyz)
    mx, my = g.mast_xy
    mast_top = cam[2] + 0.05
    mast_h = mast_top - z1
    base += _shape("visual", _cyl(0.025, mast_h), (mx, my, z1 + mast_h / 2), material="base_grey")
    base += _shape("collision", _cyl(0.025, mast_h), (mx, my, z1 + mast_h / 2))
    beam = np.array([cam[0] - mx, cam[1] - my])
    blen = float(np.linalg.norm(beam))
    if blen > 1e-6:
        byaw = math.atan2(beam[1], beam[0])
        base += _shape("visual", _box(blen, 0.03, 0.03), (mx + beam[0] / 2, my + beam[1] / 2, mast_top),
                       (0, 0, byaw), material="base_grey")
    base += _shape("visual", _box(0.04, 0.04, mast_top - cam[2]), (cam[0], cam[1], (mast_top + cam[2]) / 2),
                   material="base_grey")
    base += _shape("visual", _box(*g.camera_box), tuple(cam), _camera_rpy(g), material="kinect_black")
    base += "  </link>\n"
    out.append(f'  <link name="base_y_link">\n{tiny}  </link>\n')
    out.append(_joint("base_y_joint", "prismatic", "base_x_link", "base_y_link", (0, 0, 0), (0, 1, 0),
                      lower=g.base_y_limits[0], upper=g.base_y_limits[1], effort=2000, velocity=g.base_speed))
    out.append(base)
    out.append(_joint("base_fixed", "fixed", "base_y_link", "base_link", (0, 0, 0)))
    # arm: J1 at the mount on the base top; each link is a cylinder from its joint to the next
    lengths = (g.d_base_j2, g.d_j2_j3, g.d_j3_j4, g.d_j4_j5, g.d_j5_j6, g.d_j6_j7, g.d_j7_flange)
    axes = ((0, 0, 1), (0, 1, 0), (0, 0, 1), (0, 1, 0), (0, 0, 1), (0, 1, 0), (0, 0, 1))
    parent = "base_link"
    origin = (g.mount_xy[0], g.mount_xy[1], z1)
    for i in range(7):
        name = f"arm_{i + 1}_link"
        length, r, m = lengths[i], g.link_radius[i], g.link_mass[i]
        link = f'  <link name="{name}">\n{_inertial(m, _inertia_cyl(m, r, length), (0, 0, length / 2))}'
        link += _shape("visual", _cyl(r, length), (0, 0, length / 2), material="schunk_blue" if i % 2 else "joint_grey")
        link += _shape("collision", _cyl(r, length), (0, 0, length / 2))
        if axes[i][1]:  # pitch module: a sideways drum shows the joint
            link += _shape("visual", _cyl(r * 1.05, 2 * r * 1.02), (0, 0, 0), (math.pi / 2, 0, 0), material="joint_grey")
        link += "  </link>\n"
        out.append(link)
        limit = g.pitch_limit if axes[i][1] else g.roll_limit
        out.append(_joint(f"arm_{i + 1}_joint", "revolute", parent, name, origin, axes[i],
                          lower=-limit, upper=limit, effort=g.efforts[i], velocity=g.joint_velocity))
        parent, origin = name, (0, 0, length)
    # gripper: palm box on the flange, two prismatic fingers closing along palm x
    px, py, pz = g.palm_size
    palm = f'  <link name="{PALM_LINK}">\n{_inertial(g.palm_mass, _inertia_box(g.palm_mass, px, py, pz), (0, 0, pz / 2))}'
    palm += _shape("visual", _box(px, py, pz), (0, 0, pz / 2), material="gripper_dark")
    palm += _shape("collision", _box(px, py, pz), (0, 0, pz / 2))
    palm += "  </link>\n"
    out.append(palm)
    out.append(_joint("flange_fixed", "fixed", "arm_7_link", PALM_LINK, (0, 0, g.d_j7_flange)))
    fx, fy, fz = g.finger_size
    for side, name, jname in ((1, FINGER_LINKS[0], FINGER_JOINTS[0]), (-1, FINGER_LINKS[1], FINGER_JOINTS[1])):
        # finger frame: origin on the gripper axis at the palm face; its pad face sits at x = +-q
        fc = (side * fx / 2, 0, fz / 2)
        f = f'  <link name="{name}">\n{_inertial(g.finger_mass, _inertia_box(g.finger_mass, fx, fy, fz), fc)}'
        f += _shape("visual", _box(fx, fy, fz), fc, material="pad_rubber")
        f += _shape("collision", _box(fx, fy, fz), fc)
        f += "  </link>\n"
        out.append(f)
        out.append(_joint(jname, "prismatic", PALM_LINK, name, (0, 0, pz), (side, 0, 0),
                          lower=0.0, upper=g.finger_stroke, effort=g.finger_effort, velocity=g.finger_speed))
    out.append(f'  <link name="{TCP_LINK}">\n{_inertial(0.0, (0, 0, 0))}  </link>\n')
    out.append(_joint("tcp_fixed", "fixed", PALM_LINK, TCP_LINK, (0, 0, pz + fz - g.tcp_above_tip)))
    out.append("</robot>\n")
    return "".join(out)


def write_urdf(path: Path, g: MobileLWA3Geometry = MobileLWA3Geometry()) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(build_urdf(g))
    return path


if __name__ == "__main__":  # pragma: no cover
    print(write_urdf(DEFAULT_URDF))


def geometry_for(config) -> MobileLWA3Geometry:
    """Robot geometry with the camera where ``config`` (robot.config.Config) mounts it."""
    return MobileLWA3Geometry(camera_xyz=tuple(config.camera.mount_xyz),
                              camera_look_at=tuple(config.camera.look_at))
