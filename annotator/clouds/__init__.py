"""Clouds in: the Frame type, camera models and the file readers."""

from annotator.clouds.camera import KINECT_V2, TUM_RGBD, CameraIntrinsics, depth_to_points, project_points
from annotator.clouds.frame import Frame

__all__ = ["KINECT_V2", "TUM_RGBD", "CameraIntrinsics", "Frame", "depth_to_points", "project_points"]
