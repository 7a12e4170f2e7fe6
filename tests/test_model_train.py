"""Training, evaluation, prediction and distributed training (tiny configurations)."""

from __future__ import annotations

import dataclasses
import json
import os
import socket

import numpy as np
import pytest
import torch

from annotator.cli import main
from annotator.errors import AnnotatorError
from annotator.geometry import compare_planes, summarize_errors, tool_pose
from annotator.model.data import load_trainset
from annotator.model.evaluate import evaluate
from annotator.model.netconfig import NetConfig
from annotator.model.network import PlaneNet, build_network
from annotator.model.crop import CropSpec
from annotator.model.export import SampleSource, build_trainset, export_store
from toy_frames import toy_frame
from annotator.model.members import train_members
from annotator.model.train import TrainConfig, TrainError, crop_spec_of, load_model, train
from annotator.store import LabelStore

from toy_frames import make_store

TINY = dict(mlp=(32, 64, 128), fc=(64, 32), dropout=0.0)


def tiny(**changes) -> NetConfig:
    """The recipe's network, tiny."""
    return NetConfig.recipe(**{**TINY, **changes})


def _toy_trainset(path, n_frames: int, n_points: int = 128, seed: int = 0, radius_m: float = 0.15):
    rng = np.random.default_rng(seed)
    src = []
    for i in range(n_frames):
        frame, ears = toy_frame(rng)
        for k, (c, plane) in enumerate(ears):
            src.append(SampleSource(f"f{i}", f"ear{k}", f"g{i}", "train", frame.points, c, plane.p0, plane.nz))
    built, _ = build_trainset(src, CropSpec(radius_m=radius_m, n_points=n_points))
    built.write(path)
    return path


@pytest.mark.numerics
@pytest.mark.parametrize("p0_head", ["fc", "vote"])
def test_tiny_overfit_16_samples(tmp_path, p0_head, numerics_seed, margin):
    ts_path = _toy_trainset(tmp_path / "t.h5", 8, n_points=64, seed=numerics_seed)
    cfg = TrainConfig(net=tiny(p0_head=p0_head), epochs=200, threads=1, batch_size=16, lr=3e-3, weight_decay=0.0, warmup_epochs=0,
                      jitter_m=0.0, mirror=False, resample=False, seed=numerics_seed)
    res = train(ts_path, tmp_path / "run", cfg, progress=False)
    assert res["n_train"] == 16
    r = evaluate(tmp_path / "run", ts_path)["train"]
    assert r["n"] == 16
    # Limits hold with a margin over seeds 0-4 under the native (AVX-512), default, avx2 and
    # baseline kernels (tests/numerics_margins.py; worst value / limit in brackets). The paper's
    # FC head fits P0 less closely than the vote head (worst 4.0 mm against 1.1 mm), hence its limits.
    fc = p0_head == "fc"
    margin("position_m", r["position_mae_m"], 0.008 if fc else 0.003)  # [fc 0.50, vote 0.37]
    margin("angle_deg", r["angle_mae_deg"], 2.0)  # [0.27]
    # the mean plane (what an untrained regressor converges to first) is far worse
    ts = load_trainset(ts_path)
    lab = ts.labels(np.arange(16))
    mean = np.tile(np.r_[lab[:, :3].mean(0), lab[:, 3:].mean(0)], (16, 1))
    base = summarize_errors(*compare_planes(mean, lab))
    margin("position_vs_mean_plane", r["position_mae_m"] / base.position_mae_m, 0.4 if fc else 0.2)  # [0.50, 0.37]
    margin("angle_vs_mean_plane", r["angle_mae_deg"] / base.angle_mae_deg, 0.2)  # [0.12]


def test_plane_loss_variants_measure_what_they_say():
    """p0 l1 = mean distance in crop radii; nz angle = mean angle in radians, cos = 1 - cos; the
    angle losses ignore the raw normal's length; gradients stay finite at a perfect prediction."""
    from annotator.model.train import plane_loss

    t = torch.tensor([[0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.03, 0.0, 0.0, 1.0, 0.0, 0.0]])
    a = np.radians(10.0)
    raw = torch.tensor([[0.0, 0.3, 0.4, 0.0, 2 * np.sin(a), 2 * np.cos(a)],
                        [0.2, 0.0, 0.0, 3.0, 0.0, 0.0]], dtype=torch.float32, requires_grad=True)
    scale = 0.15
    d = np.array([0.5, 0.0])  # |(0, .3, .4) - 0| and |0.2 - 0.03 / 0.15|
    l1 = plane_loss(raw, t, scale, nz_weight=0.0, p0_loss="l1")
    assert abs(float(l1) - d.mean()) < 1e-4
    ang = plane_loss(raw, t, scale, nz_weight=1.0, p0_loss="l1", nz_loss="angle") - l1
    assert abs(float(ang) - a / 2) < 1e-5
    cos = plane_loss(raw, t, scale, nz_weight=1.0, p0_loss="l1", nz_loss="cos") - l1
    assert abs(float(cos) - (1 - np.cos(a)) / 2) < 1e-6
    mse = plane_loss(raw, t, scale) - plane_loss(raw, t, scale, nz_weight=0.0)
    assert float(mse) > 0.5  # MSE on the raw vector also penalises its length (2 and 3 here)
    perfect = torch.tensor([[0.0, 0.0, 0.0, 0.0, 0.0, 1.0]], requires_grad=True)
    plane_loss(perfect, t[:1], scale, p0_loss="l1", nz_loss="angle").backward()
    assert torch.isfinite(perfect.grad).all()
    # the mirror mean is the recipe's, but only for a network trained on mirrored crops
    assert TrainConfig().net_dict(0.15)["mirror_mean"] is True
    assert TrainConfig(mirror=False).net_dict(0.15)["mirror_mean"] is False
    with pytest.raises(TrainError, match="--nz-loss must be mse or cos or angle"):
        TrainConfig(nz_loss="huber").validate()


