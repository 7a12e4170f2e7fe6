"""Subcommands of the learning side: export, train, evaluate, study-size, export-onnx (predict: detect_cmds)."""

from __future__ import annotations

import json as _json
import os
from pathlib import Path
from typing import Callable, Literal, Optional

import tyro

from annotator.geometry import DEFAULT_ROB
from annotator.model.crop import DEFAULT_N_POINTS, DEFAULT_RADIUS_M
from annotator.model.train import TrainConfig

Pos = tyro.conf.Positional
#: The recipe's settings, whose values the train and study-size options default to.
_RECIPE = TrainConfig()


def export(
    store: Pos[Path],
    out: Path,
    labels: Literal["demonstrations", "references"] = "demonstrations",
    annotator: Optional[str] = None,
    round: Optional[int] = None,
    mean_rounds: bool = False,
    include_models: bool = False,
    split: str = "",
    val_fraction: float = 0.15,
    test_fraction: float = 0.15,
    folds: int = 0,
    fold: int = 0,
    radius: float = DEFAULT_RADIUS_M,
    points: int = DEFAULT_N_POINTS,
    jitter: float = 0.03,
    sampling: Literal["random", "fps"] = "random",
    seed: int = 0,
    workers: int = 1,
) -> int:
    """Export labelled ROIs of a store to a training set (HDF5; layout in docs/model.md).

    Args:
        store: The label store (.h5).
        out: Training-set file to write.
        labels: Demonstrations (status ok) or the generator's reference planes.
        annotator: Only this annotator's demonstrations.
        round: Only this round's demonstrations.
        mean_rounds: Average the latest planes of every annotator/round that labelled a ROI
            (without it, --annotator/--round must leave one label per ROI: the refusal shows who
            labelled what).
        include_models: Also train on model predictions a reviewer accepted unchanged
            (provenance model:ID; a person's correction of one counts as human either way).
        split: Put every sample in this one named split (a held-out set from another source).
        val_fraction: Fraction of groups (animals) for val, where the store sets no split.
        test_fraction: Fraction of groups for test, where the store sets no split.
        folds: K > 1: K-fold cross-validation by group; fold --fold is test, the rest train.
        fold: The test fold (0-based) with --folds.
        radius: Crop sphere radius, metres.
        points: Points sampled per crop.
        jitter: Margin (m) of points kept around each crop for load-time crop-centre jitter.
        sampling: random (the paper) or fps (farthest-point).
        seed: Seed of the split assignment and the sampling.
        workers: Processes that read and crop frames (the file is the same for any number).
    """
    from annotator.model.crop import CropSpec
    from annotator.model.export import export_store

    rep = export_store(store, out, labels, annotator, round, mean_rounds, split,
                       (1.0 - val_fraction - test_fraction, val_fraction, test_fraction), folds, fold,
                       spec=CropSpec(radius, points, sampling), jitter_m=jitter, seed=seed, include_models=include_models, workers=workers)
    print(rep)
    return 0


