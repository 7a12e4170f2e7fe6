"""Bad input is bounded and clear; real files that PCL/Open3D/assimp read are read (issue 14
items 10-12 and 14). The real files are in tests/data (see its README)."""

from __future__ import annotations

import io
import os
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

from annotator.clouds import MAX_POINTS, read_cloud, read_path
from annotator.errors import CloudReadError, StoreError
from annotator.store import LabelStore

DATA = Path(__file__).resolve().parent / "data"


# ---------------------------------------------------------------- real files (item 14)


def test_pcd_version_05_files_from_pcl_are_read() -> None:
    bunny = read_cloud(DATA / "pcl_bunny_v05.pcd")
    assert bunny.n_points == 397 and bunny.metadata["pcd_version"] == ".5"
    first = (DATA / "pcl_bunny_v05.pcd").read_text().splitlines()[10].split()
    assert np.array_equal(bunny.points[0], np.array(first, dtype=np.float32))
    nh = read_cloud(DATA / "pcl_nhood_test_v05.pcd")
    assert nh.n_points == 36 and nh.metadata["fields"] == "x y z intensity"
    assert np.allclose(nh.points[0], [-1.050570, -0.750850, 1.527237])


def _cube_vertices() -> np.ndarray:
    # the unit cube the assimp files hold, in their order (read from cube_binary.ply's bytes)
    data = (DATA / "assimp_cube_binary.ply").read_bytes()
    body = data[data.index(b"end_header\n") + len(b"end_header\n"):]
    return np.frombuffer(body[: 8 * 12], dtype="<f4").reshape(8, 3)


def test_ply_header_with_crlf_is_read() -> None:
    f = read_cloud(DATA / "assimp_cube_binary_header_crlf.ply")
    assert np.array_equal(f.points, _cube_vertices())


def test_ply_first_line_with_trailing_space_is_read() -> None:
    f = read_cloud(DATA / "open3d_ply_trailing_spaces.ply")
    assert np.allclose(f.points, [[0, 0, -1], [0.7236, -0.52572, -0.447215]])


@pytest.mark.parametrize("cut", [1, 13, 40, 100])
def test_ply_with_truncated_faces_gives_its_vertices_and_a_warning(tmp_path: Path, cut: int) -> None:
    data = (DATA / "assimp_cube_binary.ply").read_bytes()
    p = tmp_path / "cut.ply"
    p.write_bytes(data[:-cut])  # the face list cut short; all 8 vertices complete
    with pytest.warns(RuntimeWarning, match=r"cut\.ply: PLY element\(s\) face .* truncated .*read the 8 vertices"):
        f = read_cloud(p)
    assert np.array_equal(f.points, _cube_vertices())


def test_ply_with_truncated_vertices_is_still_refused(tmp_path: Path) -> None:
    data = (DATA / "assimp_cube_binary.ply").read_bytes()
    head = data.index(b"end_header\n") + len(b"end_header\n")
    p = tmp_path / "short.ply"
    p.write_bytes(data[: head + 50])
    with pytest.raises(CloudReadError, match=r"short\.ply: bad PLY file"):
        read_cloud(p)


# ---------------------------------------------------------------- bounded (item 10)


def _peak_rss_mb_of(code: str, timeout: float = 60) -> tuple[float, float, str]:
    """Run ``code`` in a fresh interpreter: (seconds, peak RSS MB, output)."""
    t0 = time.monotonic()
    out = subprocess.run([sys.executable, "-c", code + "\nimport resource;print('RSS', resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)"],
                         capture_output=True, text=True, timeout=timeout)
    dt = time.monotonic() - t0
    rss = [int(ln.split()[1]) for ln in out.stdout.splitlines() if ln.startswith("RSS ")]
    return dt, (rss[0] / 1024 if rss else -1), out.stdout + out.stderr


HUGE_COUNT_PCD = (b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 10000000\nWIDTH 1\nHEIGHT 1\n"
                  b"VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n0 0 0\n")


@pytest.mark.parametrize("count", [10_000_000, 1_000_000_000])
def test_pcd_with_a_huge_count_is_refused_at_once(tmp_path: Path, count: int) -> None:
    p = tmp_path / "count.pcd"
    p.write_bytes(HUGE_COUNT_PCD.replace(b"10000000", str(count).encode()))
    assert len(p.read_bytes()) < 250
    dt, rss, out = _peak_rss_mb_of(
        f"from annotator.clouds import read_cloud\ntry:\n read_cloud({str(p)!r})\nexcept Exception as e: print(type(e).__name__, e)")
    assert "CloudReadError" in out and f"declares {count + 2} values per point" in out, out
    _, base, _ = _peak_rss_mb_of(f"from annotator.clouds import read_cloud\nread_cloud({str(DATA / 'pcl_bunny_v05.pcd')!r})")
    assert rss < base + 30 and dt < 30, (rss, base, dt, out)  # before: 14 s and 2.75 GB


