"""The store's CLI (import, import-planes, label, info, merge, export-labels) through
annotator.cli.main, on the shared reference data and on real files made here."""

from __future__ import annotations

import csv
import json
import shutil
import time
from pathlib import Path

import numpy as np

from annotator.cli import main
from annotator.clouds import Frame, read_paper_dir, write_paper_sample
from annotator.geometry import compare_planes, summarize_errors, tool_pose
from annotator.store import LabelStore


def run(args: list[str], capsys) -> tuple[int, str, str]:
    code = main([str(a) for a in args])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_real_ears_round_trip_is_lossless(shared_data: Path, tmp_path: Path, capsys) -> None:
    src = shared_data / "real_ears"
    store = tmp_path / "ears.h5"
    code, out, _ = run(["import", src, "--store", store, "--annotator", "expert"], capsys)
    assert code == 0, out
    n = len(list(src.glob("*.ply")))
    assert f"{n} frames, {n} demonstrations" in out
    code, out, _ = run(["export-labels", store, "--format", "paper", "--out", tmp_path / "rt"], capsys)
    assert code == 0 and f"wrote {n} samples" in out
    a, b = read_paper_dir(src), read_paper_dir(tmp_path / "rt")
    assert [x.name for x in a] == [y.name for y in b] and len(a) == n
    for x, y in zip(a, b):
        assert x.frame.points.dtype == y.frame.points.dtype == np.float32
        assert np.array_equal(x.frame.points.view(np.uint32), y.frame.points.view(np.uint32)), x.name
        assert len(x.planes) == len(y.planes) == 1
        assert np.abs(x.planes[0].as_array() - y.planes[0].as_array()).max() <= 4e-16, x.name
    # the JSON files themselves: P0 written exactly as read
    src_doc = json.loads((src / "ear_000.json").read_text())
    rt_doc = json.loads((tmp_path / "rt" / "ear_000.json").read_text())
    assert src_doc[0]["pos"] == rt_doc[0]["pos"]
    # importing again changes nothing (same clouds are skipped)
    code, out, _ = run(["import", src, "--store", store, "--annotator", "expert"], capsys)
    assert code == 0 and f"skipped {n} frames" in out
    with LabelStore(store, readonly=True) as s:
        assert len(s.frame_ids()) == n and len(s.demonstrations(latest=False)) == n


def test_import_is_all_or_nothing_per_file_with_reasons(tmp_path: Path, capsys) -> None:
    d = tmp_path / "paper"
    rng = np.random.default_rng(0)
    good = Frame(points=rng.normal(size=(50, 3)).astype(np.float32))
    write_paper_sample(d, "good", good, np.array([[0, 0, 0.1, 0, 0, 1], [0, 0, 0.2, 0, 1, 0]]))
    write_paper_sample(d, "badplane", good, np.array([[0, 0, 0, 0, 0, 1]]))
    doc = json.loads((d / "badplane.json").read_text())
    doc[0]["orn"] = {"x": 0, "y": 0, "z": 0, "w": 0}  # a zero normal
    (d / "badplane.json").write_text(json.dumps(doc))
    (d / "torn.ply").write_bytes((d / "good.ply").read_bytes()[:300])
    shutil.copy(d / "good.json", d / "torn.json")
    store = tmp_path / "S.h5"
    code, out, _ = run(["import", d, "--store", store], capsys)  # planes present: --annotator required
    assert code == 1 and "--annotator" in out and "refused 3 files" in out
    code, out, _ = run(["import", d, "--store", store, "--annotator", "ann", "--split", "train", "--group", "pig1"], capsys)
    assert code == 1
    assert "imported 1 files: 1 frames, 2 demonstrations" in out
    assert "badplane.json" in out and "nz" in out and "torn.ply" in out
    code, _, err = run(["import", tmp_path / "missing.pcd", "--store", store], capsys)
    assert code == 1
    with LabelStore(store, readonly=True) as s:
        assert s.frame_ids() == ["good"]
        info = s.frame_info("good")
        assert (info.split, info.group, info.n_points) == ("train", "pig1", 50)
        assert [r.roi_id for r in s.rois("good")] == ["roi0", "roi1"]
        assert [d.plane.p0[2] for d in s.demonstrations(annotator="ann")] == [0.1, 0.2]
        assert np.array_equal(s.load_frame("good").points, good.points)


