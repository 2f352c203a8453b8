"""bench layer of robot-assistant."""
