"""The dialog layer's error: a dialog script or record that breaks its contract.

A subclass of robot.errors.RobotAssistantError: the CLI prints it as one line and exits with ``exit_code``.
"""
from __future__ import annotations

from robot.errors import RobotAssistantError


class DialogScriptError(RobotAssistantError):
    """A dialog script breaks the dialog-script contract."""
