"""Export a training set from a label store, train the plane network briefly, evaluate, predict.

    python examples/02_export_train_evaluate.py [OUT_DIR]

Works on a copy of the bundled synthetic sample (datasets/sample/sample.h5, never modified):
exports the round-1 demonstrations of "sim-expert" with a crop spec (radius, points, sampling)
that the training set records and the run inherits, trains a small network for two epochs on
the CPU, prints the paper's Table 2 (MAE (std) per split) and predicts the cutting planes and
tool poses of the store's ROIs. Two epochs learn little: the point is the API, not the error.
Writes under OUT_DIR (default: a temporary folder, removed at the end); well under a minute.
"""

from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

from annotator.figures import summary_table
from annotator.model.crop import CropSpec
from annotator.model.evaluate import evaluate
from annotator.model.export import export_store
from annotator.model.predict import predict_store
from annotator.model.netconfig import NetConfig
from annotator.model.train import TrainConfig, crop_spec_of, train

REPO = Path(__file__).resolve().parent.parent
SAMPLE = REPO / "datasets" / "sample"


def copy_sample(out: Path) -> Path:
    """A private copy of the sample store (the .h5, its journal and its frames folder)."""
    for p in SAMPLE.iterdir():
        if p.name.startswith("sample."):
            (shutil.copytree if p.is_dir() else shutil.copy2)(p, out / p.name)
    return out / "sample.h5"


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    store = copy_sample(out)
    before = (SAMPLE / "sample.h5").read_bytes()

    # 1. export: crops around each ROI, splits by animal (the store's own train/val/test here)
    spec = CropSpec(radius_m=0.15, n_points=512, sampling="random")
    rep = export_store(store, out / "train.h5", annotator="sim-expert", round=1, spec=spec)
    print(rep)
    assert crop_spec_of(out / "train.h5") == spec  # the file records its crop spec

    # 2. train: a small network, two epochs, one CPU thread; the run inherits the crop spec
    cfg = TrainConfig(net=NetConfig.recipe(mlp=(32, 64, 128), fc=(64, 32)), epochs=2, batch_size=8, threads=1)
    res = train(out / "train.h5", out / "run", cfg, progress=False)
    print(f"trained {res['epochs']} epochs on {res['n_train']} samples in {res['seconds_total']:.1f} s")
    assert crop_spec_of(out / "run") == spec

    # 3. evaluate on every split of the set: Table 2, MAE (std)
    table = summary_table(evaluate(out / "run", out / "train.h5"))
    print(table.text(position_digits=4))

    # 4. predict the planes of the store's ROIs and write them back as model "example"
    poses = predict_store(out / "run", store, "example", progress=False)
    assert len(poses) == rep.n_samples  # one prediction per labelled ROI of the store
    p = poses[0]
    print(f"{len(poses)} predictions; {p.frame_id}/{p.roi_id}: P0 {np.round(p.p0, 3).tolist()} m, "
          f"tool quaternion (w x y z) {np.round(p.quaternion_wxyz, 3).tolist()}, {p.inference_ms:.1f} ms")
    assert (SAMPLE / "sample.h5").read_bytes() == before  # only the copy was written


if __name__ == "__main__":
    if len(sys.argv) > 1:
        main(Path(sys.argv[1]))
    else:
        with tempfile.TemporaryDirectory() as tmp:
            main(Path(tmp))
