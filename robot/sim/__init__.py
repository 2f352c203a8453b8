"""The simulator behind robot.body's protocols: pybullet world, LWA3 arm, Kinect renderer, truth.

Only this package (and the scene building in robot/) talks to the physics engine; the skills,
perception, the tasks and the dialog reach it through ``robot.body`` and ``robot.sim.body``'s
factories (``sim_body``, ``SimBodyFactory``).
"""
