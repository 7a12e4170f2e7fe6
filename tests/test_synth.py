"""Synthetic scenes: determinism, frame conventions, ground truth, occlusion, the noise model,
simulated annotators."""

from __future__ import annotations

import math

import numpy as np
import pytest

from annotator.clouds.camera import KINECT_V2, depth_to_points, project_points
from annotator.geometry import CuttingPlane, compare_planes, summarize_errors
from annotator.synth import KinectNoise, SceneConfig, SimAnnotator, generate_scene
from annotator.synth.head import CUT_HEIGHT_M, LABEL_EAR, LABEL_HEAD, LABEL_SNOUT, build_head, sample_head_params
from annotator.synth.kinect import BeltPlane, apply_tof_noise, rasterize
from annotator.synth.shapes import Surface

SEEDS = range(10)


@pytest.fixture(scope="module")
def scenes() -> dict[int, list]:
    return {s: generate_scene(s) for s in SEEDS}


def _empty_surface() -> Surface:
    z3 = np.zeros((0, 3), np.float32)
    return Surface(z3, z3, z3, np.zeros(0, np.int16), np.zeros(0, bool), np.zeros(0, np.float32))


def _wall(z: float, tilt_deg: float = 0.0, half: float = 20.0) -> BeltPlane:
    """A big plane at depth z (camera frame), tilted about the camera's y axis by tilt_deg."""
    t = math.radians(tilt_deg)
    return BeltPlane(origin=np.array([0.0, 0.0, z]), u=np.array([math.cos(t), 0.0, math.sin(t)]),
                     v=np.array([0.0, 1.0, 0.0]), half_u=half, half_v=half, albedo=(0.5, 0.5, 0.5), label=1)


def _render(planes, noise: KinectNoise, seed: int = 0) -> np.ndarray:
    raster = rasterize(_empty_surface(), KINECT_V2, np.array([0.0, 0.0, -1.0]), tuple(planes))
    depth, _, _ = apply_tof_noise(raster, noise, np.random.default_rng(seed))
    return depth


# ------------------------------------------------------------------ determinism and conventions


def test_same_seed_gives_identical_frames_and_ground_truth(scenes):
    again = generate_scene(3)
    for a, b in zip(scenes[3], again):
        assert a.frame.points.tobytes() == b.frame.points.tobytes()
        assert a.frame.colors.tobytes() == b.frame.colors.tobytes()
        assert [e.roi_id for e in a.ears] == [e.roi_id for e in b.ears]
        for ea, eb in zip(a.ears, b.ears):
            assert ea.reference == eb.reference
            assert np.array_equal(ea.center, eb.center)


def test_different_seeds_differ(scenes):
    a, b = scenes[0][0].frame, scenes[1][0].frame
    assert a.points.tobytes() != b.points.tobytes()
    assert not np.allclose(scenes[0][0].ears[0].reference.p0, scenes[1][0].ears[0].reference.p0)


def test_frames_follow_the_kinect_v2_conventions(scenes):
    for seed, views in scenes.items():
        assert [v.frame.camera_id for v in views] == ["left", "right"]
        assert views[0].group == views[1].group
        for v in views:
            f = v.frame
            assert f.shape == (424, 512) and f.n_points == 424 * 512
            assert f.intrinsics == KINECT_V2
            assert f.source == f"synth:seed={seed}:camera={f.camera_id}"
            assert f.points.dtype == np.float32 and f.colors.dtype == np.uint8
            # organized: x, y are exactly what depth_to_points makes of z (the store keeps depth only)
            z = f.points[:, 2].reshape(f.shape)
            rebuilt = depth_to_points(z, KINECT_V2)
            fin = f.valid
            assert np.array_equal(rebuilt[fin], f.points[fin])
            # invalid pixels: NaN in all three coordinates, masked, black; depth in whole millimetres
            assert np.all(np.isnan(f.points[~fin]))
            assert not np.any(np.isfinite(f.points[~fin]).any(axis=1))
            assert np.all(f.colors[~fin] == 0)
            assert 0.05 < fin.mean() < 0.8  # a head on a belt strip, nothing beyond it
            mm = f.points[fin, 2].astype(np.float64) * 1000.0
            assert np.max(np.abs(mm - np.rint(mm))) < 1e-3
            assert 0.5 <= np.nanmin(z) and np.nanmax(z) <= 4.5


