"""Store -> training set: layout, labels, leakage-free splits, --split, refusals."""

from __future__ import annotations

import json

import h5py
import numpy as np
import pytest

from annotator.cli import main
from annotator.model.crop import CropSpec
from annotator.model.export import ExportError, assign_splits, export_store
from toy_frames import make_store
from annotator.store import LabelStore


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    path = tmp_path_factory.mktemp("export") / "S.h5"
    truth = make_store(path)
    return path, truth


def _read(path):
    with h5py.File(path, "r") as f:
        d = {k: f[k][()] for k in ("points", "p0", "nz", "offset", "crop_center", "n_in_sphere", "resampled")}
        for k in ("frame_id", "roi", "group", "split"):
            d[k] = np.array([x.decode() for x in f[k][()]])
        d["attrs"] = dict(f.attrs)
        d["pool_count"] = f["pool/count"][()]
        d["pool_start"] = f["pool/start"][()]
        d["pool"] = f["pool/points"][()]
    return d


def test_layout_and_labels_map_back_to_the_camera_frame(store, tmp_path):
    path, truth = store
    out = tmp_path / "train.h5"
    rep = export_store(path, out, labels="references", spec=CropSpec(n_points=256), round=None)
    d = _read(out)
    n = len(truth)
    assert rep.n_samples == n and d["points"].shape == (n, 256, 3) and d["points"].dtype == np.float32
    assert d["attrs"]["format"] == "annotator-trainset" and d["attrs"]["mirror_axis"] == "x"
    for i in range(n):
        plane = truth[(d["frame_id"][i], d["roi"][i])]
        np.testing.assert_allclose(d["p0"][i] + d["offset"][i], plane.p0, atol=1e-5)  # crop -> camera frame
        np.testing.assert_allclose(d["nz"][i], plane.nz, atol=1e-6)
        pool = d["pool"][d["pool_start"][i]: d["pool_start"][i] + d["pool_count"][i]] + d["crop_center"][i]
        inside = pool[np.linalg.norm(pool - d["crop_center"][i], axis=1) <= 0.15]
        assert len(inside) == d["n_in_sphere"][i]
        np.testing.assert_allclose(d["offset"][i], (inside.min(0) + inside.max(0)) / 2, atol=1e-5)  # bbox centre
        pts = d["points"][i]
        assert np.linalg.norm(pts, axis=1).max() <= 2 * 0.15 + 1e-6
        assert d["pool_count"][i] >= d["n_in_sphere"][i]
    # the crop centre is the ROI's, not P0: P0 sits centimetres from it
    dist = np.linalg.norm(d["p0"] + d["offset"] - d["crop_center"], axis=1)
    assert dist.mean() > 0.02


def test_splits_never_separate_an_animal(store, tmp_path):
    path, _ = store
    out = tmp_path / "t.h5"
    export_store(path, out, spec=CropSpec(n_points=64), fractions=(0.5, 0.25, 0.25), round=1)
    d = _read(out)
    by_group = {}
    for g, s in zip(d["group"], d["split"]):
        by_group.setdefault(g, set()).add(s)
    assert len(by_group) == 6 and all(len(s) == 1 for s in by_group.values())
    assert {next(iter(s)) for s in by_group.values()} == {"train", "val", "test"}
    # each group: 2 views x 2 ears, all in one split
    assert all(np.sum(d["group"] == g) == 4 for g in by_group)
    # folds partition the groups; every group is tested exactly once
    tested = []
    for k in range(3):
        export_store(path, out, spec=CropSpec(n_points=64), folds=3, fold=k, round=1)
        d = _read(out)
        assert set(d["split"]) == {"train", "test"}
        tg = set(d["group"][d["split"] == "test"])
        assert not tg & set(d["group"][d["split"] == "train"])
        tested += sorted(tg)
    assert sorted(tested) == sorted(by_group)


def test_assign_splits_is_seeded_and_validates():
    groups = [f"g{i}" for i in range(20)]
    a = assign_splits(groups, seed=1)
    assert a == assign_splits(list(reversed(groups)), seed=1)
    assert a != assign_splits(groups, seed=2)
    with pytest.raises(ExportError, match="--fold"):
        assign_splits(groups, folds=5, fold=5)
    with pytest.raises(ExportError, match="cannot make 30 folds"):
        assign_splits(groups, folds=30)


