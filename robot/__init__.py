"""robot layer of robot-assistant."""