# ------------------------------------------------------------------ ground truth


def test_every_visible_ear_has_its_reference_at_the_ear_base(scenes):
    n_ears = 0
    near_p0 = []
    for views in scenes.values():
        for v in views:
            assert len({e.roi_id for e in v.ears}) == len(v.ears)
            for ear in v.ears:
                n_ears += 1
                pts = v.frame.points[(v.labels == LABEL_EAR[ear.roi_id]).ravel()].astype(np.float64)
                assert len(pts) == ear.n_points >= SceneConfig().min_visible_pixels
                p0, nz = ear.reference.p0, ear.reference.nz
                d = np.linalg.norm(pts - p0, axis=1)
                # P0 within a few cm of the ear's points, but in front of the skin (middle of the base)
                assert d.min() < 0.05, (ear.roi_id, d.min())
                near_p0.append(d.min())
                # nz points out towards the ear: most of the ear is on the positive side of the cut
                assert np.mean((pts - p0) @ nz > 0) > 0.5
                # the ROI centre is a detector-like centroid of the visible ear points, not P0
                assert np.allclose(ear.center, pts.mean(axis=0))
                assert np.linalg.norm(ear.center - p0) > 0.005
                assert 0.0 < ear.visible_fraction <= 1.0
    assert n_ears >= 2 * len(scenes)
    # like the real crops (median 26 mm from the nearest point), P0 sits off the surface
    assert 0.01 < float(np.median(near_p0)) < 0.04


def test_the_reference_cut_is_a_fixed_height_over_the_head_for_every_ear():
    # The reference must follow from the visible anatomy: no hidden per-ear randomness in P0
    # (it used to be 18-28 mm out, drawn at random). An ear whose axis never rises that far
    # (bent forward early) takes P0 a quarter of the way along its axis instead.
    heights = []
    for seed in range(12):
        head = build_head(sample_head_params(np.random.default_rng(seed)))
        heights += [float((a.p0 - a.root) @ a.head_normal) for a in head.ears]
    heights = np.array(heights)
    rising = heights >= CUT_HEIGHT_M - 1e-9
    assert rising.mean() > 0.6
    # P0 is the first axis sample at or above the height: within one ~2 mm step of it
    assert np.all(heights[rising] < CUT_HEIGHT_M + 0.0025), heights[rising].max()
    assert np.all(heights[~rising] > 0.012), heights[~rising]


def test_ear_ids_are_anatomical_and_stable_across_views(scenes):
    for views in scenes.values():
        by_id = [{e.roi_id: e for e in v.ears} for v in views]
        for roi in set(by_id[0]) & set(by_id[1]):
            a, b = by_id[0][roi].reference, by_id[1][roi].reference
            # the same anatomical point seen from two cameras: same distance to the other ear's P0 etc.
            wa = views[0].frame.extrinsics
            wb = views[1].frame.extrinsics
            pa = wa[:3, :3] @ a.p0 + wa[:3, 3]
            pb = wb[:3, :3] @ b.p0 + wb[:3, 3]
            assert np.allclose(pa, pb, atol=1e-9)
            assert np.allclose(wa[:3, :3] @ a.nz, wb[:3, :3] @ b.nz, atol=1e-9)
    # the left camera sees the animal's left ear
    assert all(any(e.roi_id == "ear_left" for e in views[0].ears) for views in scenes.values())


def test_self_occlusion_hides_part_of_an_ear_base(scenes):
    """Some ears are seen while the head (cranium or snout) stands in front of part of their
    base: the pixel of the base's centre P0 shows the head, nearer than P0."""
    found, partly = [], []
    for seed, views in scenes.items():
        for v in views:
            depth = v.frame.points[:, 2].reshape(v.frame.shape)
            for ear in v.ears:
                u, vv = np.rint(project_points(ear.reference.p0[None], KINECT_V2)[0]).astype(int)
                if not (0 <= u < 512 and 0 <= vv < 424):
                    continue
                lab = v.labels[vv - 1:vv + 2, u - 1:u + 2]
                dep = depth[vv - 1:vv + 2, u - 1:u + 2]
                in_front = np.isin(lab, (LABEL_HEAD, LABEL_SNOUT)) & (dep < ear.reference.p0[2] - 0.01)
                if in_front.any():
                    found.append((seed, v.frame.camera_id, ear.roi_id))
                    assert ear.base_visible_fraction < 1.0
                if ear.base_hidden_by in ("head", "snout") and 0.0 < ear.base_visible_fraction < 0.9:
                    partly.append((seed, v.frame.camera_id, ear.roi_id))
    assert found, "no frame where the head hides an ear base's centre"
    assert partly, "no frame where the head hides part (not all) of an ear base"


