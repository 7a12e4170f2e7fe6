"""Label-store benchmark: a store with 200 full 512x424 organized frames and 10,000
demonstrations; times opening it (checksum verified), add_demonstration (durable, fsynced),
a checkpoint of the 10,000 demonstrations, and reading one frame (checksum verified).

    python benchmarks/bench_store.py [--json] [--frames 200] [--demos 10000] [--dir DIR]

Targets (exit 1 on a miss): open < 1 s (slowest of 5), add_demonstration p99 < 20 ms (over
1,000 adds, checkpoints included), load_frame p95 < 50 ms (50 random frames).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import random
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from annotator.clouds import KINECT_V2, Frame, depth_to_points
from annotator.store import LabelStore

from _common import with_machine  # benchmarks/ is the script's folder, first on sys.path

TARGETS = {"open_s": 1.0, "add_p99_ms": 20.0, "load_frame_p95_ms": 50.0}


def synthetic_frame(rng: np.random.Generator, h: int = 424, w: int = 512) -> Frame:
    """A smooth surface 0.8-1.3 m away with noise, ~8% missing pixels, and colour."""
    v, u = np.mgrid[0:h, 0:w].astype(np.float32)
    z = 1.0 + 0.2 * np.sin(u / 60 + rng.uniform(0, 6)) * np.cos(v / 50) + rng.normal(0, 0.002, (h, w))
    z = z.astype(np.float32)
    z[rng.random((h, w)) < 0.08] = np.nan
    pts = depth_to_points(z, KINECT_V2)
    shade = np.clip((z.reshape(-1) - 0.7) * 300, 0, 255)
    cols = np.stack([np.nan_to_num(shade), np.full(h * w, 120.0), 255 - np.nan_to_num(shade)], axis=1).astype(np.uint8)
    return Frame(points=pts, colors=cols, shape=(h, w), intrinsics=KINECT_V2, source="bench", camera_id="kinect")


def pct(xs: list[float], q: float) -> float:
    return float(np.percentile(np.asarray(xs), q))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    ap.add_argument("--frames", type=int, default=200)
    ap.add_argument("--demos", type=int, default=10_000)
    ap.add_argument("--dir", type=Path, default=None, help="where to build the store (default: a temp dir)")
    args = ap.parse_args(argv)
    root = Path(tempfile.mkdtemp(prefix="bench_store_", dir=args.dir))
    path = root / "bench.h5"
    rng = np.random.default_rng(0)
    pyrng = random.Random(0)
    res: dict = {"frames": args.frames, "demonstrations": args.demos, "machine": f"{platform.machine()}, {os.cpu_count()} cores"}
    try:
        t0 = time.perf_counter()
        base = [synthetic_frame(rng) for _ in range(4)]
        with LabelStore(path) as s:
            for i in tqdm(range(args.frames), desc="frames", disable=args.json):
                b = base[i % 4]  # distinct clouds: shift the depth a little per frame
                z = b.points[:, 2].reshape(424, 512) + np.float32(0.001 * (i // 4))
                f = Frame(points=depth_to_points(z, KINECT_V2), colors=b.colors, shape=(424, 512), intrinsics=KINECT_V2)
                fid = s.add_frame(f, group=f"pig{i // 2}")
                s.add_roi(fid, "left", (-0.1, 0, 1))
                s.add_roi(fid, "right", (0.1, 0, 1))
            fids = s.frame_ids()
            with s.batch():
                for k in tqdm(range(args.demos), desc="demonstrations", disable=args.json):
                    s.add_demonstration(fids[k % len(fids)], ("left", "right")[k % 2], rng.normal(0, 0.05, 3) + (0, 0, 1),
                                        rng.normal(size=3), f"ann{k % 3}", 1 + (k // (2 * len(fids))) % 4)
        res["build_s"] = round(time.perf_counter() - t0, 1)
        frames_bytes = sum(p.stat().st_size for p in (root / "bench.frames").iterdir())
        res["frames_mb"] = round(frames_bytes / 1e6, 1)
        res["label_file_mb"] = round(path.stat().st_size / 1e6, 2)

        opens = []
        for _ in range(5):
            t = time.perf_counter()
            with LabelStore(path) as s:
                opens.append(time.perf_counter() - t)
                n = len(s.demonstrations(latest=False))
        assert n == args.demos, n
        res["open_s_max"] = round(max(opens), 3)
        res["open_s_median"] = round(float(np.median(opens)), 3)

        cps = []
        with LabelStore(path) as s:
            for k in range(5):
                s.add_demonstration(fids[k], "left", (0, 0, 1), (0, 0.1, 1), "bench-cp", 1)
                t = time.perf_counter()
                s.checkpoint()
                cps.append(time.perf_counter() - t)
        res["checkpoint_s_median"] = round(float(np.median(cps)), 3)
        res["checkpoint_s_max"] = round(max(cps), 3)

        adds = []
        with LabelStore(path) as s:
            for k in range(1000):
                fid = pyrng.choice(fids)
                t = time.perf_counter()
                s.add_demonstration(fid, "left", (0, 0, 1), (0, 0.1, 1), "bench", 1, comment=str(k))
                adds.append((time.perf_counter() - t) * 1e3)
            loads = []
            for fid in pyrng.sample(fids, min(50, len(fids))):
                t = time.perf_counter()
                fr = s.load_frame(fid)
                loads.append((time.perf_counter() - t) * 1e3)
                assert fr.n_points == 424 * 512
        res["add_ms_median"] = round(pct(adds, 50), 2)
        res["add_ms_p99"] = round(pct(adds, 99), 2)
        res["add_ms_max"] = round(max(adds), 2)
        # what the checksum costs: reading + SHA-256 of one frame file and of the label file
        from annotator.store.integrity import read_verified

        cloud = next((root / "bench.frames").iterdir())
        vf, vl = [], []
        for _ in range(20):
            t = time.perf_counter()
            read_verified(cloud, "frame cloud file")
            vf.append((time.perf_counter() - t) * 1e3)
            t = time.perf_counter()
            read_verified(path, "label file")
            vl.append((time.perf_counter() - t) * 1e3)
        res["verify_frame_ms_median"] = round(pct(vf, 50), 2)
        res["verify_label_file_ms_median"] = round(pct(vl, 50), 2)
        res["load_frame_ms_median"] = round(pct(loads, 50), 1)
        res["load_frame_ms_p95"] = round(pct(loads, 95), 1)
        res["load_frame_ms_max"] = round(max(loads), 1)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    misses = []
    if res["open_s_max"] >= TARGETS["open_s"]:
        misses.append(f"open {res['open_s_max']} s >= {TARGETS['open_s']} s")
    if res["add_ms_p99"] >= TARGETS["add_p99_ms"]:
        misses.append(f"add_demonstration p99 {res['add_ms_p99']} ms >= {TARGETS['add_p99_ms']} ms")
    if res["load_frame_ms_p95"] >= TARGETS["load_frame_p95_ms"]:
        misses.append(f"load_frame p95 {res['load_frame_ms_p95']} ms >= {TARGETS['load_frame_p95_ms']} ms")
    res["targets"] = TARGETS
    res["pass"] = not misses
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"store: {args.frames} frames ({res['frames_mb']} MB of clouds), {args.demos} demonstrations "
              f"(label file {res['label_file_mb']} MB), built in {res['build_s']} s")
        print(f"open:              max {res['open_s_max']} s, median {res['open_s_median']} s   (target < 1 s)")
        print(f"checkpoint:        median {res['checkpoint_s_median']} s, max {res['checkpoint_s_max']} s   (10,000 demonstrations)")
        print(f"add_demonstration: p99 {res['add_ms_p99']} ms, median {res['add_ms_median']} ms, max {res['add_ms_max']} ms   (target p99 < 20 ms)")
        print(f"checksum check:    frame file {res['verify_frame_ms_median']} ms, label file {res['verify_label_file_ms_median']} ms (median, read + SHA-256)")
        print(f"load_frame:        p95 {res['load_frame_ms_p95']} ms, median {res['load_frame_ms_median']} ms, max {res['load_frame_ms_max']} ms   (target < 50 ms)")
        for m in misses:
            print(f"MISS: {m}")
    return 1 if misses else 0


if __name__ == "__main__":
    sys.exit(with_machine(main))