def train(
    trainset: Pos[Path],
    out: Path,
    arch: Literal["full", "early", "late"] = _RECIPE.net.arch,
    epochs: int = _RECIPE.epochs,
    batch_size: int = _RECIPE.batch_size,
    lr: float = _RECIPE.lr,
    warmup_epochs: int = _RECIPE.warmup_epochs,
    nz_weight: float = _RECIPE.nz_weight,
    p0_loss: Literal["mse", "l1"] = _RECIPE.p0_loss,
    nz_loss: Literal["mse", "cos", "angle"] = _RECIPE.nz_loss,
    jitter: float = _RECIPE.jitter_m,
    p0_jitter: float = _RECIPE.p0_jitter_m,
    no_mirror: bool = not _RECIPE.mirror,
    no_mirror_mean: bool = not _RECIPE.net.mirror_mean,
    mirror_pairs: bool = _RECIPE.mirror_pairs,
    normal_pairs: bool = True,
    width: int = _RECIPE.net.mlp[-1],
    fc: tuple[int, ...] = _RECIPE.net.fc,
    p0_head: Literal["vote", "fc"] = _RECIPE.net.p0_head,
    dropout: float = _RECIPE.net.dropout,
    members: int = _RECIPE.net.members,
    p0_draws: int = _RECIPE.net.p0_draws,
    seed: int = _RECIPE.seed,
    device: str = _RECIPE.device,
    threads: int = _RECIPE.threads,
    init_from: Optional[Path] = None,
    teacher: Optional[Path] = None,
    teacher_weight: float = _RECIPE.teacher_weight,
    resume: bool = False,
    overwrite: bool = False,
) -> int:
    """Train the PointNet plane regressor on the train split; best-on-val checkpoint in OUT.

    Writes OUT/best.pt, last.pt, log.csv, loss.png, config.json. Under torchrun it trains with
    DistributedDataParallel (gloo on CPU, nccl on CUDA).

    Args:
        trainset: Training set from `annotator export`.
        out: Run directory.
        arch: full (two networks), early (shared point feature) or late (shared FC).
        epochs: Training epochs (cosine learning-rate schedule after a short warm-up).
        batch_size: Samples per step (over all processes).
        lr: Peak learning rate (AdamW).
        warmup_epochs: Epochs of linear learning-rate warm-up.
        nz_weight: Weight of the normal's loss against P0's (P0 in units of the crop radius).
        p0_loss: P0 loss: mse (squared error) or l1 (the distance itself).
        nz_loss: Normal loss: mse (on the raw vector), cos (1 - cos of the angle) or angle (radians).
        jitter: Load-time crop-centre jitter radius, metres (at most the export's --jitter).
        p0_jitter: The same for the crops the P0 network sees (arch full, whose P0 and normal
            networks are separate; the other archs use --jitter for both).
        no_mirror: Switch off mirror augmentation (x axis).
        no_mirror_mean: Predict from the crop alone, not the mean of the crop's and its mirror's
            prediction (about 1.2 ms less per ear; 0.26 mm more position error on the real ears).
        mirror_pairs: Train on the mirror mean itself: every step the batch and its mirror, the
            loss on the mean of each crop's and its mirror's prediction (twice the work per sample).
        normal_pairs: --mirror-pairs for the normal network only (arch full): its loss on the
            mean of the crop's and its mirror's normal; the P0
            network trains as without. On where it applies: --arch full with mirror
            augmentation and without --mirror-pairs
            (0.07-0.22 deg lower angle error on the real ears, docs/model.md), off otherwise.
        width: Width of the last point layer (the paper: 1024, 0.2 mm / 0.2 deg more accurate on the
            real ears than 256 but 3.6x slower at inference).
        fc: Widths of the fully connected layers (the paper: 512 256).
        p0_head: How P0 comes out: vote (a softmax-weighted mean of per-point votes; 21-43 %
            lower position error here, see docs/model.md) or fc (the paper's linear output).
        dropout: Dropout after the last FC layer of each branch (0 to 1).
        members: Networks in the run (an ensemble): member k is trained as the run of seed
            SEED + k would be (in OUT/members/k), the prediction is the mean of theirs; training
            and inference take members times as long.
        p0_draws: Inference only: P0 is the mean over this many random samples of each crop (the
            normal the first's); 2: 0.07-0.10 mm less position error on the real ears (in
            expectation) for one more pass of the P0 network, about 1 ms an ear.
        seed: Seed of initialisation, order and augmentation.
        device: cpu, cuda or cuda:N.
        threads: torch threads (0: one, best on a shared 2-core machine).
        init_from: Start from this run's weights (fine-tuning, e.g. after synthetic pre-training).
        teacher: Distillation: a trained run (e.g. a wider network) whose plane for each
            augmented crop is a second target beside the label. Train it on this training
            split only: a teacher that saw the test ears leaks them into the student.
        teacher_weight: The teacher's share of the loss (0 to 1; the label has the rest).
        resume: Continue the run in OUT from its last epoch.
        overwrite: Start afresh in an OUT that already holds a run.
    """
    from annotator.model.netconfig import NetConfig
    from annotator.model.train import TrainError
    from annotator.model.train import train as _train

    try:
        net = NetConfig.recipe(arch=arch, fc=fc, dropout=dropout, p0_head=p0_head,
                               mirror_mean=not no_mirror_mean, members=members, p0_draws=p0_draws).with_width(width)
    except ValueError as exc:  # a bad width, head or dropout
        raise TrainError(f"network settings: {exc}") from exc
    cfg = TrainConfig(net=net, epochs=epochs, batch_size=batch_size, lr=lr, warmup_epochs=warmup_epochs,
                      nz_weight=nz_weight, p0_loss=p0_loss, nz_loss=nz_loss, jitter_m=jitter, p0_jitter_m=p0_jitter,
                      mirror=not no_mirror, mirror_pairs=mirror_pairs,
                      normal_pairs=None if normal_pairs else False, seed=seed, device=device, threads=threads,
                      init_from=str(init_from) if init_from else "",
                      teacher=str(teacher) if teacher else "", teacher_weight=teacher_weight)
    if members > 1:
        from annotator.model.members import train_members as _train
    res = _train(trainset, out, cfg, resume=resume, overwrite=overwrite)
    if os.environ.get("RANK", "0") != "0":
        return 0
    print(f"trained {res['epochs']} epochs on {res['n_train']} samples ({res['n_val']} val), "
          f"{res['seconds_per_epoch']:.2f} s/epoch -> {res['out']}")
    return 0


