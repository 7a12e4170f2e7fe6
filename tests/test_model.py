"""The network, crops, load-time augmentation and fast inference (tiny configurations)."""

from __future__ import annotations

import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from annotator.geometry import compare_planes
from annotator.model.crop import CropError, CropSpec, bbox_center, make_crop, sphere_points
from annotator.model.data import Augment, load_trainset, mirror
from annotator.model.export import SampleSource, build_trainset
from annotator.model.infer import EarPredictor, FusedPlaneNet
from annotator.model.onnx_net import OrtPlaneNet, export_onnx
from annotator.model.netconfig import ARCHS, P0_HEADS, NetConfig
from annotator.model.network import build_network
from toy_frames import toy_frame

TINY = dict(mlp=(16, 16, 32), fc=(32, 16), dropout=0.0)

# Paths that must agree (fused vs plain, ONNX vs torch, mirrored vs not) agree only to float32
# rounding, which differs by kernel: make test checks the tolerances at the baseline kernels too.
pytestmark = pytest.mark.numerics


def _trained_like(arch: str, seed: int = 0, p0_head: str = "fc", mirror_mean: bool = False, members: int = 1):
    """A tiny net with non-trivial batch-norm statistics (a few train-mode passes) and, for the
    vote head, non-zero vote weights (it starts at the centroid)."""
    torch.manual_seed(seed)
    net = build_network(NetConfig(arch=arch, p0_head=p0_head, mirror_mean=mirror_mean, members=members, **TINY))
    net.train()
    with torch.no_grad():
        for _ in range(3):
            net(torch.randn(8, 64, 3) * 0.05 + 0.01)
        if p0_head == "vote":
            for part in (net.parts if members > 1 else [net]):
                part.vote_p.out.weight.normal_(0.0, 0.3)
                part.vote_p.out.bias.normal_(0.0, 0.3)
    return net.eval()


@pytest.mark.parametrize("p0_head", P0_HEADS)
@pytest.mark.parametrize("arch", ARCHS)
def test_network_shapes_and_permutation_invariance(arch, p0_head):
    net = _trained_like(arch, p0_head=p0_head)
    x = torch.randn(3, 200, 3) * 0.05
    out = net(x)
    assert out.shape == (3, 6)
    perm = torch.randperm(200)
    out_p = net(x[:, perm])
    assert torch.allclose(out, out_p, atol=1e-5)
    pred = net.predict(x)
    assert torch.allclose(pred[:, 3:].norm(dim=1), torch.ones(3), atol=1e-6)
    assert torch.allclose(pred[:, :3], out[:, :3] * net.config.scale, atol=1e-6)


def test_variants_differ_in_sharing():
    full = build_network(NetConfig(arch="full", **TINY))
    early = build_network(NetConfig(arch="early", **TINY))
    late = build_network(NetConfig(arch="late", **TINY))
    count = lambda m: sum(p.numel() for p in m.parameters())  # noqa: E731
    assert count(full) > count(early) > count(late)
    with pytest.raises(ValueError, match="unknown arch"):
        NetConfig(arch="middle")
    with pytest.raises(ValueError, match="unknown p0_head"):
        NetConfig(p0_head="mean")
    with pytest.raises(ValueError, match=r"dropout 1.0 is not in \[0, 1\)"):
        NetConfig(dropout=1.0)


def test_vote_head_starts_at_the_centroid_and_weights_alone_stay_inside_the_points():
    torch.manual_seed(0)
    net = build_network(NetConfig(p0_head="vote", **TINY)).eval()
    x = torch.randn(2, 300, 3) * 0.05 + torch.tensor([0.03, -0.02, 0.01])
    np.testing.assert_allclose(net.predict(x)[:, :3].numpy(), x.mean(dim=1).numpy(), atol=1e-6)
    net = _trained_like("full", seed=1, p0_head="vote")
    with torch.no_grad():  # weights only, no offsets: P0 is a convex combination of the points
        net.vote_p.out.weight[1:] = 0.0
        net.vote_p.out.bias[1:] = 0.0
    for shift in (0.0, 0.4):
        xs = x + shift
        p0 = net.predict(xs)[:, :3]
        assert torch.all(p0 >= xs.amin(dim=1) - 1e-6) and torch.all(p0 <= xs.amax(dim=1) + 1e-6)
        assert not torch.allclose(p0, xs.mean(dim=1), atol=1e-4)  # learned weights, not the mean


