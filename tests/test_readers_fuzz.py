"""Property tests over mangled bytes of every format: truncations, byte flips, header edits and
spliced chunks. Each read gives either a valid Frame or a CloudReadError, never another
exception and never a hang."""

from __future__ import annotations

import io
import shutil
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from PIL import Image

from annotator.clouds import CameraIntrinsics, CloudReadError, Frame, read_cloud, read_path, write_bag, write_ply
from annotator.clouds.paper import LabeledFrame, write_paper_json
from annotator.geometry import CuttingPlane

FUZZ = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow], database=None)
SMALL_DEPTH = CameraIntrinsics(fx=30.0, fy=30.0, cx=15.5, cy=11.5, width=32, height=24, depth_scale=1000.0)
_rng = np.random.default_rng(3)


def _frame(n=24, colors=True, shape=None):
    pts = np.round(_rng.normal(size=(n, 3)), 2).astype(np.float32)
    pts[1] = np.nan
    cols = _rng.integers(0, 256, size=(n, 3)).astype(np.uint8) if colors else None
    return Frame(pts, cols, shape=shape, camera_id="cam", capture_time=10.0)


def _pcd_bytes(encoding: str) -> bytes:
    from pypcd4 import Encoding, PointCloud

    n = 64
    xyz = np.round(_rng.normal(size=(n, 3)), 1).astype(np.float32)
    rgba = np.full(n, 0xFF336699, np.uint32)
    pc = PointCloud.from_points([xyz[:, 0], xyz[:, 1], xyz[:, 2], rgba], ("x", "y", "z", "rgba"),
                                (np.float32, np.float32, np.float32, np.uint32))
    pc.metadata = pc.metadata.derive(width=8, height=8)
    buf = io.BytesIO()
    pc.save(buf, encoding=Encoding(encoding))
    data = buf.getvalue()
    assert f"DATA {encoding}".encode() in data
    return data


def _file_bytes(write) -> bytes:
    with tempfile.TemporaryDirectory() as d:
        p = write(Path(d))
        return p.read_bytes()


def _png_bytes() -> bytes:
    depth = _rng.integers(0, 4000, size=(24, 32)).astype(np.uint16)
    buf = io.BytesIO()
    Image.fromarray(depth).save(buf, format="PNG")
    return buf.getvalue()


def _npy_bytes() -> bytes:
    buf = io.BytesIO()
    np.save(buf, np.concatenate([_frame(16, colors=False).points, _rng.integers(0, 256, (16, 3))], axis=1))
    return buf.getvalue()


def _npz_bytes() -> bytes:
    buf = io.BytesIO()
    f = _frame(16)
    np.savez(buf, points=f.points, colors=f.colors)
    return buf.getvalue()


def _header_len(data: bytes) -> int:
    for marker in (b"DATA ascii\n", b"DATA binary\n", b"DATA binary_compressed\n", b"end_header\n"):
        i = data.find(marker)
        if i >= 0:
            return i + len(marker)
    return min(len(data), 128)


SEEDS = {
    "pcd-ascii": (".pcd", _pcd_bytes("ascii")),
    "pcd-binary": (".pcd", _pcd_bytes("binary")),
    "pcd-binary_compressed": (".pcd", _pcd_bytes("binary_compressed")),
    "ply-ascii": (".ply", _file_bytes(lambda d: write_ply(d / "a.ply", _frame(), text=True))),
    "ply-binary": (".ply", _file_bytes(lambda d: write_ply(d / "a.ply", _frame(shape=(4, 6))))),
    "png-depth": (".png", _png_bytes()),
    "npy": (".npy", _npy_bytes()),
    "npz": (".npz", _npz_bytes()),
    "bag-ros1": (".bag", _file_bytes(lambda d: write_bag(d / "a.bag", [_frame(12, shape=(3, 4)), _frame(5)]))),
}


@st.composite
def mangled(draw, seed: bytes) -> bytes:
    data = bytearray(seed)
    head = _header_len(seed)
    kind = draw(st.sampled_from(["truncate", "flip", "header", "splice"]))
    if kind == "truncate":
        return bytes(data[: draw(st.integers(0, len(data) - 1))])
    if kind == "flip":
        for _ in range(draw(st.integers(1, 8))):
            hi = head if draw(st.booleans()) else len(data)
            i = draw(st.integers(0, max(hi - 1, 0)))
            data[i] ^= draw(st.integers(1, 255))
        return bytes(data)
    if kind == "header":
        i = draw(st.integers(0, max(head - 1, 0)))
        j = draw(st.integers(i, min(head, i + 12)))
        repl = draw(
            st.binary(max_size=12)
            | st.text(alphabet="0123456789 -.e\nxyzrgbaFUI_", max_size=12).map(str.encode)
            | st.sampled_from([b"99999999999", b"0", b"-1", b"4294967295", b"nan", b"\n\n"])
        )
        data[i:j] = repl
        return bytes(data)
    i = draw(st.integers(0, len(data) - 1))
    j = draw(st.integers(i, min(len(data), i + 64)))
    if draw(st.booleans()):
        del data[i:j]
    else:
        data[i:i] = data[i:j]
    return bytes(data)


