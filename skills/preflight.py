"""Check a whole move (pick here, put there) before anything moves.

``preflight_move`` runs PickUp's checks and plan, then plans the put for the object as it will
be held (its grasp depth, footprint, heading and width): a destination it won't fit, an
unreachable spot or no free place is found with the arm still parked.
"""
from __future__ import annotations

from perception.records import PerceivedObject
from skills.base import SkillContext, SkillResult
from skills.geometry import grasp_axis
from skills.pick import PickUp
from skills.place import Destination, PutDown


def preflight_move(src: PerceivedObject, others: list[PerceivedObject], dest: Destination,
                   context: SkillContext, label: str | None = None) -> SkillResult | None:
    """None if the pick and the put both plan; else the failing check's result (nothing moved)."""
    pick = PickUp(src, others=others, label=label)
    failed = pick.check(context)
    if failed is not None:
        return failed
    _, width = grasp_axis(pick.target)
    return PutDown(dest).plan_for(context, pick.hold_info(), width)
