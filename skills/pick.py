"""PickUp(src): grasp the perceived object's top centre across its narrow side and lift it.

Approach from above at transit height, descend straight down until the pads straddle the top
``grasp_depth`` of the object, close, verify the grasp (both pads touch one body), hold it with
the gripper's hold (``attach``), rise, verify it rose by ``lift_height``, and park. A stack is
grasped at its top object: if ``others`` shows objects resting on ``src``, the topmost of them
is the one taken (``result.object`` says which).
"""
from __future__ import annotations

import numpy as np

from perception.records import PerceivedObject
from robot.body import HoldInfo
from robot.errors import SimulationError, UnreachableError
from skills.base import Skill, SkillContext, SkillResult, Status
from skills.geometry import describe, footprint, grasp_axis, own_height, stacked_on, top_point
from skills.motion import ColumnPlan, plan_column, run_down, run_up

PAD_CLEARANCE = 0.004      # m the finger tips stay above anything below the grasped part


class PickUp(Skill):
    """Pick up a perceived object (the top of its stack)."""

    def __init__(self, src: PerceivedObject, others: list[PerceivedObject] | None = None,
                 label: str | None = None) -> None:
        """``others``: the rest of the percept (finds what is stacked on ``src``); ``label``: how
        to name the object in replies (e.g. the user's words), default from its labels."""
        self.src = src
        self.others = list(others or [])
        self.target = self._top_of_stack(src)
        self.label = label if label is not None and self.target is src else None
        self.plan: ColumnPlan | None = None

    def _top_of_stack(self, obj: PerceivedObject) -> PerceivedObject:
        current = obj
        for _ in range(len(self.others) + 1):
            above = [o for o in self.others if o is not current and o.segment != current.segment
                     and stacked_on(o, current)]
            if not above:
                return current
            current = max(above, key=lambda o: top_point(o)[2])
        return current

    def check(self, context: SkillContext) -> SkillResult | None:
        arm, cfg = context.arm, context.config
        name = self.label or describe(self.target)
        if arm.held_body is not None:
            return SkillResult(Status.HAND_FULL, "I'm already holding something.", self.target)
        yaw, width = grasp_axis(self.target)
        max_open = 2 * arm.geometry.finger_stroke
        if width > max_open - 0.006:
            return SkillResult(Status.TOO_BIG, f"{name.capitalize()} is too big for my gripper "
                               f"({width * 100:.0f} cm across; it opens {max_open * 100:.1f} cm).", self.target)
        top = top_point(self.target)
        own = own_height(self.target)
        depth = min(cfg.skills.grasp_depth, 0.5 * own)
        tip = arm.geometry.tcp_above_tip
        # keep the finger tips above the object's bottom (and the floor) where the object allows it
        depth = max(0.006, min(depth, own - tip - PAD_CLEARANCE))
        z_grasp = max(top[2] - depth, tip + cfg.arm.floor_clearance + 0.001)
        z_via = max(cfg.skills.transit_height, top[2] + cfg.skills.approach_height, z_grasp + cfg.skills.lift_height)
        # perception's top centre is the better estimate: visible side faces bias the footprint toward the camera
        centre = top[:2] if self.target.top is not None else footprint(self.target).centre
        try:
            self.plan = plan_column(context.arm, centre, z_grasp, z_via, yaw)
        except UnreachableError:
            return SkillResult(Status.UNREACHABLE, f"I can't reach {name}.", self.target)
        self._below_tcp = z_grasp - (top[2] - own)
        self._radius = footprint(self.target).radius
        return None

    def hold_info(self, name: str | None = None) -> HoldInfo:
        """How the object will be held once picked (after ``check``): for planning its put."""
        assert self.plan is not None, "check() plans before hold_info()"
        return HoldInfo(self._below_tcp, self._radius, name or self.label or describe(self.target), self.plan.yaw)

    def execute(self, context: SkillContext) -> SkillResult:
        arm, cfg = context.arm, context.config
        plan = self.plan
        assert plan is not None, "check() plans before execute()"
        name = self.label or describe(self.target)
        try:
            arm.open_gripper()
            try:
                run_down(arm, plan, faults=context.faults, stage="pick")
            except SimulationError:          # a finger landed on the object: back off
                return self._abort(context, f"I couldn't get my fingers around {name}.", plan)
            except UnreachableError:         # the plan failed once over it: nothing touched
                arm.home()
                return SkillResult(Status.UNREACHABLE, f"I can't reach {name}.", self.target)
            report = arm.close_gripper()
            body = report.body
            slipped = body is not None and context.faults is not None and context.faults.slips()
            if slipped:
                arm.open_gripper(report.opening + 0.006)   # injected: the grip gives way as it lifts
            if body is None:
                return self._abort(context, f"I couldn't get a grip on {name}.", plan)
            z0 = arm.held_position(body)[2]
            if not slipped:
                arm.attach(body, self.hold_info(name))
            run_up(arm, plan)
            z1 = arm.held_position(body)[2]
            still_held = body in arm.grasp_report().both
            if z1 - z0 < 0.9 * cfg.skills.lift_height or not still_held:
                arm.release()
                return self._abort(context, f"{name.capitalize()} slipped out of my gripper.", None)
            offset = _offset_from_palm(arm, body)
            arm.home()
            moved = float(np.linalg.norm(_offset_from_palm(arm, body) - offset))
            if body not in arm.grasp_report().both and moved > HOLD_SHIFT:   # lost on the way home
                arm.open_gripper()                       # (pads may part from a sloped face while
                return SkillResult(Status.GRASP_FAILED, f"I dropped {name}.", self.target)   # it stays put)
        except SimulationError as e:
            return SkillResult(Status.FAILURE, f"Something went wrong while picking up {name}: {e}.", self.target)
        top = top_point(self.target)
        context.forget_puts_near(top[:2])
        return SkillResult(Status.SUCCESS, f"I picked up {name}.", self.target, body,
                           np.array([top[0], top[1], top[2] - own_height(self.target)]))

    def _abort(self, context: SkillContext, sentence: str, plan: ColumnPlan | None) -> SkillResult:
        arm = context.arm
        arm.open_gripper()
        if plan is not None:
            arm.follow([plan.via], "backing off")       # from wherever the descent stopped
        arm.home()
        return SkillResult(Status.GRASP_FAILED, sentence, self.target)


HOLD_SHIFT = 0.01     # m an object may shift against the palm and still count as held


def _offset_from_palm(arm, body: int) -> np.ndarray:
    """Where ``body`` is relative to the palm, in the palm's frame (constant while it is held)."""
    return arm.offset_from_palm(body)

