"""assistant layer of robot-assistant."""
