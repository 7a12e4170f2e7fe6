"""Clouds in: the Frame type, camera models and the file readers.

Conventions: camera frame x right, y down, z forward, metres; organized clouds are row-major
(H, W) with invalid pixels kept as NaN. Every read failure is a ``CloudReadError(path, problem)``:
bad input is bounded (declared and decoded sizes are checked against the file size and the
``ReadLimits`` in force, :func:`set_read_limits`, before anything is allocated; FIFOs and devices
are never read, by any reader; non-UTF-8 file names are refused with a printable message, see
``display_path``).
"""

from annotator.clouds._common import MAX_DECODED_BYTES, MAX_FILE_BYTES, MAX_POINTS, ReadLimits, read_limits, set_read_limits
from annotator.clouds.bags import read_bag, write_bag
from annotator.clouds.camera import KINECT_V2, TUM_RGBD, CameraIntrinsics, depth_to_points, project_points
from annotator.clouds.frame import Frame
from annotator.clouds.paper import LabeledFrame, read_paper_dir, write_paper_sample
from annotator.clouds.ply import write_ply
from annotator.clouds.readers import FORMATS, iter_path, read_cloud, read_path
from annotator.errors import CloudReadError, display_path

__all__ = [
    "FORMATS",
    "KINECT_V2",
    "MAX_DECODED_BYTES",
    "MAX_FILE_BYTES",
    "MAX_POINTS",
    "ReadLimits",
    "TUM_RGBD",
    "CameraIntrinsics",
    "CloudReadError",
    "Frame",
    "LabeledFrame",
    "depth_to_points",
    "iter_path",
    "display_path",
    "project_points",
    "read_bag",
    "read_cloud",
    "read_paper_dir",
    "read_limits",
    "read_path",
    "set_read_limits",
    "write_bag",
    "write_paper_sample",
    "write_ply",
]