def test_pcd_declaring_more_points_than_the_limit_or_the_file_is_refused(tmp_path: Path) -> None:
    p = tmp_path / "many.pcd"
    hdr = b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH %d\nHEIGHT 1\nPOINTS %d\nDATA %s\n"
    p.write_bytes(hdr % (MAX_POINTS + 1, MAX_POINTS + 1, b"binary") + b"\0" * 24)
    with pytest.raises(CloudReadError, match=f"more than the limit of {MAX_POINTS}"):
        read_cloud(p)
    p.write_bytes(hdr % (1000, 1000, b"ascii") + b"0 0 0\n" * 10)
    with pytest.raises(CloudReadError, match="truncated: 1000 points x 3 values need at least 5999 bytes"):
        read_cloud(p)


def _bomb(path: Path, mb: int) -> None:
    """An NPZ whose ``points`` member deflates ~1000:1 (zeros): a small zip bomb."""
    n = mb * (1 << 20) // 24
    buf = io.BytesIO()
    np.lib.format.write_array(buf, np.zeros((n, 3), np.float64))
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("points.npy", buf.getvalue())


def test_npz_zip_bomb_is_refused_before_it_expands(tmp_path: Path) -> None:
    p = tmp_path / "bomb.npz"
    _bomb(p, 80)
    assert p.stat().st_size < 200_000
    dt, rss, out = _peak_rss_mb_of(
        f"from annotator.clouds import read_cloud\ntry:\n read_cloud({str(p)!r})\nexcept Exception as e: print(type(e).__name__, e)")
    assert "CloudReadError" in out and "refused as a zip bomb" in out, out
    _, base, _ = _peak_rss_mb_of(f"from annotator.clouds import read_cloud\nread_cloud({str(DATA / 'assimp_cube_binary.ply')!r})")
    assert rss < base + 30, (rss, base, out)  # never decompressed (80 MB and a copy of it before the fix)


def test_small_compressed_npz_is_still_read(tmp_path: Path) -> None:
    p = tmp_path / "nan.npz"
    pts = np.full((424, 512, 3), np.nan, np.float32)
    pts[200:210, 200:210] = 1.0
    np.savez_compressed(p, points=pts)
    assert read_cloud(p).n_valid == 100


# ---------------------------------------------------------------- non-regular files (item 11)


@pytest.mark.parametrize("target", ["/dev/zero", "/dev/urandom"])
@pytest.mark.parametrize("suffix", [".pcd", ".ply", ".npy", ".npz"])
def test_symlink_to_a_device_is_refused(tmp_path: Path, target: str, suffix: str) -> None:
    if not Path(target).exists():
        pytest.skip(f"{target} is missing")
    p = tmp_path / f"x{suffix}"
    p.symlink_to(target)
    with pytest.raises(CloudReadError, match=r"x\.\w+: is a character device, not a regular file"):
        read_cloud(p)


def test_fifo_is_refused_without_blocking(tmp_path: Path) -> None:
    p = tmp_path / "x.pcd"
    os.mkfifo(p)
    t0 = time.monotonic()
    with pytest.raises(CloudReadError, match="is a FIFO"):
        read_cloud(p)
    assert time.monotonic() - t0 < 5
    with pytest.raises(CloudReadError, match="is a FIFO"):
        read_path(p)


# ---------------------------------------------------------------- non-UTF-8 names (item 12)


def test_non_utf8_file_name_gives_a_printable_error(tmp_path: Path) -> None:
    raw = os.fsencode(tmp_path) + b"/ear\xff\xfe.ply"
    with open(raw, "wb") as fh:
        fh.write((DATA / "assimp_cube_binary.ply").read_bytes())
    path = os.fsdecode(raw)
    for reader in (read_cloud, read_path):
        with pytest.raises(CloudReadError, match=r"ear\\xff\\xfe\.ply: the file name is not valid UTF-8") as exc:
            reader(path)
        str(exc.value).encode("utf-8")  # printable
        print(exc.value)


