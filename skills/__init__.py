"""skills layer of robot-assistant."""