def test_mirror_maps_the_plane_onto_the_mirrored_points():
    rng = np.random.default_rng(1)
    pts = rng.normal(scale=0.05, size=(500, 3)).astype(np.float32)
    p0, nz = np.array([0.02, -0.01, 0.03]), np.array([0.6, 0.0, 0.8])
    d = (pts - p0) @ nz
    mp, mp0, mnz = mirror(pts, p0, nz)
    np.testing.assert_allclose((mp - mp0) @ mnz, d, atol=1e-6)  # same signed distances
    np.testing.assert_allclose(mp[:, 0], -pts[:, 0])
    np.testing.assert_allclose(mp[:, 1:], pts[:, 1:])


def _sources(n: int = 6, seed: int = 0, n_ears: int = 2):
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        frame, ears = toy_frame(rng, n_ears=n_ears)
        for k, (c, plane) in enumerate(ears):
            out.append(SampleSource(f"f{i}", f"ear{k}", f"g{i // 2}", "train", frame.points,
                                    c + rng.normal(scale=0.01, size=3), plane.p0, plane.nz))
    return out


def test_trainset_without_its_attributes_is_refused_naming_file_and_attribute(tmp_path):
    import h5py

    from annotator.model.data import TrainSetError

    built, _ = build_trainset(_sources(1), CropSpec(n_points=64))
    path = tmp_path / "t.h5"
    built.write(path)
    with h5py.File(path, "a") as f:
        del f.attrs["radius_m"]
    with pytest.raises(TrainSetError, match=r"t\.h5: missing attribute 'radius_m'"):
        load_trainset(path)


def test_augmented_batches_keep_labels_consistent(tmp_path):
    built, refused = build_trainset(_sources(3), CropSpec(n_points=256), jitter_m=0.02)
    assert not refused
    path = tmp_path / "t.h5"
    built.write(path)
    ts = load_trainset(path)
    idx = np.arange(len(ts))
    base_pts, base_lab = ts.batch(idx)
    # no jitter, no resampling: every augmented sample is the fixed crop or its mirror image
    aug_pts, aug_lab = ts.batch(idx, np.random.default_rng(0), Augment(jitter_m=0.0, mirror=True, resample=False))
    flipped = 0
    for i in idx:
        d_aug = np.sort((aug_pts[i] - aug_lab[i, :3]) @ aug_lab[i, 3:])
        d_inside = (ts.pool_points[ts.pool_start[i]: ts.pool_start[i] + ts.pool_count[i]])
        inside = sphere_points(d_inside, np.zeros(3), ts.radius_m)
        off = bbox_center(inside)
        p0c = ts.p0[i] + ts.offset[i] - ts.crop_center[i] - off
        d_ref = np.sort((inside[: ts.n_points] - off - p0c) @ ts.nz[i])
        np.testing.assert_allclose(d_aug, d_ref, atol=1e-5)
        if aug_lab[i, 3] * base_lab[i, 3] < 0:
            flipped += 1
    assert 0 < flipped < len(idx)
    # with jitter and resampling: points move, labels follow (P0 stays near the same surface)
    j_pts, j_lab = ts.batch(idx, np.random.default_rng(1), Augment(jitter_m=0.02))
    assert j_pts.shape == base_pts.shape
    assert not np.allclose(j_pts, base_pts)
    _, ang = compare_planes(np.abs(j_lab), np.abs(base_lab))
    assert np.all(ang < 1e-3)  # nz only ever mirrored in x


