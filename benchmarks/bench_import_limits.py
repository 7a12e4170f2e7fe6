"""Import of adversarial small files: peak RSS and time of ``annotator import`` (issue 24 item 7).

Each input is at most 10 MB on disk and made to decode as large as the default read limits allow
(``annotator.clouds.ReadLimits``: 10,000,000 points and 128 MiB decoded per frame), or beyond
them; special files (FIFOs, a symlink to /dev/zero) named like every format. Each input is imported
in a fresh ``annotator import`` process (its peak RSS is the child's ``ru_maxrss``, its time the
process's, start-up included); each special file by ``import_clouds`` in this process (timed
alone).

    python benchmarks/bench_import_limits.py [--json] [--dir DIR] [--quick]

Targets (exit 1 on a miss): every import <= 1 GB RSS; every special file refused within 1 s.
``--quick``: a quarter of the sizes (a smoke run).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from _common import with_machine  # benchmarks/ is the script's folder, first on sys.path

RSS_LIMIT_MB = 1024
SPECIAL_LIMIT_S = 1.0
FILE_LIMIT_BYTES = 10 * 1000 * 1000


def _pcd(path: Path, n: int, fields: int) -> None:
    from pypcd4 import Encoding, PointCloud

    names = ("x", "y", "z") + tuple(f"f{i}" for i in range(fields - 3))
    arr = np.zeros((n, fields), np.float32)
    arr[:, 2] = 1.0
    PointCloud.from_points(arr, names, (np.float32,) * fields).save(path, encoding=Encoding.BINARY_COMPRESSED)


def _png(path: Path, side: int) -> None:
    from PIL import Image

    Image.fromarray(np.full((side, side), 1000, np.uint16)).save(path, optimize=True)
    path.with_suffix(".intrinsics.json").write_text(json.dumps(
        {"fx": 500.0, "fy": 500.0, "cx": side / 2, "cy": side / 2, "width": side, "height": side, "depth_scale": 1000.0}))


def _bag(path: Path, n: int, frames: int, step: int = 16) -> None:
    """A ROS 1 bag with lz4-compressed chunks: ``frames`` PointCloud2 of ``n`` points each
    (x, y, z float32 and ``step`` - 12 bytes of padding per point)."""
    from rosbags.rosbag1 import Writer
    from rosbags.typesys import Stores, get_typestore

    ts = get_typestore(Stores.ROS1_NOETIC)
    pc2, pf = ts.types["sensor_msgs/msg/PointCloud2"], ts.types["sensor_msgs/msg/PointField"]
    header = ts.types["std_msgs/msg/Header"]
    stamp = ts.types["builtin_interfaces/msg/Time"]
    data = np.zeros((n, step), np.uint8)
    data[:, 8:12] = np.frombuffer(np.float32(1.0).tobytes(), np.uint8)  # z = 1 m
    fields = [pf(name=a, offset=4 * i, datatype=7, count=1) for i, a in enumerate("xyz")]
    w = Writer(path)
    w.set_compression(Writer.CompressionFormat.LZ4)
    with w:
        conn = w.add_connection("/points", "sensor_msgs/msg/PointCloud2", typestore=ts)
        for k in range(frames):
            msg = pc2(header=header(seq=k, stamp=stamp(sec=k, nanosec=0), frame_id="cam"), height=1, width=n,
                      fields=fields, is_bigendian=False, point_step=step, row_step=step * n,
                      data=data.reshape(-1), is_dense=True)
            w.write(conn, k, ts.serialize_ros1(msg, "sensor_msgs/msg/PointCloud2"))


def make_inputs(d: Path, quick: bool) -> dict[str, Path]:
    """name -> file: each as big as the default limits allow (``ok``) or beyond them (``over``)."""
    q = 4 if quick else 1
    out: dict[str, Path] = {}
    pts = np.zeros((5_000_000 // q, 3), np.float64)  # 120 MB of float64 (N,3)
    pts[:, 2] = 1.0
    pts[::40, 0] = np.random.default_rng(0).random(len(pts[::40]))  # deflates ~100x: under the zip-bomb rule
    np.savez_compressed(d / "ok_f64.npz", points=pts)
    out["npz: 5M points float64 (120 MB)"] = d / "ok_f64.npz"
    big = np.zeros((40_000_000 // q, 3), np.float32)
    np.savez_compressed(d / "over.npz", points=big)
    out["npz: 40M points (over)"] = d / "over.npz"
    del pts, big
    _pcd(d / "ok_xyz.pcd", 10_000_000 // q, 3)
    out["pcd lzf: 10M points xyz"] = d / "ok_xyz.pcd"
    _pcd(d / "ok_wide.pcd", 2_700_000 // q, 12)
    out["pcd lzf: 2.7M points x 12 fields"] = d / "ok_wide.pcd"
    _pcd(d / "over.pcd", 40_000_000 // q, 3)
    out["pcd lzf: 40M points (over)"] = d / "over.pcd"
    _png(d / "ok_depth.png", 3162 // (2 if quick else 1))
    out["depth png: 3162 x 3162"] = d / "ok_depth.png"
    _png(d / "over_depth.png", 7000 // (2 if quick else 1))
    out["depth png: 7000 x 7000 (over)"] = d / "over_depth.png"
    _bag(d / "ok.bag", 10_000_000 // q, 3, step=13)
    out["bag lz4: 3 frames x 10M points x 13 B"] = d / "ok.bag"
    _bag(d / "over.bag", 10_000_000 // q, 1, step=16)
    out["bag lz4: 10M points x 16 B (over)"] = d / "over.bag"
    return out


def make_special(d: Path) -> dict[str, Path]:
    out = {}
    for suffix in (".bag", ".db3", ".mcap", ".pcd", ".ply", ".png", ".npy", ".npz"):
        os.mkfifo(d / f"fifo{suffix}")
        out[f"FIFO {suffix}"] = d / f"fifo{suffix}"
        (d / f"zero{suffix}").symlink_to("/dev/zero")
        out[f"-> /dev/zero {suffix}"] = d / f"zero{suffix}"
    ros2 = d / "ros2bag"
    ros2.mkdir()
    os.mkfifo(ros2 / "metadata.yaml")
    out["ROS 2 bag dir, FIFO metadata.yaml"] = ros2
    return out


def run_import(path: Path, store_dir: Path) -> dict:
    exe = Path(sys.executable).parent / "annotator"
    code = (
        "import resource, subprocess, sys, time\n"
        "t0 = time.monotonic()\n"
        f"p = subprocess.run([{str(exe)!r}, 'import', {str(path)!r}, '--store', {str(store_dir / 'S.h5')!r}],"
        " capture_output=True, text=True, timeout=600)\n"
        "print(p.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, time.monotonic() - t0)\n"
        "print((p.stdout + p.stderr).strip().splitlines()[-1][:300] if (p.stdout + p.stderr).strip() else '')\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=900)
    first, _, last = r.stdout.partition("\n")
    rc, rss_kb, wall = first.split()
    return {"rc": int(rc), "rss_mb": int(rss_kb) / 1024, "wall_s": float(wall), "said": last.strip()}


def refuse_in_process(path: Path, store_dir: Path) -> dict:
    """``import_clouds`` on a special file in this process, in a thread so that a hang shows
    as a hang (10 s) rather than stopping the benchmark."""
    import threading

    from annotator.store.cloud_import import import_clouds

    res: dict = {}

    def go() -> None:
        t0 = time.monotonic()
        rep = import_clouds([path], store_dir / "S.h5")
        res.update(rc=0 if rep.ok else 1, wall_s=time.monotonic() - t0,
                   said=rep.refused[0][1] if rep.refused else "imported")

    t = threading.Thread(target=go, daemon=True)
    t.start()
    t.join(10.0)
    if t.is_alive():
        return {"rc": -1, "wall_s": 10.0, "said": "HANG (still reading after 10 s)", "rss_mb": 0.0}
    return res


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--dir", type=Path)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", default="", help="run only the cases whose name contains this")
    args = ap.parse_args()
    base = args.dir or Path(tempfile.mkdtemp(prefix="bench-import-"))
    base.mkdir(parents=True, exist_ok=True)
    inputs = make_inputs(base, args.quick)
    special = make_special(base)
    rows, ok = [], True
    for kind, group in (("input", inputs), ("special", special)):
        for name, path in group.items():
            if args.only not in name:
                continue
            size = path.stat().st_size if kind == "input" else 0
            with tempfile.TemporaryDirectory(dir=base) as sd:
                res = run_import(path, Path(sd)) if kind == "input" else refuse_in_process(path, Path(sd))
            res.update(name=name, kind=kind, file_bytes=size)
            if kind == "input":
                miss = res["rss_mb"] > RSS_LIMIT_MB or size > FILE_LIMIT_BYTES
            else:
                miss = res["rc"] == 0 or res["wall_s"] > SPECIAL_LIMIT_S
            res["miss"] = bool(miss)
            ok &= not miss
            rows.append(res)
            if not args.json:
                rss = f"RSS {res['rss_mb']:7.1f} MB" if kind == "input" else "refused in" if res["rc"] else "READ in  "
                print(f"{name:40s} {size / 1e6:6.2f} MB  rc {res['rc']}  {rss}  {res['wall_s']:6.2f} s  "
                      f"{'MISS ' if miss else ''}{res['said'][-110:]}", flush=True)
    if args.json:
        print(json.dumps({"machine": platform.platform(), "cpus": os.cpu_count(), "rows": rows, "ok": ok}, indent=1))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(with_machine(main))
