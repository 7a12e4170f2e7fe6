"""The detector's 3D second stage (annotator.model.detect_refine): trained on toy frames it moves
centres that start several cm off (along the viewing ray, as the heat-map's depth errs) onto the
ears, tells ears from the wall behind them, and a detector run without it decodes as before."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from annotator.model.detect_net import CenterNet, DetectorConfig
from annotator.model.detect_refine import RefineConfig, RefineNet, crop_points, refine
from annotator.model.detect_refine_train import train_refiner
from annotator.model.detect_train import _Frames, select_frames
from annotator.store import LabelStore

from test_detector import SMALL, toy_store
from toy_frames import toy_frame


def test_crop_points_is_relative_to_the_centre_and_refuses_too_few():
    rng = np.random.default_rng(0)
    pts = rng.normal(0, 0.03, (500, 3)).astype(np.float32) + np.float32([0.1, 0.0, 1.0])
    x = crop_points(pts, np.array([0.1, 0.0, 1.0]), rng, radius=0.12, n=64)
    assert x.shape == (64, 3) and x.dtype == np.float32
    assert np.all(np.linalg.norm(x, axis=1) <= 1.0 + 1e-6)  # in units of the radius
    assert crop_points(pts, np.array([5.0, 0.0, 1.0]), rng) is None  # nothing there
    assert refine(RefineNet(), pts, [np.array([5.0, 0.0, 1.0])]) == [None]


@pytest.mark.numerics
def test_the_second_stage_moves_centres_onto_toy_ears_and_rejects_the_wall(tmp_path: Path):
    path = tmp_path / "t.h5"
    toy_store(path, 8, seed=21)
    with LabelStore(path, readonly=True) as s:
        targets, _ = select_frames(s, "references")
        frames = _Frames(s, targets, sub=1)
    torch.manual_seed(0)
    heat = CenterNet(DetectorConfig(widths=(4, 8, 16), sub=1)).eval()  # untrained: its peaks are negatives
    torch.set_num_threads(1)
    model, info = train_refiner(frames, heat, RefineConfig(augmentations=3, epochs=15, seed=0), clutter=0.0,
                                progress=False)
    assert info["positives"] > 0 and info["candidates"] > info["positives"]
    rng = np.random.default_rng(5)
    before, after, probs, wall = [], [], [], []
    for _ in range(6):
        f, ears = toy_frame(rng, n_ears=2, intrinsics=SMALL)
        pts = f.points[np.all(np.isfinite(f.points), axis=1)]
        on = []
        for c, _plane in ears:  # the ROI as the toy store marks it: the patch's surface point
            d = np.linalg.norm(pts - c, axis=1)
            on.append(pts[np.argmin(d)].astype(np.float64))
        starts = [c + c / np.linalg.norm(c) * rng.choice([-0.05, 0.05]) for c in on]
        for c, s0, r in zip(on, starts, refine(model, pts, starts)):
            before.append(np.linalg.norm(s0 - c))
            after.append(np.linalg.norm(r[0] - c))
            probs.append(r[1])
        # the wall, 20 cm or more from both ears, nearest the frame's middle row
        d_ears = np.min([np.linalg.norm(pts - c, axis=1) for c in on], axis=0)
        cand = pts[(pts[:, 2] > 1.3) & (d_ears > 0.2)]
        far = cand[np.argmin(np.abs(cand[:, 1]))]
        wall.append(refine(model, pts, [far])[0][1])
    # measured: 50 mm -> 8.8 mm mean, ear probabilities >= 0.85, the wall's <= 0.006
    assert np.mean(after) < 0.5 * np.mean(before), (np.mean(before), np.mean(after))
    assert min(probs) > 0.5 > np.mean(wall) and min(probs) > max(wall), (probs, wall)


def test_a_refined_detection_carries_the_pixel_of_its_new_centre():
    """The second stage moves a centre in 3D; the detection's pixel follows it (the grid pixel
    whose viewing ray passes nearest), not the heat-map peak's it started from."""
    from annotator.model.detector import pixel_of

    f, ears = toy_frame(np.random.default_rng(3), n_ears=2, intrinsics=SMALL)
    h, w = f.shape
    grid = f.points.reshape(h, w, 3)
    fx, fy, cx, cy = SMALL.fx, SMALL.fy, SMALL.cx, SMALL.cy
    for c, _plane in ears:
        u, v = pixel_of(grid, np.asarray(c, dtype=np.float64), 1)
        assert abs(u - (fx * c[0] / c[2] + cx)) <= 1.0 and abs(v - (fy * c[1] / c[2] + cy)) <= 1.0
        # a centre moved along its ray keeps its pixel; on a grid subsampled by 2, pixels scale
        assert pixel_of(grid, np.asarray(c) * 1.3, 1) == (u, v)
        u2, v2 = pixel_of(grid[::2, ::2], np.asarray(c, dtype=np.float64), 2)
        assert abs(u2 - u) <= 2.0 and abs(v2 - v) <= 2.0