def test_crop_is_centred_and_flags_resampling():
    rng = np.random.default_rng(0)
    pts = rng.normal(scale=0.04, size=(300, 3)).astype(np.float32) * 0.03 / 0.04 + np.float32([0.1, 0.2, 1.0])
    pts[::10] = np.nan
    c = make_crop(pts, [0.1, 0.2, 1.0], CropSpec(0.15, 512), rng)
    assert c.resampled and c.n_in_sphere == 270 and c.points.shape == (512, 3)
    np.testing.assert_allclose(c.points.min(0) + c.points.max(0), 0, atol=1e-6)
    assert np.all(np.isfinite(c.points))
    c2 = make_crop(pts, [0.1, 0.2, 1.0], CropSpec(0.15, 128), rng)
    assert not c2.resampled and len(np.unique(c2.points, axis=0)) == 128
    with pytest.raises(CropError, match="only 0 valid points"):
        make_crop(pts, [5.0, 5.0, 5.0], CropSpec(0.15, 128), rng, what="frame x")


def test_crop_draws_are_independent_samples_of_one_sphere_the_first_as_one_draw():
    """draws=3 (a network's p0_draws): three samples of the same sphere in the same crop frame,
    the first the sample one draw gives; the predictor samples as many as its network wants."""
    rng = np.random.default_rng(0)
    pts = rng.normal(scale=0.03, size=(600, 3)).astype(np.float32) + np.float32([0.1, 0.2, 1.0])
    one = make_crop(pts, [0.1, 0.2, 1.0], CropSpec(0.15, 128), np.random.default_rng(5))
    three = make_crop(pts, [0.1, 0.2, 1.0], CropSpec(0.15, 128), np.random.default_rng(5), draws=3)
    assert three.points.shape == (3, 128, 3) and not three.resampled
    np.testing.assert_array_equal(three.points[0], one.points)
    np.testing.assert_array_equal(three.offset, one.offset)
    assert not np.array_equal(three.points[1], three.points[0]) and not np.array_equal(three.points[2], three.points[1])
    inside = {tuple(p) for p in pts[np.linalg.norm(pts - [0.1, 0.2, 1.0], axis=1) <= 0.15] - one.offset.astype(np.float32)}
    assert all(tuple(p) in inside for p in three.points.reshape(-1, 3))
    net = _trained_like("full", seed=3, p0_head="vote", mirror_mean=True).set_inference(p0_draws=2)
    pred = EarPredictor(FusedPlaneNet(net, 128), CropSpec(0.15, 128), seed=4)
    assert pred.draws == 2
    crop, off, _ = pred.crop(SimpleNamespace(points=pts), [0.1, 0.2, 1.0])
    assert crop.shape == (2, 128, 3)
    p0, nz, _ = EarPredictor(FusedPlaneNet(net, 128), CropSpec(0.15, 128), seed=4).predict(SimpleNamespace(points=pts), [0.1, 0.2, 1.0])
    ref = net.predict(torch.from_numpy(crop)[None])[0].numpy()
    np.testing.assert_allclose(p0, ref[:3] + off, atol=2e-5)
    np.testing.assert_allclose(nz, ref[3:], atol=2e-5)


@pytest.mark.parametrize("mirror_mean", [False, True])
@pytest.mark.parametrize("p0_head", P0_HEADS)
@pytest.mark.parametrize("arch", ARCHS)
def test_fused_inference_equals_the_network(arch, p0_head, mirror_mean):
    net = _trained_like(arch, seed=3, p0_head=p0_head, mirror_mean=mirror_mean)
    x = (torch.randn(128, 3) * 0.05).numpy()
    fused = FusedPlaneNet(net, 128)
    ref = net.predict(torch.from_numpy(x)[None])[0].numpy()
    np.testing.assert_allclose(fused.predict(x), ref, atol=2e-5)
    np.testing.assert_allclose(fused.predict(x), ref, atol=2e-5)  # buffers reused: same answer


@pytest.mark.parametrize("arch, p0_head, mirror_mean", [("full", "fc", False), ("late", "fc", False),
                                                       ("full", "vote", False), ("early", "vote", False),
                                                       ("full", "vote", True)])
def test_onnx_runtime_gives_the_same_numbers(tmp_path, arch, p0_head, mirror_mean):
    net = _trained_like(arch, seed=4, p0_head=p0_head, mirror_mean=mirror_mean)
    path = export_onnx(net, tmp_path / "m.onnx", 128)
    ort = OrtPlaneNet(path)
    fused = FusedPlaneNet(net, 128)
    rng = np.random.default_rng(0)
    for _ in range(3):
        x = rng.normal(scale=0.05, size=(128, 3)).astype(np.float32)
        np.testing.assert_allclose(ort.predict(x), fused.predict(x), atol=2e-5)


