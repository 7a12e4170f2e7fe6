"""The detector's 3D centre and training data (issue 25): the depth offset is measured from the
nearest surface about the centre's pixel, not from a median across a depth edge; detectors
trained before keep their median; the generator's partly visible ears become ROIs without a
reference (left out of the detector's training and evaluation); the upright household
objects of the training clutter."""

from __future__ import annotations

import numpy as np
import pytest

from annotator.model.detect_clutter import _upright
from annotator.model.detect_net import DetectorConfig
from annotator.model.detect_train import _targets, select_frames
from annotator.model.detector import center_from_window, front_cluster
from annotator.store import LabelStore
import annotator.synth.dataset as ds
from annotator.synth.dataset import SplitPlan, scene_seed, write_splits
from annotator.synth.generator import SceneConfig, generate_scene


def test_the_centre_is_measured_from_the_surface_in_front_not_across_the_depth_edge():
    grid = np.full((20, 20, 3), np.nan, np.float32)
    vv, uu = np.mgrid[0:20, 0:20]
    grid[..., 0], grid[..., 1] = (uu - 10) * 0.003, (vv - 10) * 0.003
    grid[..., 2] = np.where(uu < 9, 1.50, 1.62)  # an ear's edge at 1.50 m over the head at 1.62 m
    grid[10, 8] = np.nan
    win = grid[8:13, 8:13].reshape(-1, 3)
    assert front_cluster(win)[2] == pytest.approx(1.50)
    assert center_from_window(grid, 10, 10, how="front")[2] == pytest.approx(1.50)
    assert center_from_window(grid, 10, 10)[2] == pytest.approx(1.62)  # the median (default): on the head
    c = center_from_window(grid, 10, 10, dz_m=0.02, how="front")
    assert c[2] == pytest.approx(1.52)
    assert np.linalg.norm(np.cross(c, center_from_window(grid, 10, 10, how="front"))) < 1e-9  # along its ray
    assert front_cluster(np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 1.01]]))[2] == pytest.approx(1.005)  # fewer than 3
    assert front_cluster(np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 2.0], [0.0, 0.0, 3.0]]))[2] == pytest.approx(2.0)  # scattered
    assert center_from_window(np.full((5, 5, 3), np.nan, np.float32), 2, 2) is None

    # any reference rule of the window's points (benchmarks/detect_rules.py compares them)
    c = center_from_window(grid, 10, 10, dz_m=0.01, how=lambda w: np.percentile(w, 10, axis=0))
    assert c[2] == pytest.approx(1.51)


def test_a_detector_trained_before_the_choice_of_reference_keeps_the_median():
    assert DetectorConfig.from_dict({"widths": [16, 32, 64], "sub": 2, "norm": "none"}).center == "median"
    assert DetectorConfig.from_dict(DetectorConfig(center="front").as_dict()).center == "front"
    with pytest.raises(ValueError, match="centre reference"):
        DetectorConfig(center="mean")


def test_offsets_and_depth_are_learnt_on_the_cells_around_the_peak():
    grid = np.full((40, 40, 3), np.nan, np.float32)
    vv, uu = np.mgrid[0:40, 0:40]
    grid[..., 0], grid[..., 1], grid[..., 2] = (uu - 20) * 0.005, (vv - 20) * 0.005, 1.5
    ear = np.array([[0.0, 0.0, 1.48]])
    _, _, regs = _targets(grid, ear, np.array([[21.0, 19.0, 1.0]]), np.zeros((0, 3)), 20, 20)
    assert len(regs) == 9  # the peak cell (row 10, column 10; the centre at 9.5, 10.5) and its 8 neighbours
    rows = np.array(regs)
    np.testing.assert_allclose(rows[:, 1] + rows[:, 2], 10.5)  # each cell's offset leads to the same pixel
    np.testing.assert_allclose(rows[:, 0] + rows[:, 3], 9.5)
    np.testing.assert_allclose(rows[:, 4], -0.4)  # the same depth target: 2 cm in front of the median
    assert rows[:, 5].max() == pytest.approx(np.exp(-0.25)) and rows[:, 5].min() == pytest.approx(np.exp(-4.5 / 2))
    assert len(_targets(grid, ear, np.array([[21.0, 19.0, 1.0]]), np.zeros((0, 3)), 20, 20, reg_radius=0)[2]) == 1


