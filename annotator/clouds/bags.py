"""ROS 1 ``.bag`` files and ROS 2 bag directories: every ``sensor_msgs/PointCloud2`` message as a Frame.

Read with rosbags' AnyReader (type definitions from the bag, else the ROS 1 Noetic / ROS 2
Humble standard types). A PointCloud2 with ``height > 1`` (organized, as the Kinect V2 bridge
publishes ``.../points``) keeps its (H, W) shape; NaN points stay in place. Colour comes from
an ``rgb`` (packed float32) or ``rgba`` (uint32) field. ``capture_time`` = header stamp (Unix
seconds), ``camera_id`` = header ``frame_id``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Callable, Iterator

import numpy as np

from annotator.clouds._common import (check_points, check_regular, finish_frame, library_boundary, read_limits,
                                      unpack_rgb)
from annotator.clouds.frame import Frame
from annotator.errors import CloudReadError

__all__ = ["POINTCLOUD2", "bag_root", "decode_pointcloud2", "frame_to_pointcloud2", "pointcloud2_topics", "read_bag", "write_bag"]

POINTCLOUD2 = "sensor_msgs/msg/PointCloud2"
# sensor_msgs/PointField datatypes -> numpy
_PF_TYPES = {1: "i1", 2: "u1", 3: "i2", 4: "u2", 5: "i4", 6: "u4", 7: "f4", 8: "f8"}


def bag_root(path: str | Path) -> Path:
    """What AnyReader opens: a ``.bag`` file, or the ROS 2 bag directory (also from its .db3/.mcap/metadata.yaml)."""
    p = Path(path)
    if p.is_file() and (p.suffix in (".db3", ".mcap") or p.name == "metadata.yaml"):
        return p.parent
    return p


def decode_pointcloud2(msg: Any, where: object = "<PointCloud2>") -> tuple[np.ndarray, np.ndarray | None, tuple[int, int] | None]:
    """A PointCloud2 message -> (points (N,3) float32, colours (N,3) uint8 | None, (H,W) | None).

    Honours ``point_step``, ``row_step`` padding and ``is_bigendian``; the point count is held to
    the ``max_points`` read limit, and the message's data is read in place (no copy of it).
    """
    height, width = int(msg.height), int(msg.width)
    step, row_step = int(msg.point_step), int(msg.row_step)
    fields = {f.name: f for f in msg.fields}
    for axis in "xyz":
        if axis not in fields:
            raise CloudReadError(where, f"PointCloud2 has no {axis!r} field (fields: {sorted(fields)})")
    endian = ">" if msg.is_bigendian else "<"
    wanted = [n for n in ("x", "y", "z", "rgb", "rgba") if n in fields]
    names, formats, offsets = [], [], []
    for n in wanted:
        f = fields[n]
        if int(f.datatype) not in _PF_TYPES:
            raise CloudReadError(where, f"PointCloud2 field {n!r} has unknown datatype {f.datatype}")
        dt = np.dtype(endian + _PF_TYPES[int(f.datatype)])
        if int(f.offset) < 0 or int(f.offset) + dt.itemsize > step:
            raise CloudReadError(where, f"PointCloud2 field {n!r} at offset {f.offset} overruns point_step {step}")
        names.append(n)
        formats.append(dt)
        offsets.append(int(f.offset))
    n_points = height * width
    if n_points == 0:
        raise CloudReadError(where, "PointCloud2 has no points (width or height 0)")
    check_points(where, n_points, "PointCloud2")
    if row_step < width * step:
        raise CloudReadError(where, f"PointCloud2 row_step {row_step} < width {width} x point_step {step}")
    data = msg.data
    buf = np.ascontiguousarray(data, dtype=np.uint8).reshape(-1) if isinstance(data, np.ndarray) else bytes(data)
    need = (height - 1) * row_step + width * step
    if len(buf) < need:
        raise CloudReadError(where, f"truncated PointCloud2: {height}x{width} points need {need} bytes, data has {len(buf)}")
    dtype = np.dtype({"names": names, "formats": formats, "offsets": offsets, "itemsize": step})
    rec = np.ndarray((height, width), dtype=dtype, buffer=buf, strides=(row_step, step))
    pts = np.empty((n_points, 3), dtype=np.float32)
    with np.errstate(over="ignore", invalid="ignore"):  # float64 beyond float32 range: inf, then NaN in finish_frame
        for i, a in enumerate("xyz"):
            pts[:, i] = rec[a].reshape(-1)
    rec = rec.reshape(-1)
    colors = None
    for c in ("rgb", "rgba"):
        if c in names and rec[c].dtype.itemsize == 4:
            colors = unpack_rgb(rec[c])
            break
    return pts, colors, ((height, width) if height > 1 else None)


def pointcloud2_topics(path: str | Path) -> list[str]:
    """The topics of ``path`` that carry sensor_msgs/PointCloud2 (CloudReadError if none)."""
    root = bag_root(path)
    reader = _open_reader(root)
    try:
        return sorted({c.topic for c in _cloud_connections(root, reader, None)})
    finally:
        _close(reader)


def _default_typestore(root: Path):
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS1_NOETIC if root.suffix == ".bag" else Stores.ROS2_HUMBLE)


class _Unbounded(ValueError):
    """A compressed part of a bag unpacks to more than the ``max_decoded_bytes`` limit."""


def _bounded(make: Callable[[], Any], data: bytes, declared: int = 0) -> bytes:
    """Decompress ``data`` with a fresh decompressor from ``make`` (bz2, lz4 frame, zstd: each
    takes ``max_length``), refusing output beyond the ``max_decoded_bytes`` limit (at once when
    the ``declared`` size is beyond it)."""
    limit = read_limits().max_decoded_bytes
    out = b"" if declared > limit else make().decompress(data, max_length=limit + 1)
    if declared > limit or len(out) > limit:
        raise _Unbounded(f"a compressed part of the bag unpacks to more than {limit} bytes, the limit "
                         "(annotator import --max-decoded-mb)")
    return out


def _lz4(data: bytes) -> bytes:
    import lz4.frame

    try:
        declared = int(lz4.frame.get_frame_info(data).get("content_size") or 0)
    except RuntimeError:  # not an lz4 frame: the decompressor says so
        declared = 0
    return _bounded(lz4.frame.LZ4FrameDecompressor, data, declared)


class _BoundedZstd:
    """rosbags' zstd module, with ``decompress`` bounded (ROS 2 message compression)."""

    def __init__(self, real: Any) -> None:
        self._real = real

    def __getattr__(self, name: str) -> Any:
        return getattr(self._real, name)

    def decompress(self, data: bytes) -> bytes:
        return _bounded(self._real.ZstdDecompressor, data)