def test_import_of_a_paper_dir_keeps_read_paper_dir_order(tmp_path: Path, capsys) -> None:
    d = tmp_path / "paper"
    frame = Frame(points=np.random.default_rng(1).normal(size=(20, 3)).astype(np.float32))
    for name in ("a.b", "a", "a-b"):  # file-name order a-b, a.b, a; sample-name order a, a-b, a.b
        write_paper_sample(d, name, frame, np.array([[0, 0, 0.1, 0, 0, 1]]))
    code, out, _ = run(["import", d, "--store", tmp_path / "S.h5", "--annotator", "ann"], capsys)
    assert code == 0, out
    with LabelStore(tmp_path / "S.h5", readonly=True) as s:
        assert s.frame_ids() == [lf.name for lf in read_paper_dir(d)] == ["a", "a-b", "a.b"]


def test_import_planes_pairs_demonstrated_and_predicted_rows(shared_data: Path, tmp_path: Path, capsys) -> None:
    pp = shared_data / "paper_predictions"
    store = tmp_path / "S.h5"
    code, out, _ = run(["import-planes", pp / "head_test_demonstrated.npy", "--store", store, "--annotator", "paper", "--split", "test"], capsys)
    assert code == 0, out
    code, out, _ = run(["import-planes", pp / "head_test_predicted.npy", "--store", store, "--model-id", "pointnet"], capsys)
    assert code == 0, out
    demo = np.load(pp / "head_test_demonstrated.npy")
    with LabelStore(store, readonly=True) as s:
        assert s.frame_ids()[:2] == ["head_test/0000", "head_test/0001"] and len(s.frame_ids()) == len(demo)
        assert s.frame_info("head_test/0007").split == "test" and not s.frame_info("head_test/0007").has_cloud
        demos = {d.frame_id: d for d in s.demonstrations(annotator="paper", round=1)}
        preds = {p.frame_id: p for p in s.predictions("pointnet")}
    assert set(demos) == set(preds)
    keys = sorted(demos)
    a = np.stack([np.concatenate([demos[k].p0, demos[k].nz]) for k in keys])
    b = np.stack([np.concatenate([preds[k].p0, preds[k].nz]) for k in keys])
    assert np.array_equal(a[:, :3], demo[:, :3])
    summ = summarize_errors(*compare_planes(a, b))
    assert (summ.position_text(), summ.angle_text()) == ("0.012 (0.006)", "3.241 (1.775)")  # the paper's Table 5


def test_import_planes_refuses_bad_rows_and_takes_csv(tmp_path: Path, capsys) -> None:
    rows = np.array([[0, 0, 0.1, 0, 0, 1], [0, 0, 0.2, 0, 0, 0]])
    np.save(tmp_path / "x_demonstrated.npy", rows)
    store = tmp_path / "S.h5"
    code, out, _ = run(["import-planes", tmp_path / "x_demonstrated.npy", "--store", store, "--annotator", "a"], capsys)
    assert code == 1 and "row 1" in out and "nz" in out
    assert not store.exists()  # a refused import leaves no (empty) store behind
    (tmp_path / "planes.csv").write_text("p0x,p0y,p0z,nzx,nzy,nzz\n0,0,0.1,0,0,1\n0.5,0,0.2,1,0,0\n")
    code, out, _ = run(["import-planes", tmp_path / "planes.csv", "--store", store, "--annotator", "a", "--round", "2", "--key", "set1"], capsys)
    assert code == 0, out
    code, _, err = run(["import-planes", tmp_path / "planes.csv", "--store", store], capsys)
    assert code == 2 and "--annotator" in err
    with LabelStore(store, readonly=True) as s:
        assert s.frame_ids() == ["set1/0000", "set1/0001"]
        assert s.demonstrations(round=2)[1].p0.tolist() == [0.5, 0, 0.2]


