"""Task programming by dialog: teaching episodes, goal-state inference, the task library, replay.

Public API (the dialog manager calls these; nothing here imports ``assistant``):
``facts_from_percept``, ``TeachingEpisode``, ``ObjectFilter``, ``TaskDefinition``, ``describe``,
``TaskLibrary``, ``plan``, ``execute``, ``verify``.
"""
from tasks.definition import ContainerRef, MappingEntry, ObjectFilter, TaskDefinition
from tasks.episode import TaughtStep, TeachingEpisode
from tasks.facts import Location, ObjectFacts, Relation, WorldFacts, facts_from_percept, object_key
from tasks.goals import GOAL_KINDS, GoalCheck, Inference, describe
from tasks.library import TaskLibrary
from tasks.planner import Move, Plan, plan
from tasks.replay import ReplayResult, StepOutcome, execute
from tasks.verify import verify

__all__ = ["ContainerRef", "GOAL_KINDS", "GoalCheck", "Inference", "Location", "MappingEntry", "Move",
           "ObjectFacts", "ObjectFilter", "Plan", "Relation", "ReplayResult", "StepOutcome", "TaskDefinition",
           "TaskLibrary", "TaughtStep", "TeachingEpisode", "WorldFacts", "describe", "execute",
           "facts_from_percept", "object_key", "plan", "verify"]