def _check(result) -> None:
    """A result that is not an error must be a sound Frame."""
    frames = [lf.frame for lf in result] if isinstance(result, list) else [result]
    for f in frames:
        assert isinstance(f, Frame)
        assert f.points.dtype == np.float32 and f.points.ndim == 2 and f.points.shape[1] == 3
        assert f.n_valid > 0
        assert f.colors is None or (f.colors.dtype == np.uint8 and f.colors.shape == f.points.shape)
        assert f.shape is None or f.shape[0] * f.shape[1] == f.n_points


def _read_bytes_as(suffix: str, data: bytes):
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / f"x{suffix}"
        p.write_bytes(data)
        try:
            if suffix == ".png":
                result = read_cloud(p, intrinsics=SMALL_DEPTH)
            elif suffix == ".bag":
                result = read_path(p)
            else:
                result = read_cloud(p)
        except CloudReadError as exc:
            assert str(p) in str(exc)
            return
        _check(result)


@pytest.mark.timeout(60)
@pytest.mark.parametrize("fmt", sorted(SEEDS))
def test_mangled_bytes_give_frame_or_cloud_read_error(fmt):
    suffix, seed = SEEDS[fmt]
    _read_bytes_as(suffix, seed)  # the seed itself reads

    @FUZZ
    @given(mangled(seed))
    def run(data):
        _read_bytes_as(suffix, data)

    run()


_PAPER_JSON = _file_bytes(lambda d: write_paper_json(d / "a.json", [CuttingPlane([0.1, 0.2, 0.3], [0, 0.6, 0.8])] * 2))
_PAPER_PLY = _file_bytes(lambda d: write_ply(d / "a.ply", _frame(colors=False)))


@pytest.mark.timeout(60)
@given(mangled(_PAPER_JSON))
@FUZZ
def test_mangled_paper_json_gives_planes_or_cloud_read_error(data):
    with tempfile.TemporaryDirectory() as d:
        (Path(d) / "a.ply").write_bytes(_PAPER_PLY)
        (Path(d) / "a.json").write_bytes(data)
        try:
            (lf,) = read_path(d)
        except CloudReadError as exc:
            assert "a.json" in str(exc)
            return
        assert isinstance(lf, LabeledFrame)
        for plane in lf.planes:
            assert np.isclose(np.linalg.norm(plane.nz), 1.0) and np.all(np.isfinite(plane.p0))


@pytest.fixture(scope="module")
def ros2_bag(tmp_path_factory):
    return write_bag(tmp_path_factory.mktemp("ros2") / "rec", [_frame(12, shape=(3, 4))], ros2=True)


@pytest.mark.timeout(60)
@pytest.mark.parametrize("member", ["metadata.yaml", "rec.db3"])
def test_mangled_ros2_bag_gives_frames_or_cloud_read_error(ros2_bag, member):
    seed = (ros2_bag / member).read_bytes()
    assert len(read_path(ros2_bag)) == 1

    @settings(FUZZ, max_examples=20)
    @given(mangled(seed))
    def run(data):
        with tempfile.TemporaryDirectory() as d:
            copy = Path(d) / "rec"
            shutil.copytree(ros2_bag, copy)
            (copy / member).write_bytes(data)
            try:
                result = read_path(copy)
            except CloudReadError as exc:
                assert str(copy) in str(exc)
                return
            _check(result)

    run()


def test_deeply_nested_intrinsics_json_is_a_cloud_read_error(tmp_path):
    """As for paper label files: JSON nested too deep for the parser is an error naming the file."""
    depth = np.zeros((424, 512), dtype=np.uint16)
    Image.fromarray(depth).save(tmp_path / "k_depth.png")
    (tmp_path / "k_depth.intrinsics.json").write_text("[" * 100_000)
    with pytest.raises(CloudReadError, match=r"k_depth\.intrinsics\.json: intrinsics file is not JSON"):
        read_cloud(tmp_path / "k_depth.png")