def _bound_rosbags() -> None:
    """Make rosbags' decompression of ROS 1 chunks (bz2, lz4), MCAP chunks (lz4, zstd) and ROS 2
    messages (zstd) stop at the ``max_decoded_bytes`` limit: it decompresses whole chunks in
    memory, and a 10 MB bag of bz2 chunks could otherwise unpack to many GB. Idempotent."""
    import bz2

    import lz4.frame
    import rosbags.rosbag1.reader as r1
    import rosbags.rosbag2.reader as r2
    import rosbags.rosbag2.storage_mcap as mcap

    if getattr(r1, "_annotator_bounded", False):
        return
    r1.decompressors.update({"bz2": lambda d: _bounded(bz2.BZ2Decompressor, d), "lz4": _lz4})
    zstd = r2.zstd
    mcap.DECOMPRESSORS.update({"lz4": lambda d, size: _bounded(lz4.frame.LZ4FrameDecompressor, d, size),
                               "zstd": lambda d, size: _bounded(zstd.ZstdDecompressor, d, size)})
    if not isinstance(zstd, _BoundedZstd):
        r2.zstd = _BoundedZstd(zstd)
    r1._annotator_bounded = True


def _check_bag_files(root: Path) -> None:
    """What rosbags will open must be regular files (a FIFO would block it, a symlink to
    /dev/zero feed it forever): the .bag file, or the directory's metadata.yaml and storage
    files. Only stat: nothing is opened."""
    if not root.is_dir():
        check_regular(root)
        return
    check_regular(root / "metadata.yaml")
    for f in root.iterdir():
        if f.suffix.lower() in (".db3", ".mcap", ".zstd", ".yaml"):
            check_regular(f)


