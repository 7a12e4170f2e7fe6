"""The readers on every shared real file: Kinect PCD frames, the TUM depth+colour pair, all
real_ears and all linemod_ape samples (paper layout)."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
from PIL import Image

from annotator.clouds import TUM_RGBD, CloudReadError, read_cloud, read_paper_dir, read_path

PCD_FILES = ["office1.pcd", "milk_cartoon_all_small_clorox.pcd"]


@pytest.fixture(scope="module")
def kinect(shared_data):
    return shared_data / "kinect_frames"


@pytest.mark.parametrize("name", PCD_FILES)
def test_kinect_pcd_is_organized_640x480_with_nan_masked(kinect, name):
    frame = read_cloud(kinect / name)
    assert frame.shape == (480, 640)
    assert frame.n_points == 640 * 480
    invalid = ~frame.valid
    # missing depth stays in place as NaN rows (not dropped, not zero)
    assert 0.05 < invalid.mean() < 0.4
    assert np.isnan(frame.points[invalid]).all()
    z = frame.points[frame.valid, 2]
    assert z.min() > 0.3 and z.max() < 10.0  # Kinect range, metres, z forward
    # Row-major pixel order: a pinhole fit of pixel column/row against x/z, y/z must be exact
    # (these Kinect V1 frames were made with fx = fy = 525).
    h, w = frame.shape
    u = np.tile(np.arange(w), h)[frame.valid]
    v = np.repeat(np.arange(h), w)[frame.valid]
    p = frame.valid_points().astype(np.float64)
    for coord, pix in ((0, u), (1, v)):
        a = np.stack([p[:, coord] / p[:, 2], np.ones(len(p))], axis=1)
        (f, c), res, *_ = np.linalg.lstsq(a, pix, rcond=None)
        assert f == pytest.approx(525.0, abs=0.5)
        assert np.sqrt(res[0] / len(p)) < 0.01  # pixels
    # and the pixel lookup maps to the same point
    i = int(np.flatnonzero(frame.valid)[len(p) // 2])
    assert frame.pixel_index(i // w, i % w) == i


@pytest.mark.parametrize("name", PCD_FILES)
def test_kinect_pcd_colours_are_sane_and_match_the_packed_field(kinect, name):
    from pypcd4 import PointCloud

    frame = read_cloud(kinect / name)
    assert frame.colors is not None and frame.colors.dtype == np.uint8 and frame.colors.shape == (307200, 3)
    cols = frame.colors[frame.valid].astype(np.float64)
    assert np.all((cols.mean(axis=0) > 20) & (cols.mean(axis=0) < 235))
    assert np.all(cols.std(axis=0) > 10)  # a real image, not a constant
    # rgb (packed float32) and rgba (uint32) both decode like pypcd4's own decoder
    raw = PointCloud.from_path(kinect / name)
    field = "rgb" if "rgb" in raw.fields else "rgba"
    assert field == ("rgb" if name == "office1.pcd" else "rgba")
    np.testing.assert_array_equal(frame.colors, PointCloud.decode_rgb(raw.pc_data[field]))
    assert frame.metadata["encoding"] == "binary_compressed"


def test_tum_depth_png_with_colour_gives_hand_computed_points(kinect):
    frame = read_cloud(kinect / "tum_depth.png", intrinsics=TUM_RGBD, color=kinect / "tum_color.png")
    raw = np.asarray(Image.open(kinect / "tum_depth.png")).astype(np.float64)
    rgb = np.asarray(Image.open(kinect / "tum_color.png").convert("RGB"))
    assert frame.shape == (480, 640) and frame.n_points == 640 * 480
    assert frame.intrinsics == TUM_RGBD
    # invalid (0) pixels are NaN in place
    assert np.array_equal(~frame.valid, (raw == 0).reshape(-1))
    rng = np.random.default_rng(0)
    vs, us = np.nonzero(raw)
    for k in rng.choice(len(vs), 6, replace=False):
        v, u = int(vs[k]), int(us[k])
        z = raw[v, u] / 5000.0
        expected = [(u - 319.5) * z / 525.0, (v - 239.5) * z / 525.0, z]
        got = frame.points[frame.pixel_index(v, u)]
        np.testing.assert_allclose(got, expected, rtol=1e-6, atol=1e-6)
        np.testing.assert_array_equal(frame.colors[v * 640 + u], rgb[v, u])


def test_tum_depth_png_intrinsics_from_json_and_sidecars(kinect, tmp_path):
    ref = read_cloud(kinect / "tum_depth.png", intrinsics=TUM_RGBD)
    spec = tmp_path / "tum.json"
    spec.write_text(json.dumps({"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "depth_scale": 5000}))
    via_json = read_cloud(kinect / "tum_depth.png", intrinsics=spec)
    np.testing.assert_array_equal(via_json.points, ref.points)
    assert ref.colors is None
    # without intrinsics a 640x480 image is refused (Kinect V2 defaults are 512x424)
    with pytest.raises(CloudReadError, match="no intrinsics"):
        read_cloud(kinect / "tum_depth.png")
    # read_path: intrinsics from NAME.intrinsics.json, colour found by name (depth -> color)
    shutil.copy(kinect / "tum_depth.png", tmp_path / "tum_depth.png")
    shutil.copy(kinect / "tum_color.png", tmp_path / "tum_color.png")
    shutil.copy(spec, tmp_path / "tum_depth.intrinsics.json")
    (lf,) = read_path(tmp_path / "tum_depth.png")
    assert lf.name == "tum_depth" and lf.planes == ()
    np.testing.assert_array_equal(lf.frame.points, ref.points)
    assert lf.frame.colors is not None and lf.frame.colors.shape == (307200, 3)


def _raw_labels(path):
    return [
        (np.array([e["pos"][a] for a in "xyz"]), np.array([e["orn"][a] for a in "xyz"]))
        for e in json.loads(path.read_text())
    ]


def test_all_real_ears(shared_data):
    root = shared_data / "real_ears"
    samples = read_paper_dir(root)
    plys = sorted(p.stem for p in root.glob("*.ply"))
    assert [s.name for s in samples] == plys and len(samples) == 70
    counts = [s.frame.n_points for s in samples]
    # the data README gives 1,084-1,937 points per crop (the shared 70 span 1,110-1,937)
    assert 1084 <= min(counts) and max(counts) == 1937
    assert len(set(counts)) > 30  # genuinely different crops
    for s in samples:
        assert s.frame.shape is None and s.frame.colors is None
        assert s.frame.n_valid == s.frame.n_points
        assert len(s.planes) == 1
        (p0, nz), = _raw_labels(root / f"{s.name}.json")
        plane = s.planes[0]
        assert np.linalg.norm(plane.nz) == pytest.approx(1.0, abs=1e-12)
        np.testing.assert_array_equal(plane.p0, p0)
        np.testing.assert_allclose(plane.nz, nz, atol=1e-6)  # stored normals are unit to float32 precision
        # P0 lies near the crop (README: crops ~0.29 x 0.21 x 0.23 m around their centre)
        assert np.linalg.norm(plane.p0) < 0.2
        ext = s.frame.points.max(axis=0) - s.frame.points.min(axis=0)
        assert np.all(ext < 0.5) and np.all(ext > 0.05)


def test_all_linemod_ape(shared_data):
    root = shared_data / "linemod_ape"
    samples = read_path(root)
    assert len(samples) == 64
    assert [s.name for s in samples] == sorted(p.stem for p in root.glob("*.ply"))
    for s in samples:
        assert s.frame.n_points == 1024 and s.frame.n_valid == 1024
        assert len(s.planes) == 1
        assert np.linalg.norm(s.planes[0].nz) == pytest.approx(1.0, abs=1e-12)
        # camera frame, metres: the object sits in front of the camera and P0 near its points
        z = s.frame.points[:, 2]
        assert 0.3 < np.median(z) < 2.0
        assert np.linalg.norm(s.planes[0].p0 - s.frame.points.mean(axis=0)) < 0.1


def test_read_path_on_one_real_ply_gets_its_planes(shared_data):
    (lf,) = read_path(shared_data / "real_ears" / "ear_000.ply")
    (p0, _), = _raw_labels(shared_data / "real_ears" / "ear_000.json")
    assert lf.name == "ear_000" and len(lf.planes) == 1
    np.testing.assert_array_equal(lf.planes[0].p0, p0)