def test_seeded_runs_are_identical_and_resumable(tmp_path):
    ts_path = _toy_trainset(tmp_path / "t.h5", 4, n_points=64)
    cfg = TrainConfig(net=tiny(), epochs=3, batch_size=4)
    a = train(ts_path, tmp_path / "a", cfg, progress=False)
    b = train(ts_path, tmp_path / "b", cfg, progress=False)
    assert a["param_checksum"] == b["param_checksum"]
    c = train(ts_path, tmp_path / "c", TrainConfig(net=tiny(), epochs=3, batch_size=4, seed=1), progress=False)
    assert c["param_checksum"] != a["param_checksum"]
    # resume: 2 epochs, then continue to 3 -> same weights as 3 straight epochs
    cfg2 = TrainConfig(net=tiny(), epochs=2, batch_size=4)
    train(ts_path, tmp_path / "r", cfg2, progress=False)
    with pytest.raises(TrainError, match="already holds a run"):
        train(ts_path, tmp_path / "r", cfg2, progress=False)
    r = train(ts_path, tmp_path / "r", cfg, resume=True, progress=False)
    assert r["param_checksum"] == a["param_checksum"]
    rows = (tmp_path / "r" / "log.csv").read_text().strip().splitlines()
    assert rows[0].startswith("epoch,train_loss") and len(rows) == 4
    assert (tmp_path / "r" / "loss.png").stat().st_size > 1000


def test_p0_jitter_trains_each_branch_as_a_run_with_that_jitter(tmp_path):
    """The full arch's P0 network on crops jittered by --p0-jitter and its normal network on
    --jitter crops: bit for bit the P0 branch of a run with p0 jitter for both and the normal
    branch of a run with the wider jitter for both (the branches are separate networks)."""
    # a crop sphere smaller than the ear patches, so that the jitter changes what is cropped
    ts_path = _toy_trainset(tmp_path / "t.h5", 4, n_points=64, radius_m=0.04)
    cfg = dict(net=tiny(p0_head="vote"), epochs=2, batch_size=4)
    train(ts_path, tmp_path / "narrow", TrainConfig(**cfg, jitter_m=0.01, p0_jitter_m=0.01), progress=False)
    train(ts_path, tmp_path / "wide", TrainConfig(**cfg, jitter_m=0.025, p0_jitter_m=0.025), progress=False)
    train(ts_path, tmp_path / "both", TrainConfig(**cfg, jitter_m=0.025, p0_jitter_m=0.01), progress=False)
    narrow, wide, both = (load_model(tmp_path / n, "last")[0].state_dict() for n in ("narrow", "wide", "both"))
    p0_keys = [k for k in both if k.startswith(("feat_p.", "fc_p.", "vote_p."))]
    nz_keys = [k for k in both if k.startswith(("feat_n.", "fc_n.", "out_n."))]
    assert p0_keys and nz_keys and len(p0_keys) + len(nz_keys) == len(both)
    for k in p0_keys:
        assert torch.equal(both[k], narrow[k]), k
    for k in nz_keys:
        assert torch.equal(both[k], wide[k]), k
    # the jitter matters, to both branches
    assert not torch.equal(narrow["fc_n.0.weight"], wide["fc_n.0.weight"])
    assert not torch.equal(narrow["fc_p.0.weight"], wide["fc_p.0.weight"])
    # a shared-feature arch has one crop per sample: separate P0 crops are refused by the network
    net = load_model(tmp_path / "both")[0]
    early = build_network(NetConfig(arch="early", p0_head="vote", **TINY))
    with pytest.raises(ValueError, match="separate P0 crops need the full arch"):
        early(torch.zeros(2, 16, 3), p0_points=torch.zeros(2, 16, 3))
    assert net.config.arch == "full"


