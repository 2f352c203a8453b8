"""Goal check on re-perceived facts: the robot's own judgement whether a task is done."""
from __future__ import annotations

from perception.records import Percept
from tasks.settings import TasksConfig
from tasks.definition import TaskDefinition
from tasks.facts import WorldFacts, as_facts
from tasks.goals import GoalCheck, goal_kind


def verify(task: TaskDefinition, facts: WorldFacts | Percept, criterion: str | None = None,
           settings: TasksConfig | None = None) -> GoalCheck:
    """Whether ``task``'s goal (grouping by ``criterion`` if given) holds in ``facts``."""
    s = settings or TasksConfig()
    return goal_kind(task).verify(task, as_facts(facts, s), criterion, s)
