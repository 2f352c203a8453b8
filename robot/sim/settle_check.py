"""Did a built scene stay as its file says? Settle it in pybullet and list what fell or slid.

Generated scenes (robot.scene_clutter) stack blocks and put objects in containers; a layout
that is valid on paper can still topple, roll or slide in the simulator. ``settle_problems``
builds the scene (robot.sim.scene.build_scene settles it) and compares every body with its
spawn pose (robot.scene.placements): drift in x, y or z beyond the tolerances, a tilt, and a
stacked or contained object that no longer rests on what the file puts it on.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as p

from robot.catalogue import NAMES
from robot.scene import SceneSpec, placements


@dataclass(frozen=True)
class SettleTolerance:
    """How far a settled body may be from its spawn pose and still count as where it was put."""

    xy: float = 0.015                # m
    z: float = 0.01                  # m
    tilt_deg: float = 8.0            # roll / pitch


def settle_problems(world, spec: SceneSpec, tol: SettleTolerance = SettleTolerance()) -> list[str]:
    """Build ``spec`` in ``world`` (settled) and return one sentence per object that moved."""
    from robot.sim.scene import build_scene
    from robot.sim.truth import true_state

    poses = placements(spec)
    uids = build_scene(world, spec)
    states = true_state(world)
    ids = {o.id: o for o in spec.objects}
    problems: list[str] = []
    for o in spec.objects:
        pos, orn = p.getBasePositionAndOrientation(uids[o.id], physicsClientId=world.client)
        want = np.asarray(poses[o.id].position)
        dxy = float(np.hypot(pos[0] - want[0], pos[1] - want[1]))
        dz = abs(float(states[o.id].aabb_min[2]) - want[2])        # the base pose is the centre of mass
        roll, pitch, _ = p.getEulerFromQuaternion(orn)
        tilt = math.degrees(max(abs(roll), abs(pitch)))
        where = f"{spec.source}: object {o.id} ({o.name})"
        if dxy > tol.xy or dz > tol.z:
            problems.append(f"{where} moved {dxy * 100:.1f} cm sideways and {dz * 100:.1f} cm up/down while settling")
        if tilt > tol.tilt_deg:
            problems.append(f"{where} tilted {tilt:.0f} degrees while settling")
        if o.on is not None and o.on not in states[o.id].supported_by:
            kind = "in" if NAMES[ids[o.on].name].container else "on"
            problems.append(f"{where} is no longer {kind} {o.on} after settling "
                            f"(resting on {list(states[o.id].supported_by) or 'the surface'})")
    return problems