def test_a_run_of_two_members_is_the_two_runs_of_their_seeds(tmp_path):
    """members=2, seed 0: member k is bit for bit the run of seed k; the run's best.pt is their
    ensemble (the mean of their predictions); --init-from is refused for an ensemble."""
    ts_path = _toy_trainset(tmp_path / "t.h5", 4, n_points=64)
    cfg = TrainConfig(net=tiny(p0_head="vote", members=2), epochs=2, batch_size=4)
    with pytest.raises(TrainError, match="trained by annotator.model.members.train_members"):
        train(ts_path, tmp_path / "ens", cfg, progress=False)
    res = train_members(ts_path, tmp_path / "ens", cfg, progress=False)
    one = dataclasses.replace(cfg, net=dataclasses.replace(cfg.net, members=1))
    runs = [train(ts_path, tmp_path / f"s{k}", dataclasses.replace(one, seed=k), progress=False) for k in range(2)]
    assert res["param_checksum"] == sum(r["param_checksum"] for r in runs)
    ens, _ = load_model(tmp_path / "ens")
    assert ens.config.members == 2
    x = torch.randn(3, 64, 3) * 0.05
    for k in range(2):
        single, _ = load_model(tmp_path / f"s{k}")
        for (name, pa), pb in zip(ens.parts[k].state_dict().items(), single.state_dict().values()):
            assert torch.equal(pa, pb), (k, name)
    singles = [load_model(tmp_path / f"s{k}")[0] for k in range(2)]
    with torch.no_grad():
        np.testing.assert_allclose(ens(x).numpy(), (0.5 * (singles[0](x) + singles[1](x))).numpy(), atol=1e-6)
    rows = (tmp_path / "ens" / "log.csv").read_text().strip().splitlines()
    assert rows[0].startswith("member,epoch,train_loss") and len(rows) == 5
    assert crop_spec_of(tmp_path / "ens").n_points == 64
    with pytest.raises(TrainError, match="already holds a run"):
        train_members(ts_path, tmp_path / "ens", cfg, progress=False)
    with pytest.raises(TrainError, match="--init-from with --members > 1 is not supported"):
        train_members(ts_path, tmp_path / "ens2", dataclasses.replace(cfg, init_from=str(tmp_path / "s0")),
                      progress=False)
    # the CLI trains an ensemble with --members
    assert main(["train", str(ts_path), "--out", str(tmp_path / "cli"), "--members", "2", "--epochs", "1",
                 "--batch-size", "4"]) == 0
    assert load_model(tmp_path / "cli")[0].config.members == 2


def test_mirror_pairs_train_on_the_mirror_mean(tmp_path, monkeypatch):
    """--mirror-pairs: every step the batch and its mirror go through the network (twice the
    rows) and the loss is taken on the mean of each pair's predictions (mirrored back)."""
    import annotator.model.train as train_mod

    ts_path = _toy_trainset(tmp_path / "t.h5", 4, n_points=64)
    seen = []
    real = train_mod.plane_loss

    def spy(raw, target, *args):
        seen.append((raw.shape[0], target.shape[0]))
        return real(raw, target, *args)

    monkeypatch.setattr(train_mod, "plane_loss", spy)
    calls = []
    orig = PlaneNet.forward

    def fwd(self, points, p0_points=None):
        if self.training:
            calls.append(points.detach().clone())
        return orig(self, points, p0_points)

    monkeypatch.setattr(PlaneNet, "forward", fwd)
    cfg = TrainConfig(net=tiny(p0_head="vote"), epochs=1, batch_size=4, mirror_pairs=True)
    a = train(ts_path, tmp_path / "a", cfg, progress=False)
    assert calls and all(len(c) == 8 for c in calls) and seen and all(r == t == 4 for r, t in seen)
    for c in calls:  # the batch, then the same crops mirrored in x
        np.testing.assert_array_equal(c[4:].numpy(), (c[:4] * torch.tensor([-1.0, 1.0, 1.0])).numpy())
    calls.clear()
    b = train(ts_path, tmp_path / "b", dataclasses.replace(cfg, mirror_pairs=False, normal_pairs=False), progress=False)
    assert calls and all(len(c) == 4 for c in calls) and a["param_checksum"] != b["param_checksum"]
    assert json.loads((tmp_path / "a" / "config.json").read_text())["config"]["mirror_pairs"] is True


def test_normal_pairs_pair_the_normal_network_only(tmp_path):
    """--normal-pairs: the P0 network trains bit for bit as without, its dropout masks too (the
    crops' masks are the draws of a run without pairs, the mirrors' come from a generator of
    their own); the normal network does not."""
    ts_path = _toy_trainset(tmp_path / "t.h5", 4, n_points=64)
    cfg = TrainConfig(net=tiny(p0_head="vote", dropout=0.3), epochs=2, batch_size=4, normal_pairs=False)
    train(ts_path, tmp_path / "a", cfg, progress=False)
    train(ts_path, tmp_path / "b", dataclasses.replace(cfg, normal_pairs=None), progress=False)  # the recipe's
    a, b = (load_model(tmp_path / n, "last")[0].state_dict() for n in ("a", "b"))
    p0_keys = [k for k in a if k.startswith(("feat_p.", "fc_p.", "vote_p."))]
    assert p0_keys and all(torch.equal(a[k], b[k]) for k in p0_keys)
    assert not torch.equal(a["fc_n.0.weight"], b["fc_n.0.weight"])
    assert json.loads((tmp_path / "b" / "config.json").read_text())["config"]["normal_pairs"] is True
    # the recipe pairs the full arch's normal network where the crops are seen mirrored, and
    # leaves the other archs (shared features), --no-mirror and --mirror-pairs without
    assert TrainConfig().pairs_normal() and not TrainConfig(mirror=False).pairs_normal()
    assert not TrainConfig(mirror_pairs=True).pairs_normal() and not TrainConfig(net=tiny(arch="early")).pairs_normal()
    TrainConfig(net=tiny(arch="early")).validate()
    with pytest.raises(TrainError, match="--normal-pairs must be off with --mirror-pairs"):
        TrainConfig(normal_pairs=True, mirror_pairs=True).validate()