def evaluate(
    run: Pos[Path],
    trainset: Pos[Path],
    json: bool = False,
    split: Optional[list[str]] = None,
    checkpoint: Literal["best", "last"] = "best",
    tta: int = 0,
    p0_draws: int = 0,
    per_sample: Optional[Path] = None,
) -> int:
    """Errors of a trained run per split: position MAE (std) m and angle MAE (std) degrees.

    Args:
        run: Run directory from `annotator train`.
        trainset: Training set to evaluate on (every split, or --split).
        json: Print JSON: per split n, position_mae_m, position_std_m, angle_mae_deg, angle_std_deg.
        split: Only these splits.
        checkpoint: best (on validation) or last.
        tta: Average over this many extra resampled/mirrored copies of each crop.
        p0_draws: Samples of each crop P0 is averaged over (the fixed sample and fresh ones);
            0: the run's own (train --p0-draws).
        per_sample: Also write each sample's errors to this CSV (frame_id, roi, split, position_m,
            along_nz_m, in_plane_m, angle_deg): which ears are hardest, and whether the P0 error
            lies off the labelled plane (along nz) or in it.
    """
    from annotator.figures import summary_table
    from annotator.model.evaluate import evaluate as _evaluate, evaluate_samples

    rows = evaluate_samples(run, trainset, split, checkpoint, tta=tta, p0_draws=p0_draws)
    if per_sample is not None:
        from annotator.store.row_export import write_rows

        write_rows(rows, per_sample, format="csv")
    res = _evaluate(run, trainset, split, checkpoint, tta=tta, samples=rows)
    print(_json.dumps(res, indent=2) if json else summary_table(res).text(position_digits=4))
    return 0


def study_size(
    trainset: Pos[Path],
    out: Path,
    fractions: tuple[float, ...] = (0.125, 0.25, 0.5, 1.0),
    arch: Literal["full", "early", "late"] = _RECIPE.net.arch,
    epochs: int = _RECIPE.epochs,
    eval_split: str = "test",
    seed: int = _RECIPE.seed,
    json: bool = False,
) -> int:
    """Fig. 14: train on growing fractions of the train split, plot error against size.

    Writes OUT/size_study.csv, OUT/size_study.png and one run per fraction under OUT.

    Args:
        trainset: Training set from `annotator export`.
        out: Study directory.
        fractions: Fractions of the train groups to train on.
        arch: Network variant.
        epochs: Epochs per run.
        eval_split: Split the errors are measured on.
        seed: Seed of the subsets and the runs.
        json: Print the rows as JSON.
    """
    from annotator.model.netconfig import NetConfig
    from annotator.model.study import size_study

    cfg = TrainConfig(net=NetConfig.recipe(arch=arch), epochs=epochs, seed=seed)
    rows = size_study(trainset, out, fractions, cfg, eval_split)
    if json:
        print(_json.dumps(rows, indent=2))
    else:
        for r in rows:
            print(f"{r['n_train']:>6} samples: {r['position_mae_m']:.4f} m, {r['angle_mae_deg']:.2f}°")
    return 0


def export_onnx(run: Pos[Path], out: Optional[Path] = None, check: bool = True) -> int:
    """Export a run's network (batch norm fused) to ONNX for ONNX Runtime.

    Args:
        run: Run directory from `annotator train`.
        out: ONNX file (default RUN/model.onnx).
        check: Compare ONNX Runtime and torch on a random crop and report the difference.
    """
    import numpy as np

    from annotator.model.infer import FusedPlaneNet
    from annotator.model.onnx_net import OrtPlaneNet, export_onnx as _export
    from annotator.model.train import checkpoint_crop_spec, load_model

    model, ck = load_model(run)
    n = checkpoint_crop_spec(ck, run).n_points
    path = _export(model, out or Path(run) / "model.onnx", n)
    msg = f"wrote {path}"
    if check:
        x = np.random.default_rng(0).normal(scale=0.05, size=(model.config.p0_draws, n, 3)).astype(np.float32)
        a = FusedPlaneNet(model, n).forward_raw(x)
        b = OrtPlaneNet(path).forward_raw(x)
        msg += f"; max |onnxruntime - torch| = {float(np.max(np.abs(a - b))):.2e}"
    print(msg)
    return 0


COMMANDS: dict[str, Callable] = {
    "export": export,
    "train": train,
    "evaluate": evaluate,
    "study-size": study_size,
    "export-onnx": export_onnx,
}