@pytest.mark.parametrize("p0_head", P0_HEADS)
def test_mirror_mean_makes_the_network_mirror_equivariant(p0_head):
    """With mirror_mean the prediction for a mirrored crop is exactly the mirrored prediction,
    and it is the mean of the plain network's prediction and its mirrored pass."""
    net = _trained_like("full", seed=5, p0_head=p0_head, mirror_mean=True)
    x = torch.randn(2, 128, 3) * 0.05
    m = torch.tensor([-1.0, 1.0, 1.0])
    with torch.no_grad():
        out, out_m = net(x), net(x * m)
        np.testing.assert_allclose(out_m.numpy(), (out * m.repeat(2)).numpy(), atol=1e-6)
        net.set_inference(mirror_mean=False)
        plain, plain_m = net(x), net(x * m)
    np.testing.assert_allclose(out.numpy(), (0.5 * (plain + plain_m * m.repeat(2))).numpy(), atol=1e-6)
    assert not np.allclose(plain.numpy(), out.numpy(), atol=1e-3)  # the plain network is not equivariant


@pytest.mark.parametrize("mirror_mean", [False, True])
def test_members_predict_the_mean_of_their_predictions(mirror_mean):
    """members=2: the raw output is the mean of the two networks' (each with its own mirror mean
    where mirror_mean); fused inference gives the same numbers."""
    net = _trained_like("full", seed=6, p0_head="vote", mirror_mean=mirror_mean, members=2)
    a, b = net.parts
    assert a.config.members == b.config.members == 1 and a.config.mirror_mean == mirror_mean
    assert not torch.equal(a.fc_n[0].weight, b.fc_n[0].weight)  # each member its own initial weights
    x = torch.randn(2, 128, 3) * 0.05
    with torch.no_grad():
        np.testing.assert_allclose(net(x).numpy(), (0.5 * (a(x) + b(x))).numpy(), atol=1e-6)
    assert not np.allclose(a(x).detach().numpy(), b(x).detach().numpy(), atol=1e-3)
    fused = FusedPlaneNet(net, 128)
    np.testing.assert_allclose(fused.predict(x[0].numpy()), net.predict(x[:1])[0].numpy(), atol=2e-5)
    # the ensemble's switch reaches its members (the suggestions' test-time augmentation turns it off)
    net.set_inference(mirror_mean=not mirror_mean)
    with torch.no_grad():
        np.testing.assert_allclose(net(x).numpy(), (0.5 * (a(x) + b(x))).numpy(), atol=1e-6)
    assert a.config.mirror_mean == (not mirror_mean)
    assert FusedPlaneNet(net, 128).parts[0].copies == (1 if mirror_mean else 2)


def test_fused_inference_without_onednn_gives_the_same_numbers(monkeypatch):
    """Where oneDNN's fused linear + ReLU is missing, the addmm path computes the same network."""
    import annotator.model.infer as infer

    net = _trained_like("full", seed=9, p0_head="vote", mirror_mean=True)
    x = (torch.randn(128, 3) * 0.05).numpy()
    fast = FusedPlaneNet(net, 128)
    monkeypatch.setattr(infer, "_LINEAR_RELU", False)
    plain = FusedPlaneNet(net, 128)
    assert plain._lin is None
    ref = net.predict(torch.from_numpy(x)[None])[0].numpy()
    np.testing.assert_allclose(plain.predict(x), ref, atol=2e-5)
    np.testing.assert_allclose(fast.predict(x), ref, atol=2e-5)


