"""Shim: the simulated Kinect moved to robot/sim/kinect.py, Frame and Intrinsics to robot/body.py."""
from robot.rgbd import Frame, Intrinsics
from robot.sim.kinect import Kinect, apply_kinect_noise, depth_buffer_to_metres, look_at_pose, projection_matrix, view_matrix

__all__ = ["Frame", "Intrinsics", "Kinect", "apply_kinect_noise", "depth_buffer_to_metres", "look_at_pose",
           "projection_matrix", "view_matrix"]
