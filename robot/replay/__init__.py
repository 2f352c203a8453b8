"""A body that is not the simulator: it replays recorded RGB-D frames and arm states.

``recording`` reads and writes the format (docs/ROBOTS.md: a directory with ``recording.json``
and one ``.npz`` per frame); ``body`` puts a recording behind robot.body's protocols, so
perception, grounding and the dialog run on recorded (or real-camera) frames without the
simulator; ``record`` records frames from any body (``python -m robot.replay.record``).
"""