def test_bfloat16_inference_stays_near_float32():
    """precision="bfloat16" (the per-point layers; what `predict --precision auto` runs where the
    CPU has bfloat16 in hardware): the same plane within bfloat16's rounding, on any CPU."""
    from annotator.model.infer import InferenceError, resolve_precision

    net = _trained_like("full", seed=8, p0_head="vote", mirror_mean=True)
    x = np.random.default_rng(2).normal(scale=0.05, size=(128, 3)).astype(np.float32)
    a = FusedPlaneNet(net, 128).predict(x)
    fused = FusedPlaneNet(net, 128, precision="bfloat16")
    assert fused.precision == "bfloat16"
    b = fused.predict(x)
    assert np.linalg.norm(a[:3] - b[:3]) < 1e-3  # m
    assert compare_planes(a[None], b[None])[1][0] < 1.0  # degrees
    assert not np.array_equal(a, b)  # it did run in bfloat16
    assert resolve_precision("auto") in ("float32", "bfloat16")
    with pytest.raises(InferenceError, match="unknown precision 'half'"):
        FusedPlaneNet(net, 128, precision="half")


def test_members_export_to_onnx(tmp_path):
    net = _trained_like("full", seed=7, p0_head="vote", mirror_mean=True, members=2)
    ort = OrtPlaneNet(export_onnx(net, tmp_path / "m.onnx", 128))
    fused = FusedPlaneNet(net, 128)
    x = np.random.default_rng(1).normal(scale=0.05, size=(128, 3)).astype(np.float32)
    np.testing.assert_allclose(ort.predict(x), fused.predict(x), atol=2e-5)
    with pytest.raises(ValueError, match="members 0 is not a positive number"):
        NetConfig(members=0)


@pytest.mark.parametrize("arch, p0_head, mirror_mean, members", [
    ("full", "vote", True, 1), ("full", "fc", False, 1), ("early", "vote", True, 1), ("late", "vote", False, 1),
    ("full", "vote", True, 2)])
def test_p0_draws_average_p0_over_the_samples_and_take_nz_from_the_first(tmp_path, arch, p0_head, mirror_mean,
                                                                         members):
    """p0_draws D: a crop as D samples (B, D, n, 3); P0 is the mean of the samples' P0 (each with
    its mirror mean), nz the first sample's. Fused inference (which runs the P0 network alone on
    the other samples) and ONNX give the same numbers; fewer samples than D are the mean of those."""
    from annotator.model.infer import InferenceError

    net = _trained_like(arch, seed=11, p0_head=p0_head, mirror_mean=mirror_mean, members=members)
    net.set_inference(p0_draws=3)
    assert all(part.config.p0_draws == 3 for part in getattr(net, "parts", [net]))
    x = torch.randn(2, 3, 128, 3) * 0.05
    with torch.no_grad():
        out = net(x)
        one = [net(x[:, j]) for j in range(3)]
    assert not np.allclose(one[0][:, :3].numpy(), one[1][:, :3].numpy(), atol=1e-3)  # the samples differ
    np.testing.assert_allclose(out[:, :3].numpy(), torch.stack([o[:, :3] for o in one]).mean(0).numpy(), atol=1e-6)
    np.testing.assert_allclose(out[:, 3:].numpy(), one[0][:, 3:].numpy(), atol=1e-6)
    fused = FusedPlaneNet(net, 128)
    ref = net.predict(x[:1])[0].numpy()
    np.testing.assert_allclose(fused.predict(x[0].numpy()), ref, atol=2e-5)
    np.testing.assert_allclose(fused.predict(x[0, :2].numpy()), net.predict(x[:1, :2])[0].numpy(), atol=2e-5)
    np.testing.assert_allclose(fused.predict(x[0, 0].numpy()), net.predict(x[:1, 0])[0].numpy(), atol=2e-5)
    np.testing.assert_allclose(fused.predict(x[0].numpy()), ref, atol=2e-5)  # buffers reused: same answer
    ort = OrtPlaneNet(export_onnx(net, tmp_path / "m.onnx", 128))
    assert ort.p0_draws == 3
    np.testing.assert_allclose(ort.predict(x[0].numpy()), ref, atol=2e-5)
    with pytest.raises(InferenceError, match=r"shape \(4, 128, 3\)"):
        fused.predict(np.zeros((4, 128, 3), np.float32))
    with pytest.raises(ValueError, match=r"for inference \(eval mode\) only"):
        net.train()(x)
    with pytest.raises(ValueError, match="p0_draws 0 is not a positive number"):
        NetConfig(p0_draws=0)
    assert NetConfig.from_dict({"arch": "full"}).p0_draws == 1  # a run from before draws: one sample
    assert NetConfig.recipe().p0_draws == 2


