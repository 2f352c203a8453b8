"""tasks layer of robot-assistant."""