def test_a_teacher_is_a_second_target_for_the_same_crops(tmp_path):
    """Distillation (--teacher): at weight 0 the run is bit for bit the run without a teacher
    (the teacher draws no random numbers and sees the student's crops); at weight 1 the student
    learns the teacher's plane instead of the labels."""
    ts_path = _toy_trainset(tmp_path / "t.h5", 4, n_points=64)
    cfg = TrainConfig(net=tiny(p0_head="vote", dropout=0.3), epochs=2, batch_size=4)
    train(ts_path, tmp_path / "teacher", cfg, progress=False)
    train(ts_path, tmp_path / "plain", cfg, progress=False)
    train(ts_path, tmp_path / "w0", dataclasses.replace(cfg, teacher=str(tmp_path / "teacher"), teacher_weight=0.0),
          progress=False)
    plain, w0 = (load_model(tmp_path / n, "last")[0].state_dict() for n in ("plain", "w0"))
    assert all(torch.equal(plain[k], w0[k]) for k in plain)
    assert json.loads((tmp_path / "w0" / "config.json").read_text())["config"]["teacher"] == str(tmp_path / "teacher")
    # A teacher whose plane is the same for every crop: P0 (0, 3, 6) cm, nz +z (mirror symmetric,
    # so its mirror mean keeps it). Taught by it alone, the student forgets the labels.
    ck = torch.load(tmp_path / "teacher" / "best.pt", weights_only=True)
    net = NetConfig.from_dict(ck["net"])
    const = build_network(dataclasses.replace(net, p0_head="fc"))
    sd = const.state_dict()
    sd["out_p.weight"].zero_()
    sd["out_p.bias"].copy_(torch.tensor([0.0, 0.03, 0.06]) / net.scale)
    sd["out_n.weight"].zero_()
    sd["out_n.bias"].copy_(torch.tensor([0.0, 0.0, 1.0]))
    (tmp_path / "const").mkdir()
    torch.save({**ck, "net": const.config.as_dict(), "model": sd}, tmp_path / "const" / "best.pt")
    long = dataclasses.replace(cfg, epochs=60, lr=3e-3, warmup_epochs=0, teacher=str(tmp_path / "const"))
    train(ts_path, tmp_path / "w1", dataclasses.replace(long, teacher_weight=1.0), progress=False)
    train(ts_path, tmp_path / "lab", dataclasses.replace(long, teacher=""), progress=False)
    ts = load_trainset(ts_path)
    idx = ts.indices("train")
    x = torch.from_numpy(ts.points[idx])
    labels = ts.labels(idx)
    for run, near_teacher in (("w1", True), ("lab", False)):
        pred = load_model(tmp_path / run)[0].predict(x).numpy()
        to_teacher = np.linalg.norm(pred[:, :3] - [0.0, 0.03, 0.06], axis=1).mean()
        to_labels = np.linalg.norm(pred[:, :3] - labels[:, :3], axis=1).mean()
        assert (to_teacher < to_labels) == near_teacher, (run, to_teacher, to_labels)
    # a teacher of other crops, or a weight out of range, is refused before anything is written
    other = _toy_trainset(tmp_path / "other.h5", 4, n_points=64, radius_m=0.04)
    with pytest.raises(TrainError, match="--teacher .*radius of 0.15 m, the training set's 0.04 m"):
        train(other, tmp_path / "bad", dataclasses.replace(cfg, teacher=str(tmp_path / "teacher")), progress=False)
    assert not (tmp_path / "bad").exists()
    with pytest.raises(TrainError, match="--teacher-weight must be between 0 and 1, got 1.5"):
        train(ts_path, tmp_path / "bad2", dataclasses.replace(cfg, teacher_weight=1.5), progress=False)
    assert not (tmp_path / "bad2").exists()


def test_init_from_and_resume_refuse_another_network(tmp_path):
    ts_path = _toy_trainset(tmp_path / "t.h5", 4, n_points=64)
    train(ts_path, tmp_path / "a", TrainConfig(net=tiny(p0_head="vote"), epochs=2, batch_size=4), progress=False)
    a, _ = load_model(tmp_path / "a", "last")
    # learning rate 0: the fine-tuned weights are the initial ones, so they must be run a's
    train(ts_path, tmp_path / "b", TrainConfig(net=tiny(p0_head="vote"), epochs=1, batch_size=4, lr=0.0, warmup_epochs=0,
                                               init_from=str(tmp_path / "a")), progress=False)
    b, _ = load_model(tmp_path / "b", "last")
    for (name, pa), pb in zip(a.named_parameters(), b.parameters()):
        assert torch.equal(pa, pb), name
    with pytest.raises(TrainError, match=r"different network \(p0_head vote there, fc here\)"):
        train(ts_path, tmp_path / "c", TrainConfig(net=tiny(p0_head="fc"), epochs=1, batch_size=4,
                                                   init_from=str(tmp_path / "a")), progress=False)
    assert not (tmp_path / "c").exists()  # refused before the run directory is made
    # resuming a run with another head (e.g. an old FC run under the new default) says so too
    before = (tmp_path / "a" / "last.pt").read_bytes()
    with pytest.raises(TrainError, match=r"--resume .*different network \(p0_head vote there, fc here\)"):
        train(ts_path, tmp_path / "a", TrainConfig(net=tiny(p0_head="fc"), epochs=3, batch_size=4), resume=True,
              progress=False)
    assert (tmp_path / "a" / "last.pt").read_bytes() == before


