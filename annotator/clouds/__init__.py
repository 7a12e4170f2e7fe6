"""Clouds in: the Frame type, camera models and the file readers.

Conventions: camera frame x right, y down, z forward, metres; organized clouds are row-major
(H, W) with invalid pixels kept as NaN. Every read failure is a ``CloudReadError(path, problem)``:
bad input is bounded (declared sizes are checked against the file size and ``MAX_POINTS`` before
anything is allocated; FIFOs and devices are never read; non-UTF-8 file names are refused with a
printable message, see ``display_path``).
"""

from annotator.clouds._common import MAX_POINTS
from annotator.clouds.bags import read_bag, write_bag
from annotator.clouds.camera import KINECT_V2, TUM_RGBD, CameraIntrinsics, depth_to_points, project_points
from annotator.clouds.frame import Frame
from annotator.clouds.paper import LabeledFrame, read_paper_dir, write_paper_sample
from annotator.clouds.ply import write_ply
from annotator.clouds.readers import FORMATS, read_cloud, read_path
from annotator.errors import CloudReadError, display_path

__all__ = [
    "FORMATS",
    "KINECT_V2",
    "MAX_POINTS",
    "TUM_RGBD",
    "CameraIntrinsics",
    "CloudReadError",
    "Frame",
    "LabeledFrame",
    "depth_to_points",
    "display_path",
    "project_points",
    "read_bag",
    "read_cloud",
    "read_paper_dir",
    "read_path",
    "write_bag",
    "write_paper_sample",
    "write_ply",
]