def _open_reader(root: Path):
    from rosbags.highlevel import AnyReader

    _check_bag_files(root)
    _bound_rosbags()
    with library_boundary(root, "cannot read bag"):
        reader = AnyReader([root], default_typestore=_default_typestore(root))
        reader.open()
    return reader


def _close(reader) -> None:
    try:
        reader.close()
    except Exception:  # noqa: BLE001 - closing a broken bag must not mask the real error
        pass


def _cloud_connections(root: Path, reader, topic: str | None) -> list:
    clouds = [c for c in reader.connections if c.msgtype == POINTCLOUD2]
    if not clouds:
        all_topics = sorted({c.topic for c in reader.connections})
        raise CloudReadError(root, f"bag has no sensor_msgs/PointCloud2 messages (topics: {all_topics})")
    if topic is not None:
        chosen = [c for c in clouds if c.topic == topic]
        if not chosen:
            raise CloudReadError(
                root, f"no PointCloud2 topic {topic!r} (PointCloud2 topics: {sorted({c.topic for c in clouds})})"
            )
        clouds = chosen
    return clouds


def read_bag(path: str | Path, topic: str | None = None) -> Iterator[Frame]:
    """Yield one Frame per PointCloud2 message of ``topic`` (every PointCloud2 topic if None), in
    bag time order. ``metadata`` holds ``topic``, ``index`` (per topic, from 0) and ``bag_time_ns``.

    The bag is opened and checked (exists, readable, has the PointCloud2 topic) when this is
    called; messages are decoded as they are iterated. Any failure, also mid-iteration, is a
    CloudReadError naming the bag (and topic/index for a bad message).
    """
    root = bag_root(path)
    if not root.exists():
        raise CloudReadError(root, "no such file or directory")
    _check_bag_files(root)
    if root.is_file() and root.stat().st_size == 0:
        raise CloudReadError(root, "empty file")
    reader = _open_reader(root)
    try:
        _cloud_connections(root, reader, topic)
    finally:
        _close(reader)
    return _iter_bag(root, topic)


def _iter_bag(root: Path, topic: str | None) -> Iterator[Frame]:
    reader = _open_reader(root)
    try:
        clouds = _cloud_connections(root, reader, topic)
        counts: dict[str, int] = {}
        iterator = iter(reader.messages(connections=clouds))
        while True:
            with library_boundary(root, "bad bag message"):
                try:
                    conn, bag_time, raw = next(iterator)
                except StopIteration:
                    break
                msg = reader.deserialize(raw, conn.msgtype)
            index = counts.get(conn.topic, 0)
            counts[conn.topic] = index + 1
            where = f"{root}:{conn.topic}[{index}]"
            with library_boundary(where, "bad PointCloud2"):
                pts, colors, shape = decode_pointcloud2(msg, where)
                stamp = msg.header.stamp
                capture_time = float(stamp.sec) + float(stamp.nanosec) * 1e-9
                frame_id = str(msg.header.frame_id)
            del msg, raw  # the message's data: not held while the frame is used
            frame = finish_frame(
                where, pts, colors, shape, owned=True,
                source=where, camera_id=frame_id, capture_time=capture_time,
                metadata={"format": "bag", "topic": conn.topic, "index": str(index), "bag_time_ns": str(bag_time)},
            )
            del pts, colors
            yield frame
            del frame
    finally:
        _close(reader)