def test_cli_export_train_evaluate_predict_round_trip(tmp_path, capsys):
    store = tmp_path / "S.h5"
    make_store(store, n_groups=5, views=1)
    ts = tmp_path / "train.h5"
    assert main(["export", str(store), "--out", str(ts), "--points", "128", "--round", "1", "--val-fraction", "0.2",
                 "--test-fraction", "0.2"]) == 0
    run = tmp_path / "run"
    assert main(["train", str(ts), "--out", str(run), "--epochs", "3", "--batch-size", "4", "--width", "32",
                 "--fc", "32", "16"]) == 0
    for f in ("best.pt", "last.pt", "log.csv", "loss.png", "config.json"):
        assert (run / f).is_file(), f
    capsys.readouterr()
    per = tmp_path / "per.csv"
    assert main(["evaluate", str(run), str(ts), "--json", "--per-sample", str(per)]) == 0
    res = json.loads(capsys.readouterr().out)
    import csv

    rows = list(csv.DictReader(per.open()))
    assert len(rows) == 10 and {r["split"] for r in rows} == {"train", "val", "test"}
    for r in rows:  # the P0 error splits into its part along the labelled normal and in the plane
        pos, along, inp = float(r["position_m"]), float(r["along_nz_m"]), float(r["in_plane_m"])
        assert along <= pos + 1e-12 and inp <= pos + 1e-12 and abs(along ** 2 + inp ** 2 - pos ** 2) < 1e-9
    test_rows = [r for r in rows if r["split"] == "test"]
    assert abs(np.mean([float(r["angle_deg"]) for r in test_rows]) - res["test"]["angle_mae_deg"]) < 1e-9
    assert set(res) == {"train", "val", "test"}
    for sp, r in res.items():
        assert set(r) == {"n", "position_mae_m", "position_std_m", "angle_mae_deg", "angle_std_deg"}
        assert r["n"] == {"train": 6, "val": 2, "test": 2}[sp] and 0 < r["position_mae_m"] < 1 and 0 < r["angle_mae_deg"] <= 180
    # the same numbers from the API, computed against the exported labels: with one sample per
    # crop (--p0-draws 1) the fixed samples'; the recipe's two samples move P0, not the normal
    model, _ = load_model(run)
    assert model.config.p0_draws == 2
    t = load_trainset(ts)
    idx = t.indices("test")
    pred = model.set_inference(p0_draws=1).predict(torch.from_numpy(t.points[idx])).numpy()
    s = summarize_errors(*compare_planes(pred, t.labels(idx)))
    one = evaluate(run, ts, ["test"], p0_draws=1)["test"]
    assert abs(s.position_mae_m - one["position_mae_m"]) < 1e-6 and abs(s.angle_mae_deg - one["angle_mae_deg"]) < 1e-6
    assert abs(one["angle_mae_deg"] - res["test"]["angle_mae_deg"]) < 1e-9
    assert abs(one["position_mae_m"] - res["test"]["position_mae_m"]) > 1e-7
    # predict writes the store, with per-ear timing and the 6-DoF tool pose
    poses = tmp_path / "poses.json"
    assert main(["predict", str(run), str(store), "--model-id", "tiny", "--poses", str(poses)]) == 0
    rows = json.loads(poses.read_text())
    with LabelStore(store, readonly=True) as s2:
        preds = {(p.frame_id, p.roi_id): p for p in s2.predictions("tiny")}
    assert len(preds) == len(rows) == 10
    for row in rows:
        p = preds[(row["frame_id"], row["roi_id"])]
        np.testing.assert_allclose(p.p0, row["p0"], atol=1e-9)
        assert p.inference_ms > 0 and np.all(np.isfinite(p.crop_center))
        pos, q = tool_pose(row["p0"], row["nz"], (0.0, -1.0, 0.0))
        np.testing.assert_allclose(row["quaternion_wxyz"], q, atol=1e-9)
    # the onnx backend predicts the same planes
    assert main(["predict", str(run), str(store), "--model-id", "tiny-onnx", "--backend", "onnx"]) == 0
    with LabelStore(store, readonly=True) as s2:
        onnx = {(p.frame_id, p.roi_id): p for p in s2.predictions("tiny-onnx")}
    for k, p in preds.items():
        assert np.linalg.norm(onnx[k].p0 - p.p0) < 0.02  # different random samples, same model


