"""Benchmark: synthetic Kinect V2 frame generation rate (target >= 2 full 512x424 frames/s).

Generates ``--scenes`` animals (two frames each, every stage included: head sampling, z-buffer
rendering, ToF noise, ground truth) after one warm-up scene and reports frames per second.
Also times writing them into a label store (skip with ``--no-store``). The target is on wall
time (frames per second of elapsed time); frames per CPU-second and the load average are
printed too, since the machine may be shared. Exits 1 below target.

    python benchmarks/bench_synth.py [--scenes 8] [--json] [--no-store]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

from _common import with_machine  # benchmarks/ is the script's folder, first on sys.path

TARGET_FPS = 2.0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=8, help="scenes to time (2 frames each)")
    ap.add_argument("--seed", type=int, default=1000)
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    ap.add_argument("--no-store", action="store_true", help="skip the store-writing measurement")
    args = ap.parse_args(argv)

    from annotator.synth import generate_scene, write_dataset

    generate_scene(args.seed - 1)  # warm-up (imports, caches)
    per_scene = []
    cpu0 = time.process_time()
    t_all = time.perf_counter()
    n_frames = 0
    for i in range(args.scenes):
        t0 = time.perf_counter()
        views = generate_scene(args.seed + i)
        per_scene.append(time.perf_counter() - t0)
        n_frames += len(views)
    total = time.perf_counter() - t_all
    cpu = time.process_time() - cpu0
    fps = n_frames / total
    per_scene.sort()
    result = {
        "frames": n_frames,
        "seconds": round(total, 3),
        "frames_per_s": round(fps, 3),
        "ms_per_frame_median": round(1000 * per_scene[len(per_scene) // 2] / 2, 1),
        "frames_per_cpu_s": round(n_frames / cpu, 3),
        "load_average_1min": round(os.getloadavg()[0], 2),
        "cpu_count": os.cpu_count(),
        "target_frames_per_s": TARGET_FPS,
        "pass": fps >= TARGET_FPS,
    }
    if not args.no_store:
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            summary = write_dataset(Path(tmp) / "bench.h5", max(1, args.scenes // 2), args.seed, progress=False)
            dt = time.perf_counter() - t0
        result["store_frames_per_s"] = round(summary.n_frames / dt, 3)
        result["store_bytes_per_frame"] = int(summary.size_bytes / summary.n_frames)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(f"synth: {n_frames} frames in {total:.2f} s = {fps:.2f} frames/s "
              f"(median {result['ms_per_frame_median']:.0f} ms/frame; target >= {TARGET_FPS:g}) "
              f"{'PASS' if result['pass'] else 'FAIL'}")
        print(f"  {result['frames_per_cpu_s']:.2f} frames per CPU-second; load average {result['load_average_1min']} "
              f"on {result['cpu_count']} cores")
        if "store_frames_per_s" in result:
            print(f"synth into a store: {result['store_frames_per_s']:.2f} frames/s, "
                  f"{result['store_bytes_per_frame'] / 1e3:.0f} kB per frame on disk")
    return 0 if result["pass"] else 1


if __name__ == "__main__":
    sys.exit(with_machine(main))