# ------------------------------------------------------------------ the noise model


@pytest.mark.parametrize("z", [1.0, 2.0, 3.0])
def test_depth_noise_grows_with_range_as_configured(z):
    noise = KinectNoise()
    depth = _render([_wall(z)], noise, seed=int(z))
    centre = depth[162:262, 206:306].astype(np.float64)  # near the optical axis: ~ normal incidence
    assert np.all(np.isfinite(centre))
    expected = math.sqrt(noise.sigma(z) ** 2 + noise.quantization_m ** 2 / 12.0)
    measured = float(np.std(centre - z))
    assert abs(measured - expected) / expected < 0.1, (z, measured, expected)
    assert abs(float(np.mean(centre)) - z) < 5 * expected / math.sqrt(centre.size) + 1e-4


def test_depth_noise_grows_at_oblique_incidence():
    noise = KinectNoise()
    tilt = 60.0
    depth = _render([_wall(1.5, tilt_deg=tilt, half=5.0)], noise, seed=7)
    exact = _render([_wall(1.5, tilt_deg=tilt, half=5.0)], KinectNoise(sigma_1m=0.0, quantization_m=0.0, flying_prob=0.0,
                                                                      edge_dropout=0.0, grazing_start_deg=89.0))
    band = (slice(162, 262), slice(247, 267))  # rays within ~2 deg of the axis: incidence ~ the tilt
    resid = (depth[band] - exact[band]).astype(np.float64)
    z = exact[band].astype(np.float64)
    expected = np.sqrt(noise.sigma(z, math.cos(math.radians(tilt))) ** 2 + noise.quantization_m ** 2 / 12.0)
    ratio = float(np.std(resid / expected))
    assert abs(ratio - 1.0) < 0.1, ratio
    assert noise.sigma(1.5, 0.5) > 1.4 * noise.sigma(1.5)


def test_noise_free_model_is_exact():
    exact = KinectNoise(sigma_1m=0.0, quantization_m=0.0, flying_prob=0.0, edge_dropout=0.0)
    depth = _render([_wall(1.5)], exact)
    assert np.allclose(depth[np.isfinite(depth)], 1.5, atol=1e-6)


def test_flying_pixels_only_at_depth_edges():
    noise = KinectNoise(sigma_1m=0.0, quantization_m=0.0, edge_dropout=0.0, flying_prob=0.5)
    near = BeltPlane(origin=np.array([0.0, 0.0, 1.0]), u=np.array([1.0, 0, 0]), v=np.array([0, 1.0, 0]),
                     half_u=0.1, half_v=0.1, albedo=(1, 1, 1), label=2)
    depth = _render([near, _wall(2.0)], noise)
    mid = np.isfinite(depth) & (depth > 1.02) & (depth < 1.98)
    assert mid.sum() > 50  # mixed fore/background depths along the square's outline
    vv, uu = np.nonzero(mid)
    # all of them within a pixel of the square's outline (|x| or |y| = 0.1 m at 1 m)
    edge_u = np.abs(np.abs(uu - KINECT_V2.cx) - 0.1 * KINECT_V2.fx)
    edge_v = np.abs(np.abs(vv - KINECT_V2.cy) - 0.1 * KINECT_V2.fy)
    assert np.all(np.minimum(edge_u, edge_v) <= 2.0)
    # the configured share of the edge pixels: a 3x3 neighbourhood spans the edge on both its
    # sides, so two rings of pixels along the outline (~ 4 x 73 px each) are candidates
    n_edge = 2 * (4 * 2 * 0.1 * KINECT_V2.fx)
    assert 0.35 * n_edge < mid.sum() < 0.65 * n_edge, (mid.sum(), n_edge)