def test_import_planes_csv_first_row_is_data_unless_it_is_a_header(tmp_path: Path, capsys) -> None:
    """A first row in upper-case exponent notation (or with a NaN) is data, never dropped as a
    header: dropping it would shift every frame id KEY/iiii against its paired file."""
    store = tmp_path / "S.h5"
    (tmp_path / "up.csv").write_text("0,0,1E-1,0,0,1\n0.5,0,2E-1,1,0,0\n")
    code, out, _ = run(["import-planes", tmp_path / "up.csv", "--store", store, "--annotator", "a"], capsys)
    assert code == 0, out
    with LabelStore(store, readonly=True) as s:
        assert s.frame_ids() == ["up/0000", "up/0001"]
        assert [d.p0[2] for d in s.demonstrations()] == [0.1, 0.2]
    (tmp_path / "nan.csv").write_text("nan,0,0.1,0,0,1\n0.5,0,0.2,1,0,0\n")
    code, out, _ = run(["import-planes", tmp_path / "nan.csv", "--store", store, "--annotator", "a"], capsys)
    assert code == 1 and "row 0" in out and "p0" in out


def test_label_info_and_export_with_tool_pose(tmp_path: Path, capsys) -> None:
    store = tmp_path / "S.h5"
    with LabelStore(store) as s:
        s.add_cloudless_frame("f1", split="val")
        s.add_roi("f1", "ear")
    code, out, _ = run(["label", store, "--frame", "f1", "--roi", "ear", "--p0", "0.1", "0.2", "0.3", "--nz", "0", "0", "2",
                        "--annotator", "bob", "--round", "2", "--comment", "fix"], capsys)
    assert code == 0 and "labelled f1/ear by bob round 2" in out
    code, _, err = run(["label", store, "--frame", "f1", "--roi", "ear", "--p0", "0", "0", "0", "--nz", "0", "0", "0",
                        "--annotator", "bob"], capsys)
    assert code == 2 and "annotator: error:" in err and "nz" in err
    code, _, err = run(["label", store, "--frame", "f2", "--roi", "ear", "--p0", "0", "0", "0", "--nz", "0", "0", "1",
                        "--annotator", "bob"], capsys)
    assert code == 2 and "f2" in err
    code, out, _ = run(["label", store, "--frame", "f1", "--roi", "new", "--p0", "0", "0", "1", "--nz", "0", "1", "0",
                        "--annotator", "bob", "--create-roi"], capsys)
    assert code == 0
    code, out, _ = run(["info", store], capsys)
    assert code == 0 and "frames: 1" in out and "ROIs: 2" in out and "bob round 2: 1 labelled" in out
    code, out, _ = run(["info", store, "--json"], capsys)
    summ = json.loads(out)
    assert summ["labels"]["bob round 1"]["labelled"] == 1 and summ["splits"] == {"val": 1}
    code, out, _ = run(["export-labels", store, "--format", "json", "--round", "2"], capsys)
    rows = json.loads(out)
    assert len(rows) == 1 and rows[0]["comment"] == "fix" and rows[0]["nz"] == [0, 0, 1]
    pos, quat = tool_pose((0.1, 0.2, 0.3), (0, 0, 1), (0, -1, 0))
    assert rows[0]["position"] == pos.tolist() and rows[0]["quaternion_wxyz"] == quat.tolist()
    code, out, _ = run(["export-labels", store, "--format", "csv", "--rob", "1", "0", "0", "--out", tmp_path / "l.csv"], capsys)
    recs = list(csv.DictReader((tmp_path / "l.csv").open()))
    assert len(recs) == 2
    assert not list(tmp_path.glob(".l.csv.*"))  # written through a temporary file, none left behind
    r2 = next(r for r in recs if r["round"] == "2")
    _, quat_x = tool_pose((0.1, 0.2, 0.3), (0, 0, 1), (1, 0, 0))
    assert [float(r2[k]) for k in ("qw", "qx", "qy", "qz")] == quat_x.tolist()
    assert float(r2["p0_x"]) == 0.1
    code, _, err = run(["info", tmp_path / "none.h5"], capsys)
    assert code == 2 and "no such store" in err


def copy_store(src: Path, dst: Path) -> None:
    with LabelStore(src) as s:
        s.checkpoint()
    shutil.copy(src, dst)
    frames = src.with_suffix(".frames")
    if frames.exists():
        shutil.copytree(frames, dst.with_suffix(".frames"))


