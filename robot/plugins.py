"""Entry points of robot-assistant's plugin groups: how a lower layer finds code declared above it.

The bottom layer never imports upward; it asks the installed package metadata instead (the groups
are declared in pyproject.toml: ``robot_assistant.config`` for config sections, read by
robot/config.py, and ``robot_assistant.commands`` for CLI commands outside ``assistant``, read by
assistant/cli.py). Every distribution is read, not just the first of a name: an editable install
also leaves a ``robot_assistant.egg-info`` in the checkout, which shadows the installed metadata
whenever the checkout is the working directory and goes stale when pyproject.toml changes.
"""
from __future__ import annotations

from importlib.metadata import EntryPoint, distributions


def entry_points_of(group: str) -> dict[str, EntryPoint]:
    """The entry points of ``group`` by name, first found first, across every distribution's metadata."""
    found: dict[str, EntryPoint] = {}
    for dist in distributions():
        for ep in dist.entry_points.select(group=group):
            found.setdefault(ep.name, ep)
    return found
