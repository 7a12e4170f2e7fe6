"""Synthetic datasets in the label store: write_dataset/write_splits, the synth CLI and the
bundled sample (datasets/sample/sample.h5), which `make sample` must regenerate bit for bit."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from annotator.cli import main
from annotator.errors import AnnotatorError
from annotator.geometry import compare_planes
from annotator.store import LabelStore
from annotator.synth import SceneConfig, SimAnnotator, SplitPlan, generate_scene, preset_plans, write_dataset, write_splits
from annotator.synth.dataset import scene_seed

REPO = Path(__file__).resolve().parent.parent
SAMPLE = REPO / "datasets" / "sample" / "sample.h5"


def _dir_bytes(path: Path) -> int:
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file())


def _planes(p0: np.ndarray, nz: np.ndarray, exact: bool) -> tuple:
    # Bit-exact on one machine. Across CPUs, numpy's float64 trig/pow kernels (SSE, AVX2,
    # AVX-512 builds) may differ in the last bit of the anatomy's normals; frames do not
    # (depth is quantised to millimetres), so planes are compared to 1e-9 m / 1e-9 there.
    a, b = np.asarray(p0, np.float64), np.asarray(nz, np.float64)
    if not exact:
        a, b = np.round(a, 9), np.round(b, 9)
    return tuple(a.tolist()), tuple(b.tolist())


def _labels(store: LabelStore, exact: bool = True) -> dict:
    """Everything label-like in a store, as comparable tuples (no timestamps/uids)."""
    return {
        "frames": [(i.frame_id, i.group, i.split, i.camera_id, i.source, i.n_valid) for i in store.frame_infos()],
        "rois": [(r.frame_id, r.roi_id, tuple(np.asarray(r.center).tolist())) for r in store.rois()],
        "refs": [(r.frame_id, r.roi_id, *_planes(r.p0, r.nz, exact)) for r in store.references()],
        "demos": sorted((d.frame_id, d.roi_id, d.annotator, d.round, *_planes(d.p0, d.nz, exact), d.status, d.provenance)
                        for d in store.demonstrations()),
    }


# ------------------------------------------------------------------ the bundled sample


@pytest.fixture(scope="module")
def sample_store():
    if not SAMPLE.exists():
        pytest.fail(f"{SAMPLE} is missing: run `make sample`")
    with LabelStore(SAMPLE, readonly=True) as s:
        yield s


def test_sample_dataset_contents(sample_store):
    s = sample_store
    infos = s.frame_infos()
    assert len(infos) == 24
    groups: dict[str, list] = {}
    for i in infos:
        groups.setdefault(i.group, []).append(i)
        assert i.has_cloud and i.shape == (424, 512) and i.n_points == 424 * 512
    assert len(groups) == 12 and all(sorted(f.camera_id for f in g) == ["left", "right"] for g in groups.values())
    # leakage-free splits: every animal's frames in one split
    assert all(len({f.split for f in g}) == 1 for g in groups.values())
    assert sorted(f.split for f in infos).count("train") == 16
    assert {f.split for f in infos} == {"train", "val", "test"}
    rois = s.rois()
    refs = {(r.frame_id, r.roi_id): r for r in s.references()}
    assert len(rois) >= 24 and len(refs) == len(rois)
    assert {(r.frame_id, r.roi_id) for r in rois} == set(refs)
    # a simulated annotator's two blind rounds, one demonstration per ROI each
    for rnd in (1, 2):
        demos = s.demonstrations(annotator="sim-expert", round=rnd)
        assert len(demos) == len(rois)
        assert all(d.provenance == "synthetic" and d.status == "ok" for d in demos)
    d1 = {(d.frame_id, d.roi_id): d for d in s.demonstrations(annotator="sim-expert", round=1)}
    d2 = {(d.frame_id, d.roi_id): d for d in s.demonstrations(annotator="sim-expert", round=2)}
    keys = sorted(d1)
    pos, ang = compare_planes(np.stack([np.r_[d1[k].p0, d1[k].nz] for k in keys]),
                              np.stack([np.r_[d2[k].p0, d2[k].nz] for k in keys]))
    assert 0.004 < pos.mean() < 0.016 and 2.5 < ang.mean() < 9.0  # ~ 0.009 m / 5.4 deg
    # the reference P0 lies near its ear in the stored cloud
    for r in rois[:6]:
        f = s.load_frame(r.frame_id)
        pts = f.valid_points().astype(np.float64)
        ref = refs[(r.frame_id, r.roi_id)]
        assert np.linalg.norm(pts - ref.p0, axis=1).min() < 0.05
        assert np.linalg.norm(np.asarray(r.center) - ref.p0) < 0.15


def test_sample_dataset_is_small_enough():
    folder = SAMPLE.parent
    assert _dir_bytes(folder) <= 10_000_000


@pytest.mark.numerics  # bytes from float kernels: make test reruns it at the baseline kernels
def test_make_sample_regenerates_the_sample_bit_for_bit(tmp_path, sample_store):
    out = tmp_path / "sample.h5"
    assert main(["synth", "--preset", "sample", "--out", str(out), "--no-progress"]) == 0
    with LabelStore(out, readonly=True) as fresh:
        assert _labels(fresh, exact=False) == _labels(sample_store, exact=False)
        for fid in sample_store.frame_ids():
            a, b = sample_store.load_frame(fid), fresh.load_frame(fid)
            assert a.points.tobytes() == b.points.tobytes()
            assert a.colors.tobytes() == b.colors.tobytes()
    # the frame cloud files themselves are byte-identical (no timestamps in them)
    committed = sorted((SAMPLE.parent / "sample.frames").iterdir())
    regenerated = sorted((tmp_path / "sample.frames").iterdir())
    assert [p.name for p in committed] == [p.name for p in regenerated]
    for a, b in zip(committed, regenerated):
        assert a.read_bytes() == b.read_bytes(), a.name


# ------------------------------------------------------------------ writer and CLI


def test_same_seed_gives_bit_identical_labels(tmp_path):
    """On one machine the whole dataset, planes included, is bit-for-bit reproducible."""
    ann = (SimAnnotator("sim", 1), SimAnnotator("sim", 2))
    for name in ("a.h5", "b.h5"):
        write_dataset(tmp_path / name, 2, seed=11, split="train", annotators=ann, progress=False)
    with LabelStore(tmp_path / "a.h5", readonly=True) as a, LabelStore(tmp_path / "b.h5", readonly=True) as b:
        assert _labels(a, exact=True) == _labels(b, exact=True)
        for fid in a.frame_ids():
            assert a.load_frame(fid).points.tobytes() == b.load_frame(fid).points.tobytes()
    other = tmp_path / "c.h5"
    write_dataset(other, 2, seed=12, split="train", annotators=ann, progress=False)
    with LabelStore(tmp_path / "a.h5", readonly=True) as a, LabelStore(other, readonly=True) as c:
        assert _labels(a)["refs"] != _labels(c)["refs"]


def test_write_dataset_round_trips_through_the_store(tmp_path):
    ann = (SimAnnotator("alice", 1), SimAnnotator("bob", 1, position_sigma_m=0.0, angle_sigma_deg=0.0))
    summary = write_dataset(tmp_path / "d.h5", 2, seed=42, split="train", annotators=ann, progress=False)
    assert summary.n_frames == 4 and summary.n_animals == 2
    views = generate_scene(scene_seed(42, 0)) + generate_scene(scene_seed(42, 1))
    with LabelStore(tmp_path / "d.h5", readonly=True) as s:
        assert len(s.frame_ids()) == 4 and summary.n_rois == len(s.rois()) == sum(len(v.ears) for v in views)
        for v in views:
            fid = f"{v.group}_{v.frame.camera_id}"
            info = s.frame_info(fid)
            assert (info.group, info.split, info.camera_id, info.source) == (v.group, "train", v.frame.camera_id, v.frame.source)
            back = s.load_frame(fid)
            assert back.points.tobytes() == v.frame.points.tobytes()
            assert back.colors.tobytes() == v.frame.colors.tobytes()
            refs = {r.roi_id: r for r in s.references(fid)}
            for ear in v.ears:
                ref = refs[ear.roi_id]
                assert np.array_equal(ref.p0, ear.reference.p0) and np.array_equal(ref.nz, ear.reference.nz)
                roi = [r for r in s.rois(fid) if r.roi_id == ear.roi_id][0]
                assert np.allclose(roi.center, ear.center)
                exact = s.latest(fid, ear.roi_id, "bob", 1)
                assert np.allclose(exact.p0, ear.reference.p0) and np.allclose(exact.nz, ear.reference.nz)
                noisy = s.latest(fid, ear.roi_id, "alice", 1)
                assert 0 < np.linalg.norm(noisy.p0 - ear.reference.p0) < 0.05
        assert summary.n_demonstrations == 2 * summary.n_rois == len(s.demonstrations())


def test_split_plans_by_ear_count_stop_exactly(tmp_path):
    summary = write_splits(tmp_path / "e.h5", [SplitPlan("val", SceneConfig().shifted(), n_ears=5)], seed=3, progress=False)
    assert summary.n_rois == 5 and summary.per_split["val"]["rois"] == 5
    with LabelStore(tmp_path / "e.h5", readonly=True) as s:
        assert len(s.rois()) == 5 and {i.split for i in s.frame_infos()} == {"val"}


def test_paper_preset_has_table1_sizes_and_a_shifted_val_viewpoint():
    plans = {p.split: p for p in preset_plans("paper")}
    assert {k: p.n_ears for k, p in plans.items()} == {"train": 1632, "val": 393, "test": 220}
    base, val = plans["train"].config, plans["val"].config
    assert plans["test"].config == base
    for rng_name in ("camera_distance_m", "camera_elevation_deg", "camera_azimuth_deg"):
        lo, hi = getattr(base, rng_name)
        vlo, vhi = getattr(val, rng_name)
        assert vlo < lo and vhi > hi  # wider: the movable tripod
    assert val.camera_roll_deg > base.camera_roll_deg


def test_cli_writes_a_store_with_simulated_annotators(tmp_path, capsys):
    out = tmp_path / "cli.h5"
    rc = main(["synth", "--out", str(out), "--n-animals", "1", "--seed", "5", "--split", "test",
               "--annotator", "ann1", "--round", "1", "--annotator", "ann1", "--round", "2",
               "--position-sigma-m", "0.004", "--no-progress"])
    assert rc == 0
    assert "2 frames" in capsys.readouterr().out
    with LabelStore(out, readonly=True) as s:
        assert len(s.frame_ids()) == 2 and {i.split for i in s.frame_infos()} == {"test"}
        assert sorted(s.rounds("ann1")) == [1, 2]
        assert len(s.demonstrations(annotator="ann1", round=2)) == len(s.rois()) > 0
    # an existing store is never overwritten silently
    rc = main(["synth", "--out", str(out), "--n-animals", "1", "--no-progress"])
    assert rc == 2
    assert "already exists" in capsys.readouterr().err
    with LabelStore(out, readonly=True) as s:
        assert len(s.demonstrations()) > 0


@pytest.mark.parametrize("args, message", [
    (["--round", "2"], "need --annotator"),
    (["--preset", "sample", "--n-animals", "3"], "--preset none only"),
    (["--annotator", "a", "--annotator", "b", "--round", "1", "--round", "2", "--round", "3"], "given 3 times"),
    (["--annotator", "a", "--round", "0"], "round must be >= 1"),
    (["--n-animals", "0"], "must be >= 1"),
])
def test_cli_rejects_bad_arguments(tmp_path, capsys, args, message):
    out = tmp_path / "bad.h5"
    assert main(["synth", "--out", str(out), "--no-progress", *args]) == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


def test_writer_refuses_a_missing_directory(tmp_path):
    with pytest.raises(AnnotatorError, match="does not exist"):
        write_dataset(tmp_path / "nope" / "x.h5", 1, seed=0, progress=False)


def test_the_presets_live_in_synth_and_the_cli_offers_each():
    """Issue 22: plans, seeds and annotators of every preset come from annotator.synth; the CLI's
    --preset choices are exactly those presets."""
    import typing

    from annotator.cli.data_cmds import synth
    from annotator.synth import PRESET_SEED, PRESETS, preset_annotators

    assert typing.get_args(typing.get_type_hints(synth)["preset"]) == PRESETS == tuple(PRESET_SEED)
    assert [(a.name, a.round) for a in preset_annotators("sample")] == [("sim-expert", 1), ("sim-expert", 2)]
    assert preset_annotators("none") == [] and PRESET_SEED["sample"] == 7
    assert sum(p.n_animals for p in preset_plans("sample")) == 12 and preset_plans("none")[0].n_animals == 12
    with pytest.raises(ValueError, match="unknown preset 'big'"):
        preset_annotators("big")