def frame_to_pointcloud2(frame: Frame, typestore) -> Any:
    """A Frame as a ``sensor_msgs/PointCloud2`` of ``typestore`` (x y z float32 [+ rgb packed float32]).

    Organized frames keep (H, W); NaN points are written as they are (``is_dense`` False).
    """
    t = typestore.types
    field_cls = t["sensor_msgs/msg/PointField"]
    fields = [field_cls(name=a, offset=4 * i, datatype=7, count=1) for i, a in enumerate("xyz")]
    step = 12
    cols = frame.colors
    if cols is not None:
        fields.append(field_cls(name="rgb", offset=12, datatype=7, count=1))
        step = 16
    rec = np.zeros(frame.n_points, dtype=np.dtype({"names": ["xyz", "rgb"][: 1 + (cols is not None)],
                                                    "formats": ["<3f4", "<u4"][: 1 + (cols is not None)],
                                                    "offsets": [0, 12][: 1 + (cols is not None)],
                                                    "itemsize": step}))
    rec["xyz"] = frame.points
    if cols is not None:
        c = cols.astype(np.uint32)
        rec["rgb"] = (c[:, 0] << 16) | (c[:, 1] << 8) | c[:, 2]
    h, w = frame.shape if frame.shape is not None else (1, frame.n_points)
    ct = frame.capture_time or 0.0
    sec = math.floor(ct)
    nanosec = int(round((ct - sec) * 1e9))  # from the fraction: ct * 1e9 would lose ~100 ns at Unix times
    if nanosec == 1_000_000_000:  # rounded up into the next second
        sec, nanosec = sec + 1, 0
    stamp = t["builtin_interfaces/msg/Time"](sec=sec, nanosec=nanosec)
    header_cls = t["std_msgs/msg/Header"]
    try:
        header = header_cls(seq=0, stamp=stamp, frame_id=frame.camera_id)  # ROS 1 Header has seq
    except TypeError:
        header = header_cls(stamp=stamp, frame_id=frame.camera_id)
    return t[POINTCLOUD2](
        header=header, height=h, width=w, fields=fields, is_bigendian=False, point_step=step,
        row_step=w * step, data=np.frombuffer(rec.tobytes(), dtype=np.uint8), is_dense=bool(frame.valid.all()),
    )


def write_bag(
    path: str | Path, frames: list[Frame], topic: str = "/points", *, ros2: bool = False, storage: str = "sqlite3"
) -> Path:
    """Write ``frames`` as PointCloud2 messages on ``topic`` with rosbags' writers: a ROS 1
    ``.bag`` file, or (``ros2=True``) a ROS 2 bag directory (``storage`` "sqlite3" or "mcap").
    The bag time of message i is its frame's ``capture_time`` (or i seconds). ``path`` must not
    exist yet."""
    from rosbags.typesys import Stores, get_typestore

    path = Path(path)
    if ros2:
        from rosbags.rosbag2 import StoragePlugin, Writer

        store = get_typestore(Stores.ROS2_HUMBLE)
        plugin = {"sqlite3": StoragePlugin.SQLITE3, "mcap": StoragePlugin.MCAP}[storage]
        writer = Writer(path, version=9, storage_plugin=plugin)
    else:
        from rosbags.rosbag1 import Writer

        store = get_typestore(Stores.ROS1_NOETIC)
        writer = Writer(path)
    with writer:
        conn = writer.add_connection(topic, POINTCLOUD2, typestore=store)
        for i, frame in enumerate(frames):
            msg = frame_to_pointcloud2(frame, store)
            raw = store.serialize_cdr(msg, POINTCLOUD2) if ros2 else store.serialize_ros1(msg, POINTCLOUD2)
            t_ns = int(round((frame.capture_time if frame.capture_time is not None else i) * 1e9))
            writer.write(conn, t_ns, raw)
    return path