def test_store_refuses_text_that_is_not_utf8(tmp_path: Path) -> None:
    frame = read_cloud(DATA / "assimp_cube_binary.ply")
    bad = type(frame)(points=frame.points, source=os.fsdecode(b"ear\xff.ply"))
    with LabelStore(tmp_path / "S.h5") as s:
        with pytest.raises(StoreError, match="frame source is not valid UTF-8"):
            s.add_frame(bad, "f")
        with pytest.raises(StoreError, match="frame_id is not valid UTF-8"):
            s.add_cloudless_frame(os.fsdecode(b"ear\xff"))
        assert s.frame_ids() == []


# ---------------------------------------------------------------- issue 24 item 7: every reader bounded


@pytest.fixture
def limits():
    """set_read_limits for one test; the defaults are restored afterwards."""
    from annotator.clouds import set_read_limits

    before = set_read_limits()
    yield set_read_limits
    set_read_limits(**vars(before))


def _refused_within(fn, seconds: float) -> str:
    """fn() must raise CloudReadError within ``seconds`` (run in a thread: a hang stays a hang)."""
    import threading

    out: dict = {}

    def go() -> None:
        t0 = time.monotonic()
        try:
            fn()
            out["error"] = None
        except CloudReadError as exc:
            out["error"] = str(exc)
        out["s"] = time.monotonic() - t0

    t = threading.Thread(target=go, daemon=True)
    t.start()
    t.join(max(5.0, 5 * seconds))
    assert not t.is_alive(), "hung"
    assert out["error"] is not None, "not refused"
    assert out["s"] < seconds, out
    return out["error"]


def test_special_files_are_refused_within_a_second_by_every_reader(tmp_path: Path) -> None:
    """Before: a FIFO named .bag or .db3 hung the import, a .bag symlinked to /dev/zero read
    5.9 GB first, a paper sample's NAME.json that is a FIFO blocked its reading."""
    cases = []
    for suffix in (".bag", ".db3", ".mcap"):
        os.mkfifo(tmp_path / f"fifo{suffix}")
        cases.append((tmp_path / f"fifo{suffix}", "is a FIFO"))
        (tmp_path / f"zero{suffix}").symlink_to("/dev/zero")
        cases.append((tmp_path / f"zero{suffix}", "is a character device"))
    ros2 = tmp_path / "ros2"
    ros2.mkdir()
    os.mkfifo(ros2 / "metadata.yaml")
    cases.append((ros2, "metadata.yaml: is a FIFO"))
    paper = tmp_path / "paper"
    paper.mkdir()
    from annotator.clouds import Frame, write_ply

    write_ply(paper / "ear.ply", Frame(points=np.zeros((3, 3), np.float32)))
    os.mkfifo(paper / "ear.json")
    cases.append((paper, "ear.json: cannot read label file: is a FIFO"))
    for path, why in cases:
        assert why in _refused_within(lambda: read_path(path), 1.0), path


def test_a_special_file_is_refused_before_its_format_library_loads(tmp_path: Path) -> None:
    """The refusal is a stat, so it takes milliseconds, also as the first file a process reads.
    Before: the PCD reader imported pypcd4 (and pydantic) first, 0.4-1.2 s on this machine, so
    `annotator import x.pcd` of a FIFO or /dev/zero took over a second to refuse it; a unix
    socket read as "cannot read: OSError: [Errno 6] No such device or address"."""
    import socket

    for suffix in (".pcd", ".ply", ".png", ".npy", ".npz"):
        os.mkfifo(tmp_path / f"fifo{suffix}")
        (tmp_path / f"zero{suffix}").symlink_to("/dev/zero")
    sock = socket.socket(socket.AF_UNIX)
    try:
        sock.bind(str(tmp_path / "sock.ply"))
        code = (
            "import sys\nfrom pathlib import Path\nfrom annotator.clouds import read_path\n"
            "from annotator.errors import CloudReadError\n"
            f"for p in sorted(Path({str(tmp_path)!r}).iterdir()):\n"
            "    try:\n        read_path(p)\n    except CloudReadError as exc:\n        print(exc)\n"
            "print('loaded:', sorted({'pypcd4', 'plyfile', 'PIL'} & set(sys.modules)))\n"
        )
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    finally:
        sock.close()
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[-1] == "loaded: []", out.stdout
    assert sum("is a FIFO (named pipe), not a regular file" in x for x in lines) == 5, out.stdout
    assert sum("is a character device, not a regular file" in x for x in lines) == 5, out.stdout
    assert any("sock.ply: is a socket, not a regular file" in x for x in lines), out.stdout