def test_merge_keeps_every_version_and_reports_conflicts(tmp_path: Path, capsys) -> None:
    base = tmp_path / "base.h5"
    with LabelStore(base) as s:
        s.add_frame(Frame(points=np.random.default_rng(1).normal(size=(20, 3)).astype(np.float32)), "cloud")
        for f in ("cloud", "f2"):
            if f == "f2":
                s.add_cloudless_frame(f)
            s.add_roi(f, "r")
        s.add_demonstration("cloud", "r", (0, 0, 0), (0, 0, 1), "ann", 1)
    a, b = tmp_path / "a.h5", tmp_path / "b.h5"
    copy_store(base, a)
    copy_store(base, b)
    with LabelStore(a) as s:
        s.add_demonstration("cloud", "r", (0, 0, 0.1), (0, 0, 1), "ann", 1, comment="A's edit")  # independent edits
        s.add_demonstration("f2", "r", (0, 0, 0), (0, 1, 0), "ann", 1)
        s.add_demonstration("f2", "r", (0, 0, 0), (0, 1, 0), "ann", 2)
    with LabelStore(b) as s:
        s.add_demonstration("cloud", "r", (0, 0, 0.2), (0, 0, 1), "ann", 1, comment="B's edit")
        s.add_demonstration("f2", "r", (0, 0, 0), (0, 1, 0), "ann", 2)  # same content: no conflict
        s.add_demonstration("f2", "r", (0, 0, 0), (1, 0, 0), "bob", 1)
    code, out, _ = run(["merge", a, b, "--out", tmp_path / "c.h5", "--report", tmp_path / "rep.json"], capsys)
    assert code == 0, out
    rep = json.loads((tmp_path / "rep.json").read_text())
    conflicts = [c for c in rep["conflicts"]]
    assert [(c["kind"], c["key"]) for c in conflicts] == [("demonstration", ["cloud", "r", "ann", 1])]
    assert "1 conflicts" in out and "demonstration cloud/r/ann/1" in out
    assert rep["duplicate_versions"] == 1  # the base version, present in both
    code, out2, _ = run(["merge", b, a, "--out", tmp_path / "d.h5"], capsys)
    with LabelStore(tmp_path / "c.h5", readonly=True) as c, LabelStore(tmp_path / "d.h5", readonly=True) as d:
        hist = c.history("cloud", "r", "ann", 1)
        assert [h.comment for h in hist] == ["", "A's edit", "B's edit"]  # both kept, newest latest
        assert c.latest("cloud", "r", "ann", 1).comment == "B's edit"
        for x, y in ((c, d), (d, c)):  # deterministic whatever the order
            assert [v.uid for v in x.demonstrations(latest=False)] == [v.uid for v in y.demonstrations(latest=False)]
        # 1 base + 3 from A + 3 from B (the two same-content f2 round-2 versions are both kept)
        assert len(c.demonstrations(latest=False)) == 7 and len(c.demonstrations()) == 4
        assert np.array_equal(c.load_frame("cloud").points, LabelStore(base, readonly=True).load_frame("cloud").points)
    code, _, err = run(["merge", a, b, "--out", tmp_path / "c.h5"], capsys)
    assert code == 2 and "already exists" in err
    other = tmp_path / "other.h5"
    with LabelStore(other) as s:
        s.add_frame(Frame(points=np.zeros((5, 3), np.float32)), "cloud")
    code, _, err = run(["merge", a, other, "--out", tmp_path / "e.h5"], capsys)
    assert code == 2 and "different cloud" in err and not (tmp_path / "e.h5").exists()