def test_window_crop_equals_a_full_scan():
    frame, ears = toy_frame(np.random.default_rng(2))
    net = FusedPlaneNet(_trained_like("full"), 64)
    pred = EarPredictor(net, CropSpec(0.15, 64))
    for c, _ in ears:
        win = pred._window(frame, np.asarray(c))
        a = sphere_points(win, c, 0.15)
        b = sphere_points(frame.points, c, 0.15)
        assert len(a) == len(b) > 1000
        # camera-frame points: a camera-to-world pose (synthetic frames carry one) changes nothing
        posed = dataclasses.replace(frame, extrinsics=np.diag([1.0, -1.0, -1.0, 1.0]))
        win_posed = pred._window(posed, np.asarray(c))
        assert len(win_posed) == len(win) < len(frame.points) // 4
        p0, nz, _ = pred.predict(frame, c)
        assert np.all(np.isfinite(p0)) and abs(np.linalg.norm(nz) - 1) < 1e-9


@pytest.mark.parametrize("uc, vc, z", [(41.6, 211.0, 1.61), (472.4, 211.0, 1.61), (257.0, 40.0, 1.0),
                                       (30.0, 380.0, 0.8)])
def test_window_holds_every_sphere_point_off_the_optical_axis(uc, vc, z):
    """A sphere off the optical axis projects wider than fx r / (z - r): the window must still
    hold every pixel whose ray meets it. Each pixel's point is the point of its ray closest to
    the centre, so every ray that meets the sphere has a point inside it."""
    from annotator.clouds.camera import KINECT_V2 as intr
    from annotator.clouds.frame import Frame

    v, u = np.mgrid[0:intr.height, 0:intr.width].astype(np.float64)
    rays = np.stack([(u - intr.cx) / intr.fx, (v - intr.cy) / intr.fy, np.ones_like(u)], axis=-1)
    c = np.array([(uc - intr.cx) * z / intr.fx, (vc - intr.cy) * z / intr.fy, z])
    depth = (rays @ c) / np.einsum("hwi,hwi->hw", rays, rays)
    frame = Frame(points=(rays * depth[..., None]).reshape(-1, 3), shape=(intr.height, intr.width),
                  intrinsics=intr)
    pred = EarPredictor(FusedPlaneNet(_trained_like("full"), 64), CropSpec(0.15, 64))
    full = sphere_points(frame.points, c, 0.15)
    np.testing.assert_array_equal(sphere_points(pred._window(frame, c), c, 0.15), full)
    assert len(full) > 1000


def test_crop_spec_validates_and_round_trips():
    spec = CropSpec(0.12, 256, "fps")
    assert CropSpec.from_dict(spec.as_dict()) == spec
    assert CropSpec.from_dict({"radius_m": 0.15, "n_points": 1024}) == CropSpec()  # older sets: random
    assert CropSpec().radius_m == 0.15
    for bad, msg in [(dict(radius_m=0.0), "crop radius must be a positive"),
                     (dict(radius_m=float("nan")), "crop radius must be a positive"),
                     (dict(n_points=0), "points per crop must be a positive"),
                     (dict(n_points=1.5), "points per crop must be a positive whole number"),
                     (dict(sampling="grid"), "unknown sampling 'grid'")]:
        with pytest.raises(CropError, match=msg):
            CropSpec(**bad)
    with pytest.raises(CropError, match="t.h5: missing 'n_points'"):
        CropSpec.from_dict({"radius_m": 0.1}, where="t.h5")


