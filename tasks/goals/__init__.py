"""Goal kinds: the registry of teachable goal states (sort = partition, put away = collect, stack).

Inference asks each kind in registry order whether it explains the teaching; the first that
does (or refuses with a reason) wins. Add a goal kind by writing a ``GoalKind`` and listing it.
"""
from __future__ import annotations

from tasks.settings import TasksConfig
from tasks.definition import SEQUENCE, TaskDefinition, describe_steps
from tasks.goals.base import (Binding, Evidence, GoalCheck, GoalKind, Inference, StepEvidence,
                              Targets)
from tasks.goals.collect import CollectGoal
from tasks.goals.partition import PartitionGoal
from tasks.goals.stack import StackGoal

GOAL_KINDS: dict[str, GoalKind] = {g.name: g for g in (StackGoal(), PartitionGoal(), CollectGoal())}

__all__ = ["GOAL_KINDS", "Binding", "Evidence", "GoalCheck", "GoalKind", "Inference", "StepEvidence",
           "Targets", "describe", "goal_kind", "infer"]


def goal_kind(task: TaskDefinition) -> GoalKind:
    return GOAL_KINDS[task.goal]


def infer(evidence: Evidence, settings: TasksConfig | None = None) -> Inference:
    """The goal definition that explains a teaching episode (or a sentence saying why none does)."""
    s = settings or TasksConfig()
    if not evidence.steps:
        return Inference(None, f"You did not show me how to {evidence.word} {evidence.objects.noun()}; "
                               "I have not learned anything.")
    if not evidence.quantified(s.member_probability) and not any(st.moved is not None for st in evidence.steps):
        return Inference(None, f"I see no {evidence.objects.bare()} now, so I cannot tell what "
                               f"{evidence.word} should do with them.")
    for kind in GOAL_KINDS.values():
        result = kind.infer(evidence, s)
        if result is not None:
            return result
    return Inference(None, f"I could not work out the goal of {evidence.word}: I learn tasks that put "
                           f"{evidence.objects.noun()} into containers or stack them.")


def describe(task: TaskDefinition) -> str:
    """The task read back: 'Put the blocks into containers so that each container holds one color.'
    (a task made of tasks: 'First put away the blocks, then stack the cups.')"""
    if task.goal == SEQUENCE:
        return describe_steps(task.steps)
    return goal_kind(task).describe(task)