def test_merge_in_small_journal_batches_writes_the_same_store(tmp_path: Path, monkeypatch) -> None:
    """The merged store is committed MERGE_BATCH records at a time (not one journal line of
    everything); the label state and the frame files come out the same at any batch size."""
    from annotator.store import PredictionIn
    from annotator.store import merge as merge_mod
    from annotator.store.layout import StorePaths, checkpoint_bytes

    rng = np.random.default_rng(3)
    a, b = tmp_path / "a.h5", tmp_path / "b.h5"
    for k, path in enumerate((a, b)):
        with LabelStore(path) as s:
            for i in range(3):
                fid = f"f{k}{i}"
                s.add_frame(Frame(points=rng.normal(size=(40, 3)).astype(np.float32)), fid, group=f"g{k}")
                for r in ("left", "right"):
                    s.add_roi(fid, r, (0.0, 0.1 * i, 0.5))
                    s.add_demonstration(fid, r, (0, 0, 0.5), (0, 0.6, 0.8), "ann", 1)
                    s.add_demonstration(fid, r, (0, 0, 0.4), (0, 0.8, 0.6), "ann", 1, comment="moved")
                s.add_predictions("m", [PredictionIn(fid, "left", (0, 0, 0.5), (0, 0, 1), 2.0)])
            s.add_roi("f00" if k == 0 else "f10", "gone")
            s.delete_roi("f00" if k == 0 else "f10", "gone")

    def merged(batch: int) -> tuple[bytes, dict]:
        monkeypatch.setattr(merge_mod, "MERGE_BATCH", batch)
        (tmp_path / str(batch)).mkdir()
        out = tmp_path / str(batch) / "m.h5"  # the same name: the label file records its frames folder's
        rep = merge_mod.merge_stores([a, b], out)
        with LabelStore(out, readonly=True) as s:
            state = checkpoint_bytes(StorePaths(out), s._state, "g", 0, "n")
        files = {f.name: f.read_bytes() for f in StorePaths(out).frames.iterdir()}
        return state, {"report": str(rep).replace(str(out), "OUT"), **files}

    one = merged(10**6)
    assert merged(2) == one
    assert merged(7) == one
    with LabelStore(tmp_path / "2" / "m.h5", readonly=True) as s:
        assert len(s.frame_ids()) == 6 and len(s.demonstrations(latest=False)) == 24 and len(s.predictions("m")) == 6


def test_import_real_kinect_frames_compactly(shared_data: Path, tmp_path: Path, capsys) -> None:
    from annotator.clouds import read_cloud

    kf = shared_data / "kinect_frames"
    intr = tmp_path / "tum.json"
    intr.write_text(json.dumps({"fx": 525.0, "fy": 525.0, "cx": 319.5, "cy": 239.5, "depth_scale": 5000.0}))
    store = tmp_path / "K.h5"
    code, out, _ = run(["import", kf / "office1.pcd", kf / "tum_depth.png", kf / "tum_color.png", "--store", store,
                        "--intrinsics", intr], capsys)
    assert code == 1 and "imported 2 files: 2 frames" in out and "tum_color.png" in out and "16-bit" in out
    with LabelStore(store, readonly=True) as s:
        assert s.frame_ids() == ["office1", "tum_depth"]
        assert s._state.frames["tum_depth"]["encoding"] == "depth_u16"  # a depth image stores as one
        assert s._state.frames["office1"]["encoding"] == "xyz"
        png = read_cloud(kf / "tum_depth.png", intrinsics=intr, color=kf / "tum_color.png")
        for fid, ref in (("office1", read_cloud(kf / "office1.pcd")), ("tum_depth", png)):
            back = s.load_frame(fid)
            fa, fb = np.isfinite(ref.points), np.isfinite(back.points)
            assert np.array_equal(fa, fb) and np.array_equal(ref.points[fa], back.points[fb])
            assert np.array_equal(ref.colors, back.colors) and back.shape == (480, 640)
    sizes = {p.name.split("-")[0]: p.stat().st_size for p in (tmp_path / "K.frames").iterdir()}
    assert sizes["tum_depth"] < 480 * 640 * 12 / 4  # depth + colour: under a quarter of raw float32 xyz


def test_import_a_bag_all_frames_at_once(tmp_path: Path, capsys) -> None:
    from annotator.clouds import write_bag

    rng = np.random.default_rng(5)
    frames = [Frame(points=rng.normal(size=(30, 3)).astype(np.float32)) for _ in range(3)]
    bag = write_bag(tmp_path / "run1.bag", frames, topic="/kinect/points")
    store = tmp_path / "S.h5"
    code, out, _ = run(["import", bag, "--store", store, "--group", "pig3"], capsys)
    assert code == 0 and "3 frames" in out, out
    with LabelStore(store, readonly=True) as s:
        assert s.frame_ids() == [f"run1/kinect/points/{i}" for i in range(3)]
        for fid, f in zip(s.frame_ids(), frames):
            assert np.array_equal(s.load_frame(fid).points, f.points) and s.frame_info(fid).group == "pig3"
    code, out, _ = run(["export-labels", store, "--format", "json"], capsys)
    assert code == 0 and json.loads(out) == []