def test_crop_center_is_the_rois_else_the_frames_bounding_box_centre():
    from annotator.clouds.frame import Frame
    from annotator.model.crop import crop_center
    from annotator.store.records import Roi

    pts = np.array([[0.0, 0.0, 1.0], [0.2, -0.1, 1.4], [np.nan, np.nan, np.nan], [0.1, 0.3, 1.2]], np.float32)
    frame = Frame(points=pts)
    np.testing.assert_allclose(crop_center(frame, Roi("f", "r", np.array([0.1, 0.2, 0.3]))), [0.1, 0.2, 0.3])
    np.testing.assert_allclose(crop_center(frame, [0.1, 0.2, 0.3]), [0.1, 0.2, 0.3])
    fallback = [0.1, 0.1, 1.2]  # bounding box of the finite points, NaN rows ignored
    for roi in (None, Roi("f", "r", np.full(3, np.nan)), [np.nan, 0.0, 1.0]):
        np.testing.assert_allclose(crop_center(frame, roi), fallback, atol=1e-7)
    np.testing.assert_allclose(crop_center(pts), fallback, atol=1e-7)  # plain points work too
    np.testing.assert_allclose(crop_center(frame, None, fallback=[1.0, 2.0, 3.0]), [1.0, 2.0, 3.0])  # precomputed
    np.testing.assert_allclose(crop_center(frame, [0.1, 0.2, 0.3], fallback=[1.0, 2.0, 3.0]), [0.1, 0.2, 0.3])
    assert np.all(np.isnan(crop_center(np.full((4, 3), np.nan, np.float32))))
    with pytest.raises(CropError, match="crop centre is not 3 finite numbers"):
        make_crop(pts, crop_center(np.full((4, 3), np.nan, np.float32)))


def test_trainset_writes_are_atomic_and_subsets_keep_the_spec(tmp_path):
    from annotator.model.trainset import TrainSetError, read_crop_spec, subset_trainset, write_trainset

    built, _ = build_trainset(_sources(2), CropSpec(0.14, 64))
    path = tmp_path / "t.h5"
    built.write(path, label_source="toy")
    before = path.read_bytes()
    bad = dict(built.samples, points=built.samples["points"][:-1] + [np.zeros((3, 3), np.float32)])
    with pytest.raises(TrainSetError, match=r"sample 3 has points of shape \(3, 3\), the others \(64, 3\)"):
        write_trainset(path, bad, built.spec)  # ragged points: refused mid-write
    assert path.read_bytes() == before and [p.name for p in tmp_path.iterdir()] == ["t.h5"]
    with pytest.raises(TrainSetError, match="cannot write the training set"):
        write_trainset(tmp_path / "t.h5" / "inside.h5", built.samples, built.spec)
    sub = tmp_path / "s.h5"
    subset_trainset(path, sub, np.array([3, 1]))
    a, b = load_trainset(path), load_trainset(sub)
    assert read_crop_spec(sub) == CropSpec(0.14, 64) == b.spec
    np.testing.assert_array_equal(b.points, a.points[[3, 1]])
    np.testing.assert_array_equal(b.frame_id, a.frame_id[[3, 1]])
    for k, i in enumerate([3, 1]):
        np.testing.assert_array_equal(b.pool_points[b.pool_start[k]: b.pool_start[k] + b.pool_count[k]],
                                      a.pool_points[a.pool_start[i]: a.pool_start[i] + a.pool_count[i]])
    import h5py

    with h5py.File(sub) as f:
        assert f.attrs["label_source"] == "toy" and f.attrs["jitter_m"] == 0.03


def test_a_damaged_training_set_is_refused_naming_file_and_dataset(tmp_path):
    import h5py

    from annotator.model.data import TrainSetError

    built, _ = build_trainset(_sources(1), CropSpec(n_points=64))
    path = tmp_path / "t.h5"
    built.write(path)
    with h5py.File(path, "a") as f:
        del f["nz"]
        f["nz"] = np.zeros((len(f["p0"]), 2), np.float32)
    with pytest.raises(TrainSetError, match=r"t\.h5: dataset 'nz' must be numbers of shape \(rows, 3\)"):
        load_trainset(path)
    with h5py.File(path, "a") as f:
        del f["nz"]
        f["nz"] = np.zeros((len(f["p0"]) + 1, 3), np.float32)
    with pytest.raises(TrainSetError, match=r"t\.h5: dataset 'nz' has \d+ rows, not N = "):
        load_trainset(path)
    path.write_bytes(b"\x89HDF\r\n\x1a\n" + b"\0" * 64)
    with pytest.raises(TrainSetError, match=r"t\.h5: not an HDF5 file"):
        load_trainset(path)
