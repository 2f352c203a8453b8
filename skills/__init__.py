"""Skills: PickUp(src) and PutDown(dest), the paper's two primitives, behind a verb registry."""
from skills.base import SKILLS, VERBS, Skill, SkillContext, SkillResult, Status, skill_for
from skills.pick import PickUp
from skills.place import DESTINATIONS, AtSpot, InContainer, OnGround, OnObject, PutDown, Spot
from skills.faults import FaultPlan
from skills.preflight import preflight_move

__all__ = ["SKILLS", "VERBS", "Skill", "SkillContext", "SkillResult", "Status", "skill_for", "PickUp", "PutDown",
           "OnObject", "InContainer", "OnGround", "AtSpot", "Spot", "DESTINATIONS", "FaultPlan", "preflight_move"]
