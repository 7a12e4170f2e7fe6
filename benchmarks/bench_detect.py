"""Ear detection time per 512x424 Kinect V2 frame: features + heat-map network + peaks + 3D centres.

    python benchmarks/bench_detect.py [--run datasets/detector] [--repeats 50] [--threads 1] [--json]

The detector is ``--run`` (a run of ``annotator train-detector``; by default the committed one,
``make detector``) where it exists; otherwise the
default network with its initial weights and a threshold low enough to decode peaks (the same
arithmetic). The frame is a synthetic 512x424 scene (``annotator.synth.generate_scene(seed=3)``,
a pig head with its ears). Prints the median and p90 of ``--repeats`` calls of
``Detector.detect`` after a warm-up (the paper's ROI detector: about 40 ms on an i7-8750H) and
exits 1 when the median exceeds ``--target-ms`` (40 ms).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from _common import with_machine  # benchmarks/ is the script's folder, first on sys.path

REPO = Path(__file__).resolve().parent.parent


def _untrained_run(tmp: Path) -> Path:
    """A run directory holding the default network with its initial weights."""
    import torch

    from annotator.model.detect_net import CenterNet, DetectorConfig

    torch.manual_seed(0)
    cfg = DetectorConfig()
    torch.save({"kind": "detector", "net": cfg.as_dict(), "model": CenterNet(cfg).state_dict(), "name": "untrained"},
               tmp / "detector.pt")
    return tmp


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", type=Path, default=REPO / "datasets" / "detector")
    ap.add_argument("--repeats", type=int, default=50)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--target-ms", type=float, default=40.0)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()

    from annotator.model.detector import Detector
    from annotator.synth import generate_scene

    frame = generate_scene(seed=3)[0].frame
    with tempfile.TemporaryDirectory() as tmp:
        trained = (a.run / "detector.pt").is_file()
        run = a.run if trained else _untrained_run(Path(tmp))
        det = Detector(run, threads=a.threads, threshold=0.5 if trained else 0.05)
        for _ in range(5):
            found = det.detect(frame)
        ms = []
        for _ in range(a.repeats):
            t0 = time.perf_counter()
            found = det.detect(frame)
            ms.append((time.perf_counter() - t0) * 1000.0)
    ms = np.array(ms)
    res = {"run": str(a.run) if trained else "untrained default network", "frame": "synthetic 512x424 (seed 3)",
           "threads": a.threads, "repeats": a.repeats, "median_ms": float(np.median(ms)),
           "p90_ms": float(np.percentile(ms, 90)), "detections": len(found), "target_ms": a.target_ms}
    if a.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"detect: median {res['median_ms']:.1f} ms, p90 {res['p90_ms']:.1f} ms per 512x424 frame "
              f"({a.repeats} calls, {a.threads} thread(s), {res['run']}, {len(found)} ears found); "
              f"target <= {a.target_ms:g} ms")
    return 0 if res["median_ms"] <= a.target_ms else 1


if __name__ == "__main__":
    sys.exit(with_machine(main))
