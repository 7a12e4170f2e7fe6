"""Every reader on files written here with the format's own library (pypcd4, plyfile, numpy,
pillow, rosbags), round trips of our writers, and the errors for bad input."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from PIL import Image

from annotator.clouds import (
    FORMATS,
    KINECT_V2,
    CloudReadError,
    Frame,
    read_bag,
    read_cloud,
    read_paper_dir,
    read_path,
    write_bag,
    write_paper_sample,
    write_ply,
)
from annotator.geometry import CuttingPlane

RNG = np.random.default_rng(7)


def _cloud(n=60, organized=None, colors=True, nan_rows=(2, 5)):
    pts = RNG.normal(size=(n, 3)).astype(np.float32)
    pts[:, 2] += 2.0
    for r in nan_rows:
        if r < n:
            pts[r] = np.nan
    cols = RNG.integers(0, 256, size=(n, 3)).astype(np.uint8) if colors else None
    return Frame(pts, cols, shape=organized, camera_id="kinect2", capture_time=1_700_000_123.5)


def _same_points(a, b):
    assert a.shape == b.shape
    assert np.array_equal(a.view(np.uint32), b.view(np.uint32)) or np.array_equal(a, b, equal_nan=True)


# ---------------------------------------------------------------------------------------- PLY
@pytest.mark.parametrize("text", [False, True], ids=["binary", "ascii"])
@pytest.mark.parametrize("colors", [True, False], ids=["rgb", "xyz"])
def test_ply_round_trip(tmp_path, text, colors):
    frame = _cloud(48, organized=(6, 8), colors=colors)
    path = write_ply(tmp_path / "c.ply", frame, text=text)
    back = read_cloud(path)
    np.testing.assert_array_equal(back.points, frame.points)  # NaN rows kept in place
    assert back.shape == (6, 8)  # organized survives through the header comment
    assert back.camera_id == "kinect2"
    if colors:
        np.testing.assert_array_equal(back.colors, frame.colors)
    else:
        assert back.colors is None
    head = path.read_bytes()[:200]
    assert (b"format ascii" if text else b"format binary_little_endian") in head
    assert not list(tmp_path.glob(".*tmp"))  # atomic write left no temporary behind


def test_ply_written_by_plyfile_big_endian_float_colours_and_faces(tmp_path):
    from plyfile import PlyData, PlyElement

    n = 30
    v = np.zeros(n, dtype=[("x", ">f8"), ("y", ">f8"), ("z", ">f8"), ("r", ">f4"), ("g", ">f4"), ("b", ">f4")])
    xyz = RNG.normal(size=(n, 3))
    for i, a in enumerate("xyz"):
        v[a] = xyz[:, i]
    rgb = RNG.random((n, 3))
    for i, a in enumerate("rgb"):
        v[a] = rgb[:, i]
    faces = np.array([([0, 1, 2],), ([2, 3, 4],)], dtype=[("vertex_indices", "i4", (3,))])
    PlyData([PlyElement.describe(v, "vertex"), PlyElement.describe(faces, "face")], byte_order=">").write(
        str(tmp_path / "m.ply")
    )
    frame = read_cloud(tmp_path / "m.ply")
    np.testing.assert_allclose(frame.points, xyz.astype(np.float32))
    np.testing.assert_array_equal(frame.colors, np.round(rgb * 255).astype(np.uint8))
    assert frame.metadata["encoding"] == "binary_big_endian"


def test_write_ply_replaces_atomically(tmp_path):
    path = tmp_path / "x.ply"
    write_ply(path, _cloud(10))
    write_ply(path, _cloud(20, colors=False, nan_rows=()))
    assert read_cloud(path).n_points == 20


# ---------------------------------------------------------------------------------- paper layout
def test_paper_sample_round_trip_is_lossless(tmp_path):
    frame = _cloud(100, colors=False, nan_rows=())
    planes = [CuttingPlane([0.01, -0.02, 0.7], [0.1, 0.9, -0.2]), CuttingPlane([0.1 / 3, 0.2, 0.3], [1, 1e-9, 0])]
    out = write_paper_sample(tmp_path / "set", "ear_007", frame, planes)
    write_paper_sample(out, "ear_002", _cloud(5, colors=False, nan_rows=()), np.array([[0, 0, 1, 0, 0, 1.0]]))
    got = read_paper_dir(out)
    assert [g.name for g in got] == ["ear_002", "ear_007"]
    s = got[1]
    assert s.frame.points.dtype == np.float32
    assert np.array_equal(s.frame.points.view(np.uint32), frame.points.view(np.uint32))  # bit-exact
    assert len(s.planes) == 2
    for a, b in zip(s.planes, planes):
        np.testing.assert_array_equal(a.p0, b.p0)
        np.testing.assert_allclose(a.nz, b.nz, rtol=0, atol=1e-15)
    doc = json.loads((out / "ear_007.json").read_text())
    assert set(doc[0]) == {"pos", "orn"} and doc[0]["orn"]["w"] == 0


def test_paper_round_trip_of_a_real_ear(shared_data, tmp_path):
    (src,) = read_path(shared_data / "real_ears" / "ear_000.ply")
    (back,) = read_paper_dir(write_paper_sample(tmp_path, src.name, src.frame, src.planes))
    assert np.array_equal(back.frame.points, src.frame.points)
    np.testing.assert_allclose(back.planes[0].as_array(), src.planes[0].as_array(), rtol=0, atol=1e-15)


def test_paper_dir_errors(tmp_path):
    write_ply(tmp_path / "a.ply", _cloud(10))
    with pytest.raises(CloudReadError) as err:
        read_paper_dir(tmp_path)
    assert err.value.path.endswith("a.ply") and "a.json" in err.value.problem
    bad_docs = {
        '{"pos": {"x": 0, "y": 0, "z": 0}}': "must be a list",
        "[1, 2]": "entry 0 must be an object",
        '[{"pos": {"x": 0, "y": 0, "z": 0}}]': "'orn'",
        '[{"pos": {"x": "0", "y": 0, "z": 0}, "orn": {"x": 0, "y": 0, "z": 1}}]': "pos.x must be a number",
        '[{"pos": {"x": 0, "y": 0, "z": 0}, "orn": {"x": 0, "y": 0, "z": 0, "w": 0}}]': "norm",
        "[{": "not JSON",
        "": "empty",
    }
    for text, problem in bad_docs.items():
        (tmp_path / "a.json").write_text(text)
        with pytest.raises(CloudReadError, match=problem) as err:
            read_paper_dir(tmp_path)
        assert err.value.path.endswith("a.json")
    (tmp_path / "a.json").write_text("[]")  # a cloud not labelled yet
    (lf,) = read_paper_dir(tmp_path)
    assert lf.planes == ()
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(CloudReadError, match="no NAME.ply"):
        read_path(empty)


def test_write_paper_sample_refuses_path_names(tmp_path):
    with pytest.raises(ValueError):
        write_paper_sample(tmp_path, "../evil", _cloud(5), [])


# ---------------------------------------------------------------------------------------- PCD
def _pypcd4_cloud(n, packed):
    from pypcd4 import PointCloud

    xyz = np.round(RNG.normal(size=(n, 3)), 1).astype(np.float32)  # compressible, so LZF is used
    xyz[3] = np.nan
    rgb = RNG.choice(np.array([[255, 0, 0], [10, 200, 30], [1, 2, 3]], np.uint8), size=n)
    packed_u32 = (rgb[:, 0].astype(np.uint32) << 16) | (rgb[:, 1].astype(np.uint32) << 8) | rgb[:, 2]
    if packed == "rgb":
        col = packed_u32.view(np.float32)
        types = (np.float32,) * 4
    else:
        col = packed_u32 | np.uint32(0xFF000000)
        types = (np.float32,) * 3 + (np.uint32,)
    pc = PointCloud.from_points([xyz[:, 0], xyz[:, 1], xyz[:, 2], col], ("x", "y", "z", packed), types)
    return pc, xyz, rgb


# (pypcd4 writes ascii floats as %.10f, which zeroes a packed-float rgb: that case is written by
# hand, PCL style, in test_pcd_ascii_packed_rgb_as_pcl_writes_it)
@pytest.mark.parametrize(
    "encoding, packed",
    [("binary", "rgb"), ("binary_compressed", "rgb"), ("ascii", "rgba"), ("binary", "rgba"), ("binary_compressed", "rgba")],
)
def test_pcd_encodings_and_colour_packings(tmp_path, encoding, packed):
    from pypcd4 import Encoding

    pc, xyz, rgb = _pypcd4_cloud(200, packed)
    path = tmp_path / "c.pcd"
    pc.save(path, encoding=Encoding(encoding))
    assert f"DATA {encoding}".encode() in path.read_bytes()[:400]
    frame = read_cloud(path)
    np.testing.assert_array_equal(frame.points, xyz)
    np.testing.assert_array_equal(frame.colors, rgb)
    assert frame.shape is None and frame.n_valid == 199
    assert frame.metadata["encoding"] == encoding


@pytest.mark.parametrize("as_int", [True, False], ids=["pcl-integer", "float-bits"])
def test_pcd_ascii_packed_rgb_as_pcl_writes_it(tmp_path, as_int):
    """PCL writes an ascii ``rgb`` float field as the packed integer (e.g. 16711680 = red)."""
    rgb = np.array([[255, 0, 0], [0, 255, 0], [1, 2, 3]], np.uint32)
    packed = (rgb[:, 0] << 16) | (rgb[:, 1] << 8) | rgb[:, 2]
    vals = [str(int(v)) for v in packed] if as_int else [repr(float(f)) for f in packed.view(np.float32)]
    body = "".join(f"{i}.5 {i} 1 {v}\n" for i, v in enumerate(vals))
    head = PCD_HEADER.replace("FIELDS x y z", "FIELDS x y z rgb").replace("SIZE 4 4 4", "SIZE 4 4 4 4")
    head = head.replace("TYPE F F F", "TYPE F F F F").replace("COUNT 1 1 1", "COUNT 1 1 1 1")
    head = head.replace("WIDTH 4", "WIDTH 3").replace("POINTS 4", "POINTS 3").replace("DATA binary", "DATA ascii")
    (tmp_path / "a.pcd").write_text(head + body)
    frame = read_cloud(tmp_path / "a.pcd")
    np.testing.assert_array_equal(frame.colors, rgb)
    np.testing.assert_array_equal(frame.points[:, 0], [0.5, 1.5, 2.5])


def test_pcd_organized_and_format_override(tmp_path):
    from pypcd4 import Encoding, PointCloud

    xyz = RNG.normal(size=(12, 3)).astype(np.float32)
    pc = PointCloud.from_xyz_points(xyz)
    pc.metadata = pc.metadata.derive(width=4, height=3)
    pc.save(tmp_path / "o.dat", encoding=Encoding.BINARY)
    with pytest.raises(CloudReadError, match="unknown file type '.dat'.*pcd"):
        read_cloud(tmp_path / "o.dat")
    frame = read_cloud(tmp_path / "o.dat", format="pcd")
    assert frame.shape == (3, 4) and frame.colors is None
    np.testing.assert_array_equal(frame.points, xyz)


PCD_HEADER = (
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
    "WIDTH 4\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA binary\n"
)


@pytest.mark.parametrize(
    "content, problem",
    [
        (b"", "empty file"),
        (PCD_HEADER.encode() + b"\0" * 20, "truncated"),
        (PCD_HEADER.replace("FIELDS x y z", "FIELDS x y q").encode() + b"\0" * 48, "no 'z' field"),
        (PCD_HEADER.replace("TYPE F F F", "TYPE F F X").encode() + b"\0" * 48, "bad PCD header"),
        (PCD_HEADER.replace("SIZE 4 4 4", "SIZE 4 4 2").encode() + b"\0" * 48, "field 'z' has an unknown type: TYPE F SIZE 2"),
        (PCD_HEADER.replace("POINTS 4", "POINTS 5").encode() + b"\0" * 60, "WIDTH 4 x HEIGHT 1 != POINTS 5"),
        (PCD_HEADER.replace("DATA binary\n", "").encode(), "no DATA line"),
        (b"hello world\n" * 3, "not a PCD header"),
        (PCD_HEADER.encode() + np.full(12, np.nan, np.float32).tobytes(), "no finite point"),
        (PCD_HEADER.replace("binary", "binary_compressed").encode() + b"\x10\0\0\0\x30\0\0\0abc", "truncated"),
        (PCD_HEADER.replace("binary", "ascii").encode() + b"1 2 3\n4 5 6\n", "ascii"),
    ],
    ids=["empty", "truncated", "missing-z", "unknown-type", "bad-size", "points-mismatch", "no-data",
         "not-pcd", "nan-only", "truncated-lzf", "ascii-short"],
)
def test_pcd_bad_input(tmp_path, content, problem):
    path = tmp_path / "bad.pcd"
    path.write_bytes(content)
    with pytest.raises(CloudReadError, match=problem) as err:
        read_cloud(path)
    assert err.value.path == str(path)
    assert str(err.value).startswith(str(path))


def test_truncated_real_kinect_pcd(shared_data, tmp_path):
    data = (shared_data / "kinect_frames" / "office1.pcd").read_bytes()
    (tmp_path / "t.pcd").write_bytes(data[: len(data) // 2])
    with pytest.raises(CloudReadError, match="truncated"):
        read_cloud(tmp_path / "t.pcd")


# ---------------------------------------------------------------------------------- NPY / NPZ
def test_npy_layouts(tmp_path):
    xyz = RNG.normal(size=(20, 3)).astype(np.float32)
    np.save(tmp_path / "a.npy", xyz)
    np.testing.assert_array_equal(read_cloud(tmp_path / "a.npy").points, xyz)
    six = np.concatenate([xyz, RNG.random((20, 3))], axis=1)
    f6 = read_cloud(tmp_path / "b.npy") if np.save(tmp_path / "b.npy", six) is None else None
    np.testing.assert_array_equal(f6.colors, np.round(six[:, 3:] * 255).astype(np.uint8))
    grid = xyz.reshape(4, 5, 3)
    np.save(tmp_path / "c.npy", grid)
    fc = read_cloud(tmp_path / "c.npy")
    assert fc.shape == (4, 5) and fc.pixel_index(1, 2) == 7
    rec = np.zeros(20, dtype=[("x", "f4"), ("y", "f4"), ("z", "f4"), ("rgba", "u4")])
    for i, a in enumerate("xyz"):
        rec[a] = xyz[:, i]
    rec["rgba"] = 0xFF102030
    fr = read_cloud(tmp_path / "d.npy") if np.save(tmp_path / "d.npy", rec) is None else None
    assert (fr.colors == [0x10, 0x20, 0x30]).all()
    np.save(tmp_path / "e.npy", np.zeros((5, 4)))
    with pytest.raises(CloudReadError, match=r"\(N,3\)"):
        read_cloud(tmp_path / "e.npy")
    np.save(tmp_path / "f.npy", np.array([{"x": 1}], dtype=object), allow_pickle=True)
    with pytest.raises(CloudReadError, match="f.npy"):
        read_cloud(tmp_path / "f.npy")


def test_npz_points_and_colors(tmp_path):
    xyz = RNG.normal(size=(6, 8, 3))
    cols = RNG.integers(0, 256, size=(6, 8, 3)).astype(np.uint8)
    np.savez_compressed(tmp_path / "a.npz", points=xyz, colors=cols)
    f = read_cloud(tmp_path / "a.npz")
    assert f.shape == (6, 8)
    np.testing.assert_array_equal(f.points, xyz.reshape(-1, 3).astype(np.float32))
    np.testing.assert_array_equal(f.colors, cols.reshape(-1, 3))
    np.savez(tmp_path / "b.npz", cloud=xyz)
    with pytest.raises(CloudReadError, match=r"no 'points' array .*cloud"):
        read_cloud(tmp_path / "b.npz")
    np.savez(tmp_path / "c.npz", points=xyz, colors=cols[:2])
    with pytest.raises(CloudReadError, match="colors must be"):
        read_cloud(tmp_path / "c.npz")


# ---------------------------------------------------------------------------------- depth PNG
def test_depth_png_kinect_v2_defaults_and_errors(tmp_path):
    depth = np.zeros((424, 512), dtype=np.uint16)
    depth[211, 257] = 1500  # principal point: straight ahead, 1.5 m
    depth[0, 0] = 1000
    Image.fromarray(depth).save(tmp_path / "k_depth.png")
    f = read_cloud(tmp_path / "k_depth.png")
    assert f.intrinsics == KINECT_V2 and f.shape == (424, 512) and f.n_valid == 2
    np.testing.assert_allclose(f.points[f.pixel_index(211, 257)], [0, 0, 1.5], atol=1e-7)
    np.testing.assert_allclose(f.points[0], [-257 / 365.5, -211 / 365.5, 1.0], rtol=1e-6)
    color = np.zeros((424, 512, 3), np.uint8)
    color[211, 257] = (9, 8, 7)
    Image.fromarray(color).save(tmp_path / "k_color.png")
    (lf,) = read_path(tmp_path / "k_depth.png")  # colour found by name
    assert tuple(lf.frame.colors[211 * 512 + 257]) == (9, 8, 7)
    Image.fromarray(np.zeros((10, 10), np.uint8)).save(tmp_path / "g.png")
    with pytest.raises(CloudReadError, match="not a 16-bit depth image"):
        read_cloud(tmp_path / "g.png")
    with pytest.raises(CloudReadError, match="colour image is 10x10"):
        read_cloud(tmp_path / "k_depth.png", color=np.zeros((10, 10, 3), np.uint8))
    (tmp_path / "i.json").write_text('{"fx": 500, "fy": 500, "cx": 1, "cy": 1, "depth_scale": 1000, "width": 640, "height": 480}')
    with pytest.raises(CloudReadError, match="intrinsics are for 640x480"):
        read_cloud(tmp_path / "k_depth.png", intrinsics=tmp_path / "i.json")
    (tmp_path / "i.json").write_text('{"fx": 500, "fy": 500, "cx": 1, "cy": 1, "focal": 3}')
    with pytest.raises(CloudReadError, match="unknown intrinsics field"):
        read_cloud(tmp_path / "k_depth.png", intrinsics=tmp_path / "i.json")
    (tmp_path / "i.json").write_text('{"fx": 500, "cx": 1, "cy": 1}')
    with pytest.raises(CloudReadError, match="missing intrinsics field"):
        read_cloud(tmp_path / "k_depth.png", intrinsics=tmp_path / "i.json")
    Image.fromarray(np.zeros((424, 512), np.uint16)).save(tmp_path / "zero.png")
    with pytest.raises(CloudReadError, match="no finite point"):
        read_cloud(tmp_path / "zero.png")


# ---------------------------------------------------------------------------------- ROS bags
@pytest.mark.parametrize("ros2, storage", [(False, ""), (True, "sqlite3"), (True, "mcap")], ids=["ros1", "ros2-sqlite3", "ros2-mcap"])
def test_bag_round_trip_organized_and_not(tmp_path, ros2, storage):
    a = _cloud(12, organized=(3, 4))
    b = Frame(_cloud(7, colors=False, nan_rows=()).points, capture_time=1_700_000_200.0, camera_id="cam")
    kw = {"ros2": True, "storage": storage} if ros2 else {}
    path = write_bag(tmp_path / ("rec.bag" if not ros2 else "rec"), [a, b], topic="/kinect2/sd/points", **kw)
    frames = list(read_bag(path))
    assert len(frames) == 2
    assert frames[0].shape == (3, 4) and frames[1].shape is None
    np.testing.assert_array_equal(frames[0].points, a.points)
    np.testing.assert_array_equal(frames[0].colors, a.colors)
    assert frames[1].colors is None and frames[1].camera_id == "cam"
    assert frames[0].capture_time == pytest.approx(a.capture_time, abs=1e-6)
    named = read_path(path)
    assert [n.name for n in named] == ["rec/kinect2/sd/points/0", "rec/kinect2/sd/points/1"]
    if ros2:  # the storage file inside the directory reads as the bag too
        assert len(read_path(next(path.glob(f"*.{'db3' if storage == 'sqlite3' else 'mcap'}")))) == 2


def test_real_kinect_frame_through_a_bag_stays_organized(shared_data, tmp_path):
    src = read_cloud(shared_data / "kinect_frames" / "office1.pcd")
    (back,) = read_bag(write_bag(tmp_path / "k.bag", [src], topic="/kinect/points"))
    assert back.shape == (480, 640)
    np.testing.assert_array_equal(back.points, src.points)  # NaN pixels in place
    np.testing.assert_array_equal(back.colors, src.colors)


def _ros1_store():
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS1_NOETIC)


def test_bag_hand_built_pointcloud2_with_padding_and_topics(tmp_path):
    """A message as a driver would publish it: extra fields, padded points and rows, rgba uint32."""
    from rosbags.rosbag1 import Writer

    store = _ros1_store()
    t = store.types
    h, w, step, row_step = 2, 3, 32, 3 * 32 + 8
    pf = t["sensor_msgs/msg/PointField"]
    fields = [pf(name="x", offset=0, datatype=7, count=1), pf(name="y", offset=4, datatype=7, count=1),
              pf(name="z", offset=8, datatype=7, count=1), pf(name="intensity", offset=16, datatype=7, count=1),
              pf(name="rgba", offset=20, datatype=6, count=1)]
    buf = bytearray(h * row_step)
    xyz = RNG.normal(size=(h, w, 3)).astype(np.float32)
    for v in range(h):
        for u in range(w):
            o = v * row_step + u * step
            buf[o:o + 12] = xyz[v, u].tobytes()
            buf[o + 20:o + 24] = np.uint32(0xFF000000 | (v * 3 + u) << 16 | 7 << 8 | 9).tobytes()
    header = t["std_msgs/msg/Header"](seq=1, stamp=t["builtin_interfaces/msg/Time"](sec=12, nanosec=500_000_000),
                                      frame_id="kinect2_ir_optical_frame")
    msg = t["sensor_msgs/msg/PointCloud2"](header=header, height=h, width=w, fields=fields, is_bigendian=False,
                                          point_step=step, row_step=row_step,
                                          data=np.frombuffer(bytes(buf), np.uint8), is_dense=True)
    other = t["std_msgs/msg/String"](data="hello")
    with Writer(tmp_path / "drv.bag") as wr:
        c1 = wr.add_connection("/kinect2/sd/points", "sensor_msgs/msg/PointCloud2", typestore=store)
        c2 = wr.add_connection("/chatter", "std_msgs/msg/String", typestore=store)
        wr.write(c2, 5, store.serialize_ros1(other, "std_msgs/msg/String"))
        wr.write(c1, 10, store.serialize_ros1(msg, "sensor_msgs/msg/PointCloud2"))
    (f,) = list(read_bag(tmp_path / "drv.bag", topic="/kinect2/sd/points"))
    assert f.shape == (2, 3) and f.camera_id == "kinect2_ir_optical_frame" and f.capture_time == 12.5
    np.testing.assert_array_equal(f.points, xyz.reshape(-1, 3))
    np.testing.assert_array_equal(f.colors[:, 0], np.arange(6))
    assert (f.colors[:, 1:] == [7, 9]).all()
    with pytest.raises(CloudReadError, match=r"no PointCloud2 topic '/nope'.*'/kinect2/sd/points'"):
        read_bag(tmp_path / "drv.bag", topic="/nope")
    with Writer(tmp_path / "talk.bag") as wr:
        c = wr.add_connection("/chatter", "std_msgs/msg/String", typestore=store)
        wr.write(c, 5, store.serialize_ros1(other, "std_msgs/msg/String"))
    with pytest.raises(CloudReadError, match="no sensor_msgs/PointCloud2.*'/chatter'"):
        read_path(tmp_path / "talk.bag")


def test_bag_bad_files(tmp_path):
    (tmp_path / "e.bag").write_bytes(b"")
    with pytest.raises(CloudReadError, match="empty file"):
        read_bag(tmp_path / "e.bag")
    (tmp_path / "g.bag").write_bytes(b"#ROSBAG V2.0\n" + b"\x01" * 100)
    with pytest.raises(CloudReadError, match="g.bag"):
        list(read_bag(tmp_path / "g.bag"))
    with pytest.raises(CloudReadError, match="many frames"):
        read_cloud(tmp_path / "g.bag")


# ---------------------------------------------------------------------------------- dispatch
def test_dispatch_errors_and_formats(tmp_path):
    assert set(FORMATS) == {"pcd", "ply", "png", "npy", "npz", "bag", "paper"}
    (tmp_path / "x.xyz").write_text("1 2 3\n")
    with pytest.raises(CloudReadError) as err:
        read_path(tmp_path / "x.xyz")
    for fmt in FORMATS:
        assert fmt in err.value.problem
    with pytest.raises(CloudReadError, match="unknown format 'las'"):
        read_cloud(tmp_path / "x.xyz", format="las")
    with pytest.raises(CloudReadError, match="no such file"):
        read_path(tmp_path / "missing.ply")
    with pytest.raises(CloudReadError, match="no such file"):
        read_cloud(tmp_path / "missing.pcd")
    with pytest.raises(CloudReadError, match="only apply to depth PNGs"):
        read_cloud(tmp_path / "x.xyz", format="ply", intrinsics=KINECT_V2)
    # an explicit format wins over the suffix
    write_ply(tmp_path / "cloud.bin", _cloud(9))
    (lf,) = read_path(tmp_path / "cloud.bin", format="ply")
    assert lf.name == "cloud" and lf.frame.n_points == 9
    (tmp_path / "plain.ply").write_bytes((tmp_path / "cloud.bin").read_bytes())
    (lf,) = read_path(tmp_path / "plain.ply")
    assert lf.planes == ()


# ------------------------------------------------------------------ round-trip properties

_finite32 = st.floats(-1e6, 1e6, width=32, allow_nan=False)
_xyz32 = st.one_of(_finite32, st.just(float("nan")))


@st.composite
def frames(draw):
    h = draw(st.integers(1, 6))
    w = draw(st.integers(1, 6))
    pts = draw(arrays(np.float32, (h * w, 3), elements=_xyz32))
    pts[np.isnan(pts).any(axis=1)] = np.nan
    if not np.isfinite(pts).all(axis=1).any():
        pts[0] = (0.0, 0.0, 1.0)
    cols = draw(st.none() | arrays(np.uint8, (h * w, 3)))
    shape = (h, w) if draw(st.booleans()) else None
    return Frame(pts, cols, shape=shape)


@st.composite
def plane_rows(draw):
    n = draw(st.integers(0, 3))
    rows = []
    for _ in range(n):
        p0 = draw(arrays(np.float64, 3, elements=st.floats(-10, 10, allow_nan=False)))
        nz = draw(arrays(np.float64, 3, elements=st.floats(-1, 1, allow_nan=False)).filter(lambda v: np.linalg.norm(v) > 1e-3))
        rows.append(CuttingPlane(p0, nz))
    return rows


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow], database=None)
@given(frame=frames(), planes=plane_rows(), text=st.booleans())
def test_round_trip_property(frame, planes, text):
    with tempfile.TemporaryDirectory() as d:
        back = read_cloud(write_ply(Path(d) / "p.ply", frame, text=text))
        assert np.array_equal(back.points, frame.points, equal_nan=True)
        assert back.shape == frame.shape
        assert (back.colors is None) == (frame.colors is None)
        if frame.colors is not None:
            assert np.array_equal(back.colors, frame.colors)
        (s,) = read_paper_dir(write_paper_sample(Path(d) / "set", "s", frame, planes))
        assert np.array_equal(s.frame.points.view(np.uint32), frame.points.view(np.uint32))
        assert len(s.planes) == len(planes)
        for a, b in zip(s.planes, planes):
            assert np.array_equal(a.p0, b.p0) and np.allclose(a.nz, b.nz, rtol=0, atol=1e-15)


def test_frame_float_colors_with_nan_become_black_without_warning():
    """0-255 float colours with a NaN channel: that channel is 0 (as the PLY and NPY readers
    make it), not an undefined cast of NaN to uint8."""
    import warnings

    cols = np.array([[np.nan, 128.0, 300.0], [10.4, np.nan, -5.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        frame = Frame(points=np.zeros((2, 3)), colors=cols)
    np.testing.assert_array_equal(frame.colors, [[0, 128, 255], [10, 0, 0]])


def test_read_path_passes_intrinsics_to_depth_pngs_only(tmp_path):
    depth = np.zeros((424, 512), dtype=np.uint16)
    depth[0, 0] = 1000
    Image.fromarray(depth).save(tmp_path / "k_depth.png")
    intr = {"fx": 500.0, "fy": 400.0, "cx": 256.0, "cy": 212.0, "depth_scale": 1000.0}
    (lf,) = read_path(tmp_path / "k_depth.png", intrinsics=intr)
    assert (lf.frame.intrinsics.fx, lf.frame.intrinsics.fy) == (500.0, 400.0)
    np.testing.assert_allclose(lf.frame.points[0], [-256 / 500, -212 / 400, 1.0], rtol=1e-6)
    write_ply(tmp_path / "plain.ply", lf.frame)
    (ply,) = read_path(tmp_path / "plain.ply", intrinsics=intr)  # not a depth image: ignored
    assert ply.frame.intrinsics is None


def test_pointcloud2_stamp_rounding_carries_into_the_second():
    """capture_time just below a whole second: the nanoseconds round to 1e9 and carry (6.0 s),
    rather than wrapping to 0 in the same second (5.0 s)."""
    from rosbags.typesys import Stores, get_typestore

    from annotator.clouds.bags import frame_to_pointcloud2

    for ct, want in ((5.9999999999, (6, 0)), (1_700_000_123.5, (1_700_000_123, 500_000_000)), (2.0, (2, 0))):
        msg = frame_to_pointcloud2(Frame(np.zeros((1, 3)), capture_time=ct), get_typestore(Stores.ROS2_HUMBLE))
        assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == want, ct
