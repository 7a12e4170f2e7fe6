"""What P0 draws buy on a repeated CV's networks: the pooled position error in expectation over
fresh samples of each test crop, for 1, 2 and 4 samples (``NetConfig.p0_draws``).

    python benchmarks/cv_p0_draws.py runs/rcv_cur/a0 runs/rcv_cur/a1 runs/rcv_cur/a2 [--seed 0] [--samples 8] [--json]

Each WORK is a ``benchmarks/cv_real_ears.py --work`` directory (WORK/foldK.h5, WORK/seedS/foldK).
For each of ``--samples`` sampling seeds, every test crop is resampled 4 times from its points
(no jitter, as ``evaluate`` draws its extra samples); P0 is the mean of the first D samples'
(each with its mirror mean), pooled over the folds' test ears. Prints the mean and the
standard deviation over the sampling seeds per WORK and D: the figure one evaluation gives
moves by about that standard deviation.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

DRAWS = (1, 2, 4)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("works", nargs="+", type=Path)
    ap.add_argument("--seed", type=int, default=0, help="the training seed's runs (WORK/seedS)")
    ap.add_argument("--samples", type=int, default=8, help="sampling seeds")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()

    import torch

    from annotator.geometry import compare_planes
    from annotator.model.data import Augment, load_trainset
    from annotator.model.network import decode
    from annotator.model.train import load_model, set_threads

    set_threads(1)
    fresh = Augment(jitter_m=0.0, mirror=False, resample=True)
    report = []
    for work in a.works:
        folds = sorted(work.glob("fold*.h5"))
        if not folds:
            print(f"cv_p0_draws: {work}: no foldK.h5 (a cv_real_ears.py --work directory?)", file=sys.stderr)
            return 2
        nets = []
        for f in folds:
            model, _ = load_model(work / f"seed{a.seed}" / f.stem, "best", "cpu")
            nets.append((model.set_inference(p0_draws=1).eval(), load_trainset(f)))
        pooled = {d: [] for d in DRAWS}
        for s in range(a.samples):
            pos = {d: [] for d in DRAWS}
            for model, ts in nets:
                idx = ts.indices("test")
                rng = np.random.default_rng(1000 + s)
                with torch.inference_mode():
                    outs = [decode(model(torch.from_numpy(ts.batch(idx, rng, fresh)[0])), model.config.scale).numpy()
                            .astype(np.float64) for _ in range(max(DRAWS))]
                for d in DRAWS:
                    o = np.mean(outs[:d], axis=0)
                    pos[d] += list(compare_planes(o, ts.labels(idx))[0])
            for d in DRAWS:
                pooled[d].append(float(np.mean(pos[d])))
        row = {"work": str(work), **{f"draws_{d}": {"position_mae_m": float(np.mean(pooled[d])),
                                                     "std_over_samples_m": float(np.std(pooled[d]))} for d in DRAWS}}
        report.append(row)
        if not a.json:
            print(f"{work}: " + ", ".join(f"{d} sample{'s' if d > 1 else ''} {row[f'draws_{d}']['position_mae_m'] * 1000:.2f} mm "
                                          f"({row[f'draws_{d}']['std_over_samples_m'] * 1000:.2f})" for d in DRAWS))
    if a.json:
        print(json.dumps(report, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