#: Dataset seed 2, animal 8: its left view sees the right ear on 133 pixels (75 % of it), below
#: the generator's 150-pixel limit (found while looking at a detector's false detections).
PARTIAL_SCENE = (2, 8)


def test_partly_visible_ears_become_rois_without_a_reference_left_out_of_training(tmp_path, monkeypatch):
    seed = scene_seed(*PARTIAL_SCENE)
    plain = generate_scene(seed)
    views = generate_scene(seed, SceneConfig(partial_min_pixels=20))
    assert [v.partial for v in plain] == [[], []]
    left = views[0]
    assert [e.roi_id for e in left.partial] == ["ear_right"] and 20 <= left.partial[0].n_points < 150
    assert [e.roi_id for e in left.ears] == [e.roi_id for e in plain[0].ears]  # the same scene, the same ears
    np.testing.assert_array_equal(left.frame.points, plain[0].frame.points)
    with pytest.raises(ValueError, match="partial_min_pixels"):
        SceneConfig(partial_min_pixels=-1)

    store = tmp_path / "p.h5"
    monkeypatch.setattr(ds, "scene_seed", lambda _seed, _index: seed)  # a store of that one animal
    summary = write_splits(store, [SplitPlan("", SceneConfig(partial_min_pixels=20), n_animals=1)], 0, progress=False)
    assert summary.n_partial == 1 and "1 partly visible ears" in str(summary)
    with LabelStore(store, readonly=True) as s:
        fid = f"{left.group}_left"
        assert {r.roi_id for r in s.rois(fid)} == {"ear_left", "ear_right"}
        assert {r.roi_id for r in s.references(fid)} == {"ear_left"}
        targets, _ = select_frames(s, "references")
    t = {t.frame_id: t for t in targets}[fid]
    assert t.ear_ids == ("ear_left",) and len(t.ignore) == 1  # neither ear nor background


@pytest.mark.parametrize("bottle", [True, False])
def test_upright_clutter_objects_stand_in_the_window(bottle):
    rng = np.random.default_rng(3)
    v, u = np.mgrid[0:64, 0:80].astype(np.float32)
    d = np.stack([(u - 40) / 90.0, (v - 32) / 90.0, np.ones_like(u)], axis=-1)
    items = _upright(d, np.array([0.0, 0.0, 1.2]), 0.3, bottle, rng)
    assert len(items) >= 2
    body = items[0][0]
    assert np.isfinite(body[32, 40]) and 1.0 < body[32, 40] < 1.2  # the object's front, about its centre
    assert all(t.shape == (64, 80) and len(c) == 3 for t, c in items)


def test_a_frame_without_colour_gets_the_features_training_gave_colourless_samples():
    """Training feeds its colourless samples (one in five) as zero colours; a frame without
    colour at inference must look the same to the network (until 2026-12-25 it did not: its RGB
    features were 0 instead of -0.5, 8 fewer of the 237 validation ears found without colour)."""
    import torch

    from annotator.model.detect_net import features

    rng = np.random.default_rng(3)
    pts = rng.uniform(-0.2, 0.2, (1, 12, 16, 3)).astype(np.float32)
    pts[..., 2] += 1.5
    pts[0, 2, 3] = np.nan
    p = torch.from_numpy(pts)
    none, zeros = features(p, None), features(p, torch.zeros_like(p))
    assert torch.equal(none, zeros)
    assert float(none[0, 6:, 5, 5].max()) == -0.5 and float(none[0, 6:, 2, 3].abs().max()) == 0.0  # invalid: 0
