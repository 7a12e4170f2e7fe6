"""annotator: demonstrate, learn and review 5-DoF cutting planes on 3D point clouds.

Follows Philipsen & Moeslund, "Cutting Pose Prediction from Point Clouds", Sensors 20(6):1563, 2020.
"""

from annotator._version import __version__
from annotator.clouds import KINECT_V2, CameraIntrinsics, Frame, LabeledFrame, read_cloud, read_path
from annotator.errors import AnnotatorError, CloudReadError, SchemaError, StoreError, StoreLockedError
from annotator.geometry import (
    DEFAULT_ROB,
    CuttingPlane,
    ErrorSummary,
    GeometryError,
    RollUndefinedError,
    angle_errors_deg,
    compare_planes,
    matrix_to_quaternion,
    position_errors_m,
    summarize_errors,
    tool_pose,
)
from annotator.store import Demonstration, LabelStore, Prediction, PredictionIn, Reference, Roi

__all__ = [
    "DEFAULT_ROB",
    "KINECT_V2",
    "AnnotatorError",
    "CameraIntrinsics",
    "CloudReadError",
    "CuttingPlane",
    "Demonstration",
    "ErrorSummary",
    "GeometryError",
    "Frame",
    "LabelStore",
    "LabeledFrame",
    "Prediction",
    "PredictionIn",
    "Reference",
    "Roi",
    "RollUndefinedError",
    "SchemaError",
    "StoreError",
    "StoreLockedError",
    "angle_errors_deg",
    "compare_planes",
    "matrix_to_quaternion",
    "position_errors_m",
    "read_cloud",
    "read_path",
    "summarize_errors",
    "tool_pose",
    "__version__",
]
