"""Benchmark: read the real 640x480 organized Kinect PCD frames (binary_compressed) into Frames.

    python benchmarks/bench_read_pcd.py [--json] [--repeats N]

For each file in ``../shared/data/kinect_frames/*.pcd`` (``ANNOTATOR_SHARED_DATA`` overrides the
data root): the first read in this process (includes importing pypcd4), then the median and
max of N further reads (``read_cloud``: header checks, LZF decompression, NaN masking, colour
unpacking, Frame validation). Target: median < 0.3 s per frame. Exits 1 if a file misses the
target, 2 if the data is absent.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

from _common import with_machine  # benchmarks/ is the script's folder, first on sys.path

TARGET_S = 0.3
REPO = Path(__file__).resolve().parent.parent


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print the results as one JSON object")
    ap.add_argument("--repeats", type=int, default=15, help="timed reads per file after the first")
    args = ap.parse_args()

    data = Path(os.environ.get("ANNOTATOR_SHARED_DATA", REPO.parent / "shared" / "data")).resolve()
    files = sorted((data / "kinect_frames").glob("*.pcd"))
    if not files:
        print(f"no PCD frames under {data / 'kinect_frames'} (set ANNOTATOR_SHARED_DATA)", file=sys.stderr)
        return 2

    from annotator.clouds import read_cloud

    results = []
    for path in files:
        t0 = time.perf_counter()
        frame = read_cloud(path)
        first = time.perf_counter() - t0
        times = []
        for _ in range(args.repeats):
            t0 = time.perf_counter()
            read_cloud(path)
            times.append(time.perf_counter() - t0)
        med = statistics.median(times)
        results.append({
            "file": path.name,
            "shape": list(frame.shape or ()),
            "n_points": frame.n_points,
            "n_valid": frame.n_valid,
            "encoding": frame.metadata.get("encoding", ""),
            "first_read_s": round(first, 4),
            "median_s": round(med, 4),
            "max_s": round(max(times), 4),
            "repeats": args.repeats,
            "target_s": TARGET_S,
            "ok": med < TARGET_S,
        })
    out = {
        "benchmark": "read_pcd",
        "machine": f"{platform.machine()}, {os.cpu_count()} CPUs, {platform.python_implementation()} {platform.python_version()}",
        "results": results,
        "ok": all(r["ok"] for r in results),
    }
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"read_pcd on {out['machine']} (target: median < {TARGET_S} s per frame)")
        for r in results:
            print(
                f"  {r['file']:<38} {r['shape'][1]}x{r['shape'][0]} {r['encoding']:<18} "
                f"median {r['median_s']:.4f} s  max {r['max_s']:.4f} s  first {r['first_read_s']:.4f} s  "
                f"{'ok' if r['ok'] else 'OVER TARGET'}"
            )
    return 0 if out["ok"] else 1


if __name__ == "__main__":
    sys.exit(with_machine(main))