def test_a_damaged_label_file_names_the_recovery_and_recover_restores_it(tmp_path: Path, capsys) -> None:
    store = tmp_path / "S.h5"
    with LabelStore(store) as s:
        fid = s.add_frame(Frame(np.zeros((4, 3), np.float32) + [0.0, 0.0, 1.0]))
        s.add_roi(fid, "ear", center=(0.0, 0.0, 1.0))
        s.add_demonstration(fid, "ear", (0.01, 0.0, 0.9), (0, 0, -1), annotator="alice", round=1)
        s.checkpoint()
        s.add_demonstration(fid, "ear", (0.02, 0.0, 0.9), (0, 0, -1), annotator="alice", round=1)
        s.checkpoint()  # the previous checkpoint is kept as S.h5.prev
    raw = bytearray(store.read_bytes())
    raw[len(raw) // 2] ^= 0x10  # one flipped bit in the label file
    store.write_bytes(bytes(raw))
    rc, out, err = run(["info", str(store)], capsys)
    assert rc != 0 and "annotator recover" in err and str(store) in err and "Traceback" not in err
    rc, out, err = run(["recover", str(store)], capsys)
    assert rc == 0, err
    with LabelStore(store, readonly=True) as s:
        (d,) = s.demonstrations(annotator="alice")
        np.testing.assert_array_equal(d.p0, [0.02, 0.0, 0.9])
    rc, out, err = run(["info", str(store)], capsys)
    assert rc == 0 and "problem:" not in out


def test_merge_follows_what_each_store_saw_not_its_clock(tmp_path: Path, monkeypatch) -> None:
    """Issue 24 item 5. B is a copy of A on a machine whose clock is an hour behind; B edits 10
    labels. Before: ordering by created_at demoted all 10 later edits to history, 0 conflicts.
    A label both edited after the copy is a conflict, whatever the clocks."""
    import types

    from annotator.store import label_store
    from annotator.store.merge import merge_stores

    a, b = tmp_path / "a.h5", tmp_path / "b.h5"
    with LabelStore(a) as s:
        for i in range(10):
            s.add_cloudless_frame(f"f{i}")
            s.add_roi(f"f{i}", "r")
            s.add_demonstration(f"f{i}", "r", (0, 0, 0), (0, 0, 1), "ann", 1, comment="A")
    copy_store(a, b)
    with LabelStore(a) as s:  # A edits label 0 after the copy too
        s.add_demonstration("f0", "r", (0, 0, 0.5), (0, 0, 1), "ann", 1, comment="A again")
    real = time.time
    monkeypatch.setattr(label_store, "time", types.SimpleNamespace(time=lambda: real() - 3600.0, sleep=time.sleep))
    with LabelStore(b) as s:
        for i in range(10):
            s.add_demonstration(f"f{i}", "r", (0, 0, 0.1), (0, 0, 1), "ann", 1, comment="B")
    monkeypatch.undo()
    for order, out in (((a, b), tmp_path / "ab.h5"), ((b, a), tmp_path / "ba.h5")):
        report = merge_stores(list(order), out)
        assert [c.key for c in report.conflicts if c.kind == "demonstration"] == [("f0", "r", "ann", 1)], report
        with LabelStore(out, readonly=True) as m:
            assert [m.latest(f"f{i}", "r", "ann", 1).comment for i in range(1, 10)] == ["B"] * 9
            assert [h.comment for h in m.history("f1", "r", "ann", 1)] == ["A", "B"]
            assert {h.comment for h in m.history("f0", "r", "ann", 1)} == {"A", "A again", "B"}


def test_info_into_a_closed_pipe_stops_quietly(tmp_path: Path) -> None:
    """``annotator info S.h5 | head``: the reader may leave before the command writes (``| true``
    leaves at once); the command stops quietly with 141 (128 + SIGPIPE), no traceback."""
    import subprocess
    import sys

    shutil.copytree(Path(__file__).resolve().parent.parent / "datasets" / "sample", tmp_path / "sample")
    store = tmp_path / "sample" / "sample.h5"
    out = subprocess.run(f"{sys.executable} -m annotator info {store} | true; exit ${{PIPESTATUS[0]}}", shell=True,
                         executable="/bin/bash", capture_output=True, text=True, timeout=120)
    assert "Traceback" not in out.stderr and "BrokenPipe" not in out.stderr, out.stderr
    assert out.returncode in (0, 141), out  # 0 where the pipe still took it all
