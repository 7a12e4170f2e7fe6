"""Per-ear inference time on a full 512x424 frame: crop + centre + sample + forward, batch 1, CPU.

    python benchmarks/bench_inference.py [--run runs/cv_real_ears/fold0] [--backend torch|onnx] [--json]
    python benchmarks/bench_inference.py --run RUN --peer /work/.mirror/markpp+PoseFromPointClouds/repo

The network is the trained default architecture of ``--run`` (default: the fold-0 run of
benchmarks/cv_real_ears.py when present; otherwise the default architecture with its initial
weights, which costs the same arithmetic). The frame is the tests' toy Kinect V2 frame
(tests/toy_frames.py: 512x424, two ear patches); the crop is the run's crop spec. Prints the
median and p90 over ``--repeats`` calls after a warm-up; exits 1 when the median exceeds
``--target-ms`` (5 ms). With the recipe's mirror mean (``NetConfig.mirror_mean``) the forward is
the crop and its mirror as one batch; ``--no-mirror-mean`` times the single pass instead.
``--peer GIT_DIR`` times the paper authors' released forward (``../shared/tools/peer_forward.py``)
in the same run, ``--rounds`` times alternating with ours, and exits 1 when the ratio of the
medians is above ``--target-ratio`` (0.25, issue 26).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from _common import with_machine  # benchmarks/ is the script's folder, first on sys.path

REPO = Path(__file__).resolve().parent.parent


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", type=Path, default=REPO / "runs" / "cv_real_ears" / "fold0")
    ap.add_argument("--backend", choices=["torch", "onnx", "eager"], default="torch")
    ap.add_argument("--repeats", type=int, default=300)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--target-ms", type=float, default=5.0)
    ap.add_argument("--no-mirror-mean", action="store_true", help="time a single pass (no mean with the mirror)")
    ap.add_argument("--width", type=int, default=None, help="untrained net with this last point-layer width (1024 = the paper)")
    ap.add_argument("--fc", type=int, nargs="+", default=None, help="with --width: FC widths (paper: 512 256)")
    ap.add_argument("--precision", choices=["auto", "float32", "bfloat16"], default="float32",
                    help="the fused network's per-point layers (predict --precision; auto: bfloat16 where the CPU has it)")
    ap.add_argument("--members", type=int, default=None, help="untrained net of this many members (NetConfig.members)")
    ap.add_argument("--p0-draws", type=int, default=0,
                    help="samples per crop P0 is averaged over (NetConfig.p0_draws; 0: the run's or the recipe's)")
    ap.add_argument("--peer", type=Path, default=None, metavar="GIT_DIR",
                    help="also time the paper authors' forward (../shared/tools/peer_forward.py GIT_DIR: a fetched"
                         " github:markpp/PoseFromPointClouds) in this run, alternating with ours, and report the ratio")
    ap.add_argument("--rounds", type=int, default=3, help="with --peer: ours / theirs alternations (medians of each)")
    ap.add_argument("--target-ratio", type=float, default=0.25, help="with --peer: exit 1 above this ratio")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()

    import runpy
    import tempfile
    from dataclasses import replace

    import torch

    from annotator.model.infer import EarPredictor, FusedPlaneNet
    from annotator.model.onnx_net import OrtPlaneNet, export_onnx
    from annotator.model.network import build_network
    from annotator.model.crop import CropSpec
    from annotator.model.train import TrainConfig, checkpoint_crop_spec, load_model, set_threads

    toy_frame = runpy.run_path(str(REPO / "tests" / "toy_frames.py"))["toy_frame"]  # test data, not package code

    set_threads(a.threads)
    if (a.run / "best.pt").is_file() and a.width is None and a.members is None:
        model, ck = load_model(a.run)
        spec = checkpoint_crop_spec(ck, a.run)
        source = str(a.run)
    else:
        torch.manual_seed(0)
        net = TrainConfig().net
        net = net if a.width is None else net.with_width(a.width)
        net = net if a.fc is None else replace(net, fc=tuple(a.fc))
        net = net if a.members is None else replace(net, members=a.members)
        model = build_network(net).eval()
        spec = CropSpec()
        source = ("untrained (--width / --members given)" if a.width is not None or a.members is not None else "default architecture, initial weights (no trained run found)")
    if a.no_mirror_mean:
        model.set_inference(mirror_mean=False)
    if a.p0_draws:
        model.set_inference(p0_draws=a.p0_draws)
    n = spec.n_points
    if a.backend == "torch":
        net = FusedPlaneNet(model, n, a.threads, a.precision)
    elif a.backend == "onnx":
        path = Path(tempfile.mkdtemp()) / "model.onnx"
        export_onnx(model, path, n)
        net = OrtPlaneNet(path, a.threads)
    else:
        class Eager:
            def predict(self, pts):
                with torch.inference_mode():
                    return model.predict(torch.from_numpy(pts)[None])[0].numpy()
        net = Eager()
    pred = EarPredictor(net, spec)
    frame, ears = toy_frame(np.random.default_rng(0))
    center = ears[0][0]
    def ours() -> list[float]:
        for _ in range(20):
            pred.predict(frame, center)
        times = []
        for _ in range(a.repeats):
            t0 = time.perf_counter()
            pred.predict(frame, center)
            times.append((time.perf_counter() - t0) * 1000.0)
        return times

    times, peer = ours(), []
    if a.peer is not None:
        import subprocess

        tool = REPO.parent / "shared" / "tools" / "peer_forward.py"
        for r in range(max(1, a.rounds)):
            out = subprocess.run([sys.executable, str(tool), str(a.peer)], capture_output=True, text=True)
            if out.returncode != 0:
                print(f"bench_inference: {tool} failed: {out.stderr.strip()[-500:]}", file=sys.stderr)
                return 2
            peer.append(float(out.stdout.strip().splitlines()[-1]))
            if r + 1 < max(1, a.rounds):
                times += ours()
    cfg = model.config
    res = {"median_ms": float(np.median(times)), "p90_ms": float(np.percentile(times, 90)), "points": n,
           "arch": f"{cfg.arch} mlp={list(cfg.mlp)} fc={list(cfg.fc)} p0_head={cfg.p0_head} mirror_mean={cfg.mirror_mean}"
                   f" members={cfg.members} p0_draws={cfg.p0_draws}",
           "backend": a.backend, "precision": getattr(net, "precision", "float32"),
           "threads": torch.get_num_threads(), "frame": "512x424", "model": source}
    if peer:
        res.update(peer_forward_ms=peer, peer_median_ms=float(np.median(peer)),
                   ratio=res["median_ms"] / float(np.median(peer)))
    if a.json:
        print(json.dumps(res))
    else:
        print(f"crop + sample + forward, one ear, batch 1 ({a.backend} {res['precision']}, {res['threads']} threads, {res['arch']}):"
              f" median {res['median_ms']:.2f} ms, p90 {res['p90_ms']:.2f} ms  [{source}]")
        if peer:
            print(f"the paper authors' forward alone (peer_forward.py, {len(peer)} runs: "
                  f"{', '.join(f'{p:.2f}' for p in peer)} ms): median {res['peer_median_ms']:.2f} ms;"
                  f" ours / theirs = {res['ratio']:.3f}")
    if peer and res["ratio"] > a.target_ratio:
        return 1
    return 0 if res["median_ms"] <= a.target_ms else 1


if __name__ == "__main__":
    sys.exit(with_machine(main))