def test_predict_from_yolo_detections(tmp_path):
    store = tmp_path / "S.h5"
    make_store(store, n_groups=2, views=1)
    ts = tmp_path / "t.h5"
    export_store(store, ts, spec=CropSpec(n_points=64), round=1)
    run = tmp_path / "run"
    train(ts, run, TrainConfig(net=tiny(), epochs=1, batch_size=4), progress=False)
    with LabelStore(store, readonly=True) as s:
        fids = s.frame_ids()
        frame = s.load_frame(fids[0])
    # a box over the left ear of the first frame: its centre pixel region holds the ear
    from annotator.model.predict import box_center_3d

    pts = frame.points.reshape(frame.shape + (3,))
    h, w = frame.shape
    d = tmp_path / "det"
    d.mkdir()
    (d / f"{fids[0]}.txt").write_text("0 0.30 0.50 0.20 0.30\n")
    c = box_center_3d(frame, (0.30, 0.50, 0.20, 0.30))
    v, u = int(0.5 * h), int(0.3 * w)
    win = pts[v - 10: v + 10, u - 10: u + 10].reshape(-1, 3)
    assert np.linalg.norm(c - np.nanmedian(win, axis=0)) < 0.03
    # NaN pixels around the centre do not matter
    fr2 = frame.points.copy().reshape(h, w, 3)
    fr2[v - 3: v + 3, u - 3: u + 3] = np.nan
    from annotator.clouds.frame import Frame

    c2 = box_center_3d(Frame(points=fr2.reshape(-1, 3), shape=frame.shape), (0.30, 0.50, 0.20, 0.30))
    assert np.all(np.isfinite(c2))
    assert main(["predict", str(run), str(store), "--model-id", "det", "--roi-from", "detections",
                 "--detections", str(d)]) == 0
    with LabelStore(store, readonly=True) as s:
        preds = s.predictions("det")
        assert [(p.frame_id, p.roi_id) for p in preds] == [(fids[0], "det0")]
        np.testing.assert_allclose(preds[0].crop_center, c, atol=1e-9)
    # frames read in two worker processes: the same ears, crops and samples; the network then runs
    # on one thread where one process runs it on torch's default threads, so a reduction split
    # over threads may differ in the last float32 bits (6e-8 near 1): 1e-5 is 0.01 mm, 1e-5 in nz.
    # Measured: identical (max difference 0.0) for training seeds 0-4 under ATEN_CPU_CAPABILITY
    # default and avx2 on a 2-core AMD EPYC (Zen 4)
    for model_id, extra in (("w1", []), ("w2", ["--workers", "2"])):
        assert main(["predict", str(run), str(store), "--model-id", model_id, *extra]) == 0
    assert main(["predict", str(run), str(store), "--model-id", "det2", "--roi-from", "detections",
                 "--detections", str(d), "--workers", "2"]) == 0
    with LabelStore(store, readonly=True) as s:
        for a, b in (("w1", "w2"), ("det", "det2")):
            pa, pb = s.predictions(a), s.predictions(b)
            assert len(pa) == len(pb) > 0 and [p.roi_id for p in pa] == [p.roi_id for p in pb]
            for x, y in zip(pa, pb):
                assert np.allclose(x.p0, y.p0, rtol=0, atol=1e-5) and np.allclose(x.nz, y.nz, rtol=0, atol=1e-5)
                assert y.inference_ms > 0
    (d / f"{fids[0]}.txt").write_text("0 1.30 0.50 0.20\n")
    assert main(["predict", str(run), str(store), "--model-id", "det", "--roi-from", "detections",
                 "--detections", str(d)]) == 2


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _ddp_worker(rank: int, world: int, port: int, ts_path: str, out: str, q) -> None:
    os.environ.update(MASTER_ADDR="127.0.0.1", MASTER_PORT=str(port), WORLD_SIZE=str(world), RANK=str(rank),
                      LOCAL_RANK=str(rank))
    import torch.distributed as dist

    res = train(ts_path, out, TrainConfig(net=tiny(), epochs=2, batch_size=8, threads=1), progress=False)
    q.put((rank, res["param_checksum"]))
    dist.destroy_process_group()


