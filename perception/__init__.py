"""perception layer of robot-assistant."""