def _pcd_lzf(path: Path, n: int) -> None:
    from pypcd4 import Encoding, PointCloud

    pts = np.zeros((n, 3), np.float32)
    PointCloud.from_xyz_points(pts).save(path, encoding=Encoding.BINARY_COMPRESSED)


def _lz4_bag(path: Path, n: int) -> None:
    """A ROS 1 bag with lz4-compressed chunks and one PointCloud2 of ``n`` points."""
    from rosbags.rosbag1 import Writer
    from rosbags.typesys import Stores, get_typestore

    from annotator.clouds import Frame
    from annotator.clouds.bags import frame_to_pointcloud2

    ts = get_typestore(Stores.ROS1_NOETIC)
    w = Writer(path)
    w.set_compression(Writer.CompressionFormat.LZ4)
    with w:
        conn = w.add_connection("/points", "sensor_msgs/msg/PointCloud2", typestore=ts)
        msg = frame_to_pointcloud2(Frame(points=np.ones((n, 3), np.float32)), ts)
        w.write(conn, 1, ts.serialize_ros1(msg, "sensor_msgs/msg/PointCloud2"))


def test_decoded_sizes_are_bounded_before_decoding(tmp_path: Path, limits) -> None:
    """Before: a 111 KB depth PNG imported at 3.0 GB RSS, a 6.7 MB LZF PCD at 2.0 GB, a 3.2 MB
    NPZ at 1.4 GB, and a bag's compressed chunks unpacked without any bound. Each reader now
    checks what a file declares (and a bag each chunk it unpacks) against the limits; here
    small limits stand in for the defaults (benchmarks/bench_import_limits.py runs those)."""
    from annotator.clouds import read_limits

    assert read_limits().max_points == 10_000_000 and read_limits().max_decoded_bytes == 128 << 20
    np.savez_compressed(tmp_path / "a.npz", points=np.zeros((200_000, 3), np.float32))  # 2.4 MB unpacked
    _pcd_lzf(tmp_path / "a.pcd", 200_000)
    _lz4_bag(tmp_path / "a.bag", 200_000)
    from PIL import Image

    Image.fromarray(np.full((600, 600), 900, np.uint16)).save(tmp_path / "a.png")
    (tmp_path / "a.intrinsics.json").write_text('{"fx": 500, "fy": 500, "cx": 300, "cy": 300, "width": 600, "height": 600}')
    for f in ("a.npz", "a.pcd", "a.bag", "a.png"):  # within the defaults: read
        assert read_path(tmp_path / f)[0].frame.n_points in (200_000, 360_000)
    limits(max_decoded_bytes=1 << 20)
    assert "would decode to 2400128 bytes, more than the limit of 1048576" in _refused_within(
        lambda: read_path(tmp_path / "a.npz"), 1.0)
    assert "PCD data (200000 points x 12 bytes) would decode to 2400000 bytes" in _refused_within(
        lambda: read_path(tmp_path / "a.pcd"), 1.0)
    assert "unpacks to more than 1048576 bytes" in _refused_within(lambda: read_path(tmp_path / "a.bag"), 2.0)
    limits(max_decoded_bytes=128 << 20, max_points=100_000)
    assert "image of 600x600 pixels declares 360000 points, more than the limit of 100000" in _refused_within(
        lambda: read_path(tmp_path / "a.png"), 1.0)
    assert "PointCloud2 declares 200000 points" in _refused_within(lambda: read_path(tmp_path / "a.bag"), 2.0)


def test_import_limits_are_stated_and_overridable_on_the_cli(tmp_path: Path, limits, capsys) -> None:
    from annotator.cli import main

    np.save(tmp_path / "a.npy", np.ones((5000, 3), np.float32))
    assert main(["import", str(tmp_path / "a.npy"), "--store", str(tmp_path / "S.h5"), "--max-points", "1000"]) == 1
    assert "declares 5000 points, more than the limit of 1000 (annotator import --max-points)" in capsys.readouterr().out
    assert main(["import", str(tmp_path / "a.npy"), "--store", str(tmp_path / "S.h5"), "--max-points", "5000"]) == 0
    assert main(["import", str(tmp_path / "a.npy"), "--store", str(tmp_path / "T.h5"), "--max-points", "0"]) == 2
    assert "max_points must be a positive whole number" in capsys.readouterr().err
