"""The detector's 3D centre and training data (issue 25): the depth offset is measured from the
nearest surface about the centre's pixel, not from a median across a depth edge; detectors
trained before keep their median; the generator's partly visible ears become ROIs without a
reference (left out of the detector's training and evaluation); the upright household
objects of the training clutter."""

from __future__ import annotations

import numpy as np
import pytest

from annotator.model.detect_net import DetectorConfig
from annotator.model.detector import center_from_window, front_cluster


def test_the_centre_is_measured_from_the_surface_in_front_not_across_the_depth_edge():
    grid = np.full((20, 20, 3), np.nan, np.float32)
    vv, uu = np.mgrid[0:20, 0:20]
    grid[..., 0], grid[..., 1] = (uu - 10) * 0.003, (vv - 10) * 0.003
    grid[..., 2] = np.where(uu < 9, 1.50, 1.62)  # an ear's edge at 1.50 m over the head at 1.62 m
    grid[10, 8] = np.nan
    win = grid[8:13, 8:13].reshape(-1, 3)
    assert front_cluster(win)[2] == pytest.approx(1.50)
    assert center_from_window(grid, 10, 10)[2] == pytest.approx(1.50)
    assert center_from_window(grid, 10, 10, how="median")[2] == pytest.approx(1.62)  # the median: on the head
    c = center_from_window(grid, 10, 10, dz_m=0.02)
    assert c[2] == pytest.approx(1.52)
    assert np.linalg.norm(np.cross(c, center_from_window(grid, 10, 10))) < 1e-9  # moved along its viewing ray
    assert front_cluster(np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 1.01]]))[2] == pytest.approx(1.005)  # fewer than 3
    assert front_cluster(np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 2.0], [0.0, 0.0, 3.0]]))[2] == pytest.approx(2.0)  # scattered
    assert center_from_window(np.full((5, 5, 3), np.nan, np.float32), 2, 2) is None


def test_a_detector_trained_before_the_front_reference_keeps_the_median():
    assert DetectorConfig.from_dict({"widths": [16, 32, 64], "sub": 2, "norm": "none"}).center == "median"
    assert DetectorConfig.from_dict(DetectorConfig().as_dict()).center == "front"
    with pytest.raises(ValueError, match="centre reference"):
        DetectorConfig(center="mean")