def test_cli_split_option_and_mean_rounds(store, tmp_path, capsys):
    path, truth = store
    out = tmp_path / "held.h5"
    assert main(["export", str(path), "--out", str(out), "--split", "external", "--points", "64", "--round", "1"]) == 0
    assert "wrote 24 samples" in capsys.readouterr().out
    d = _read(out)
    assert set(d["split"]) == {"external"}
    # the first group was labelled twice (round 2 shifted 1 cm in x): the mean is 5 mm off
    export_store(path, out, spec=CropSpec(n_points=64), mean_rounds=True)
    d = _read(out)
    g0 = d["group"] == "pig00"
    for i in np.flatnonzero(g0):
        plane = truth[(d["frame_id"][i], d["roi"][i])]
        np.testing.assert_allclose(d["p0"][i] + d["offset"][i] - plane.p0, [0.005, 0, 0], atol=1e-5)
    export_store(path, out, spec=CropSpec(n_points=64), round=2)
    assert len(_read(out)["p0"]) == 4


def test_errors_name_what_is_wrong(store, tmp_path, capsys):
    path, _ = store
    assert main(["export", str(path), "--out", str(tmp_path / "x.h5"), "--annotator", "nobody"]) == 2
    assert "no demonstrations by annotator 'nobody'" in capsys.readouterr().err
    # a crop far from any point is refused with the reason, the rest exported
    with LabelStore(path) as s:
        fid = s.frame_ids()[0]
        s.add_roi(fid, "far", center=(5.0, 5.0, 5.0))
        s.add_demonstration(fid, "far", (5.0, 5.0, 5.0), (0, 0, 1), annotator="other", round=1)
    with pytest.raises(ExportError, match="nothing to write"):
        export_store(path, tmp_path / "y.h5", annotator="other", spec=CropSpec(n_points=64))
    rep = export_store(path, tmp_path / "z.h5", spec=CropSpec(n_points=64), round=1)
    assert any("far" in r and "only 0 valid points" in r for r in rep.refused)
    assert rep.n_samples == 24


# ---------------------------------------------------------------- streaming (issue 27)


def test_streamed_export_writes_the_file_the_in_memory_path_writes(store, tmp_path):
    """export_store streams one frame at a time (with worker processes too); the file is the one
    build_trainset writes from collect_sources, which holds every frame: byte for byte, on this
    machine, in this process (no float is compared across machines)."""
    from annotator.model.export import build_trainset, collect_sources
    from annotator.store.selection import select_labels

    path, _ = store
    spec = CropSpec(n_points=128)
    for kw in ({"round": 1}, {"labels": "references", "round": None, "seed": 5}):
        with LabelStore(path, readonly=True) as s:
            sel = None if kw.get("labels") == "references" else select_labels(s, round=1)
            src = collect_sources(s, kw.get("labels", "demonstrations"), None, kw.get("round"), seed=kw.get("seed", 0),
                                  selection=sel)
        built, _ = build_trainset(src, spec, seed=kw.get("seed", 0))
        built.attrs["label_counts"] = json.dumps(sel.counts(zip(built.samples["frame_id"], built.samples["roi"]))
                                                 if sel else [{"annotator": "", "round": 0, "kind": "reference",
                                                               "samples": len(built)}])
        what = "references" if sel is None else "demonstrations annotator=None round=1 mean=False include_models=False"
        built.write(tmp_path / "memory.h5", label_source=f"{path.name}: {what}")
        export_store(path, tmp_path / "stream.h5", spec=spec, **kw)
        assert (tmp_path / "stream.h5").read_bytes() == (tmp_path / "memory.h5").read_bytes()
    export_store(path, tmp_path / "two.h5", spec=spec, workers=2, **kw)
    assert (tmp_path / "two.h5").read_bytes() == (tmp_path / "stream.h5").read_bytes()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["memory.h5", "stream.h5", "two.h5"]  # no spool left


def _peak_bytes(fn) -> int:
    import tracemalloc

    tracemalloc.start()
    try:
        fn()
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_export_memory_does_not_grow_with_the_frames(store, tmp_path):
    """Peak traced memory of an export of 12 frames is that of 4 frames (one frame's cloud is
    ~2.6 MB here: holding them all, as the export did before, adds ~21 MB)."""
    path, _ = store
    small = tmp_path / "small.h5"
    make_store(small, n_groups=2)
    spec = CropSpec(n_points=64)
    peak4 = _peak_bytes(lambda: export_store(small, tmp_path / "a.h5", spec=spec, round=1))
    peak12 = _peak_bytes(lambda: export_store(path, tmp_path / "b.h5", spec=spec, round=1))
    assert peak12 < 1.15 * peak4 + 2e6, (peak4, peak12)