def test_returns_go_missing_at_grazing_incidence():
    noise = KinectNoise(grazing_start_deg=70.0, grazing_end_deg=86.0)
    steep = _render([_wall(2.0, tilt_deg=50.0, half=3.0)], noise)
    grazing = _render([_wall(2.0, tilt_deg=80.0, half=8.0)], noise)
    band = (slice(150, 270), slice(230, 280))  # ray angle ~ 0: incidence ~ the tilt
    assert np.isfinite(steep[band]).mean() > 0.99
    frac = np.isfinite(grazing[band]).mean()
    assert 0.25 < frac < 0.55, frac  # p(miss) = (80 - 70) / 16 = 0.625 at the centre


# ------------------------------------------------------------------ simulated annotators


def test_two_simulated_annotators_disagree_like_the_papers_raters():
    rng = np.random.default_rng(0)
    n = 4000
    nz = rng.normal(size=(n, 3))
    refs = [CuttingPlane(p, d) for p, d in zip(rng.uniform(-0.2, 0.2, (n, 3)) + [0, 0, 1.5], nz)]
    a, b = SimAnnotator("a", 1), SimAnnotator("a", 2)
    ra, rb = a.rng(1), b.rng(1)
    da = np.stack([a.demonstrate(r, ra).as_array() for r in refs])
    db = np.stack([b.demonstrate(r, rb).as_array() for r in refs])
    ref = np.stack([r.as_array() for r in refs])
    pair = summarize_errors(*compare_planes(da, db))
    assert abs(pair.position_mae_m - 0.009) < 0.0004, pair
    assert abs(pair.angle_mae_deg - 5.4) < 0.25, pair
    single = summarize_errors(*compare_planes(da, ref))
    assert abs(single.position_mae_m - a.position_sigma_m) < 0.0003
    assert abs(single.angle_mae_deg - a.angle_sigma_deg) < 0.2
    # independent streams per (name, round), reproducible per dataset seed
    assert not np.allclose(da, db)
    again = np.stack([a.demonstrate(r, a.rng(1)).as_array() for r in refs[:1]])
    assert np.array_equal(again, da[:1])


def test_sim_annotator_rejects_bad_settings():
    with pytest.raises(ValueError, match="round"):
        SimAnnotator("x", 0)
    with pytest.raises(ValueError, match="position_sigma_m"):
        SimAnnotator("x", 1, position_sigma_m=-1.0)
    with pytest.raises(ValueError, match="name"):
        SimAnnotator(" ", 1)


def test_hanging_heads_render_with_ground_truth():
    cfg = SceneConfig(hang_fraction=1.0)
    views = generate_scene(11, cfg)
    assert all(v.frame.metadata["pose"] == "hanging" for v in views)
    assert not np.any(np.isin(views[0].labels, (1,)))  # no belt under a hanging head
    ears = [(v, e) for v in views for e in v.ears]
    assert ears
    for v, e in ears:
        pts = v.frame.points[(v.labels == LABEL_EAR[e.roi_id]).ravel()]
        assert np.linalg.norm(pts - e.reference.p0, axis=1).min() < 0.05


@pytest.mark.parametrize("kwargs, field", [
    ({"camera_distance_m": (1.7, 1.3)}, "camera_distance_m"),
    ({"camera_distance_m": (0.3, 1.0)}, "0.5 m"),
    ({"hang_fraction": 1.5}, "hang_fraction"),
    ({"camera_elevation_deg": (30.0, 95.0)}, "camera_elevation_deg"),
    ({"spacing_m": 0.05}, "spacing_m"),
    ({"camera_roll_deg": -1.0}, "camera_roll_deg"),
])
def test_scene_config_rejects_bad_values(kwargs, field):
    with pytest.raises(ValueError, match=field):
        SceneConfig(**kwargs)


def test_a_low_frontal_camera_sees_the_face_hide_the_near_ears_base():
    """Seen from low in front (the validation tripod reaches such poses), the face stands
    between the camera and part of the base of the ear on the camera's own side."""
    cfg = SceneConfig(camera_elevation_deg=(15.0, 30.0), camera_azimuth_deg=(40.0, 60.0))
    hits = []
    for seed in range(6):
        for v in generate_scene(seed, cfg):
            near = "ear_left" if v.frame.camera_id == "left" else "ear_right"
            for e in v.ears:
                if e.roi_id == near and e.base_hidden_by in ("head", "snout"):
                    assert 0.0 <= e.base_visible_fraction < 0.95
                    hits.append((seed, v.frame.camera_id))
    assert hits