def test_ddp_two_gloo_processes_keep_identical_parameters(tmp_path):
    ts_path = str(_toy_trainset(tmp_path / "t.h5", 8, n_points=64))
    out = str(tmp_path / "ddp")
    ctx = torch.multiprocessing.get_context("spawn")
    q = ctx.Queue()
    port = _free_port()
    procs = [ctx.Process(target=_ddp_worker, args=(r, 2, port, ts_path, out, q)) for r in range(2)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(120)
    assert all(p.exitcode == 0 for p in procs), [p.exitcode for p in procs]
    sums = dict(q.get(timeout=5) for _ in range(2))
    # each rank saw a different half of every batch; averaged gradients keep the weights equal
    assert sums[0] == sums[1]
    single = train(ts_path, str(tmp_path / "single"), TrainConfig(net=tiny(), epochs=2, batch_size=4, threads=1),
                   progress=False)
    assert single["param_checksum"] != sums[0]  # a lone rank-sized run does not give that
    assert (tmp_path / "ddp" / "best.pt").is_file()
    rows = (tmp_path / "ddp" / "log.csv").read_text().strip().splitlines()
    assert len(rows) == 3  # one writer (rank 0), one row per epoch


def test_study_size_trains_on_growing_subsets(tmp_path, capsys):
    store = tmp_path / "S.h5"
    make_store(store, n_groups=6, views=1)
    ts = tmp_path / "t.h5"
    export_store(store, ts, spec=CropSpec(n_points=64), round=1, fractions=(0.67, 0.0, 0.33))
    assert main(["study-size", str(ts), "--out", str(tmp_path / "study"), "--fractions", "0.5", "1.0",
                 "--epochs", "1", "--json"]) == 0
    csv_rows = (tmp_path / "study" / "size_study.csv").read_text().strip().splitlines()
    assert len(csv_rows) == 3
    n_train = [int(r.split(",")[1]) for r in csv_rows[1:]]
    assert n_train == [4, 8]  # whole animals (2 ears each): half of 4 train animals, then all
    assert (tmp_path / "study" / "size_study.png").stat().st_size > 1000


class _RunsCode:
    """Unpickling this runs a shell command (what a crafted checkpoint would do)."""

    def __init__(self, cmd: str) -> None:
        self.cmd = cmd

    def __reduce__(self):
        return (os.system, (self.cmd,))


def test_a_crafted_checkpoint_runs_no_code_and_is_refused_clearly(tmp_path, capsys):
    ts_path = _toy_trainset(tmp_path / "t.h5", 4, n_points=64)
    run = tmp_path / "run"
    train(ts_path, run, TrainConfig(net=tiny(), epochs=1, batch_size=4), progress=False)
    good = torch.load(run / "best.pt", weights_only=True)  # what train writes loads as plain data
    marker = tmp_path / "pwned"
    evil = dict(good, meta={"x": _RunsCode(f"touch {marker}")})
    torch.save(evil, run / "best.pt")
    store = tmp_path / "S.h5"
    make_store(store, n_groups=1, views=1)
    for argv in (["evaluate", str(run), str(ts_path)], ["predict", str(run), str(store), "--model-id", "m"],
                 ["export-onnx", str(run)]):
        capsys.readouterr()
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert "best.pt: refused: the checkpoint holds objects other than tensors and plain data" in err, err
        assert f"(it refers to {os.system.__module__}.system)" in err, err
        assert "Traceback" not in err
        assert not marker.exists(), f"{argv[0]} ran the checkpoint's code"
    with LabelStore(store, readonly=True) as s:
        assert s.model_ids() == []
    # a truncated checkpoint: a clear error naming the file, no traceback
    (run / "best.pt").write_bytes(b"PK\x03\x04 not a checkpoint")
    assert main(["evaluate", str(run), str(ts_path)]) == 2
    assert "best.pt: cannot read the checkpoint" in capsys.readouterr().err


def test_train_off_a_terminal_writes_one_line_per_epoch(tmp_path):
    """`annotator train` into a log file (stderr not a TTY): one line per epoch, no tqdm bar."""
    import subprocess
    import sys

    ts_path = _toy_trainset(tmp_path / "t.h5", 4, n_points=64)
    log = tmp_path / "train.log"
    with open(log, "w") as fh:
        r = subprocess.run([sys.executable, "-m", "annotator", "train", str(ts_path), "--out", str(tmp_path / "run"),
                            "--epochs", "4", "--batch-size", "4", "--width", "32", "--fc", "32", "16"],
                           stderr=fh, stdout=subprocess.PIPE, text=True, timeout=300)
    assert r.returncode == 0, log.read_text()
    text = log.read_text()
    assert "\r" not in text
    lines = [ln for ln in text.splitlines() if ln.startswith("train epoch")]
    assert [ln.split(":")[0] for ln in lines] == [f"train epoch {k}/4" for k in range(1, 5)], text
    assert all(" loss " in ln for ln in lines)
    assert "trained 4 epochs" in r.stdout


def test_the_run_inherits_the_training_sets_crop_spec(tmp_path):
    from annotator.model.train import crop_spec_of
    from annotator.model.predict import make_predictor

    store = tmp_path / "S.h5"
    make_store(store, n_groups=2, views=1)
    ts = tmp_path / "t.h5"
    assert main(["export", str(store), "--out", str(ts), "--round", "1", "--radius", "0.12", "--points", "96",
                 "--sampling", "fps"]) == 0
    spec = CropSpec(0.12, 96, "fps")
    assert crop_spec_of(ts) == spec
    t = load_trainset(ts)
    assert t.spec == spec and t.points.shape[1] == 96
    run = tmp_path / "run"
    train(ts, run, TrainConfig(net=tiny(), epochs=1, batch_size=4), progress=False)
    assert json.loads((run / "config.json").read_text())["crop"] == spec.as_dict()
    assert crop_spec_of(run) == spec and crop_spec_of(run / "best.pt") == spec
    pred = make_predictor(run)
    assert pred.spec == spec and pred.radius == 0.12 and pred.n == 96
    # the network's input scale is the set's radius too
    model, _ = load_model(run)
    assert model.config.scale == 0.12
    # where the run has no config.json, the checkpoint says it
    (run / "config.json").unlink()
    assert crop_spec_of(run) == spec
    with pytest.raises(AnnotatorError, match=r"nothing\.h5: no such training-set file"):
        crop_spec_of(tmp_path / "nothing.h5")


def test_bad_input_to_the_model_commands_is_a_clear_error(tmp_path, capsys):
    store = tmp_path / "S.h5"
    make_store(store, n_groups=2, views=1)
    ts = tmp_path / "t.h5"
    assert main(["export", str(store), "--out", str(ts), "--round", "1", "--points", "64"]) == 0
    run = tmp_path / "run"
    assert main(["train", str(ts), "--out", str(run), "--epochs", "1", "--batch-size", "4", "--width", "32",
                 "--fc", "32", "16"]) == 0
    cases = [
        (["export", str(store), "--out", str(tmp_path / "x.h5"), "--radius", "0"], "crop radius must be a positive"),
        (["export", str(store), "--out", str(tmp_path / "x.h5"), "--points", "0"], "points per crop must be a positive"),
        (["export", str(store), "--out", str(tmp_path / "x.h5"), "--jitter", "-1"], "--jitter must be a non-negative"),
        (["train", str(ts), "--out", str(tmp_path / "r2"), "--lr", "-1"], "--lr must be a non-negative number, got -1"),
        (["train", str(ts), "--out", str(tmp_path / "r2"), "--epochs", "0"], "--epochs must be at least 1"),
        (["train", str(ts), "--out", str(tmp_path / "r2"), "--device", "toaster"], "--device 'toaster' is not a torch"),
        (["train", str(ts), "--out", str(ts)], "cannot create the run directory"),
        (["train", str(store), "--out", str(tmp_path / "r2")], "not an annotator training set"),
        (["evaluate", str(run), str(ts), "--split", "nope"], "no split 'nope'"),
        (["evaluate", str(run), str(ts), "--tta", "-1"], "--tta and --p0-draws must be 0 or more"),
        (["predict", str(run), str(store), "--model-id", "m", "--rob", "0", "0", "0"], "--rob must be a non-zero vector"),
        (["predict", str(run), str(store), "--model-id", "m", "--rob", "nan", "0", "1"], "--rob must be finite"),
        (["study-size", str(ts), "--out", str(tmp_path / "st"), "--fractions", "0", "--epochs", "1"],
         "fraction must be in (0, 1]"),
        (["predict", str(run), str(tmp_path / "nostore.h5"), "--model-id", "m"], "nostore.h5: no such store"),
        (["export-onnx", str(run), "--out", str(ts / "m.onnx")], "cannot write the ONNX file"),
        (["train", str(ts), "--out", str(tmp_path / "r2"), "--init-from", str(ts)],
         "t.h5: not a run directory or a .pt checkpoint"),
    ]
    for argv, msg in cases:
        capsys.readouterr()
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert msg in err and "Traceback" not in err, (argv, err)
    assert not (tmp_path / "x.h5").exists() and not (tmp_path / "r2" / "last.pt").exists()
    assert not list(tmp_path.glob("nostore*"))  # predict made no store
    with LabelStore(store, readonly=True) as s:
        assert s.model_ids() == []


def test_predict_with_rob_parallel_to_a_predicted_normal_keeps_the_plane_without_a_pose(tmp_path, capsys):
    """The one policy: a tool pose needs rob not parallel to nz; where it is, the plane is still
    predicted and stored, the pose is left out (None) with a warning naming frame and ROI."""
    store = tmp_path / "S.h5"
    make_store(store, n_groups=2, views=1)
    ts = tmp_path / "t.h5"
    export_store(store, ts, spec=CropSpec(n_points=64), round=1)
    run = tmp_path / "run"
    train(ts, run, TrainConfig(net=tiny(), epochs=1, batch_size=4), progress=False)
    first = tmp_path / "first.json"
    assert main(["predict", str(run), str(store), "--model-id", "a", "--poses", str(first)]) == 0
    rows = json.loads(first.read_text())
    nz = rows[0]["nz"]
    capsys.readouterr()
    out = tmp_path / "second.json"
    assert main(["predict", str(run), str(store), "--model-id", "b", "--poses", str(out),
                 "--rob", *[repr(v) for v in nz]]) == 0  # same seed: the same planes again
    printed = capsys.readouterr()
    rows2 = json.loads(out.read_text())
    assert len(rows2) == len(rows)
    assert rows2[0]["nz"] == nz and rows2[0]["position"] is None and rows2[0]["quaternion_wxyz"] is None
    assert "parallel" in rows2[0]["pose_error"] and all("pose_error" not in r for r in rows2[1:])
    assert f"frame {rows[0]['frame_id']} roi {rows[0]['roi_id']}: no tool pose" in printed.out
    assert all(r["quaternion_wxyz"] is not None for r in rows2[1:])
    with LabelStore(store, readonly=True) as s:
        assert len(s.predictions("b")) == len(rows)

