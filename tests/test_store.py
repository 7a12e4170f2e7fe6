"""The label store's API: frames, ROIs, demonstrations (history, latest, deleted), predictions,
references, validation, schema versions, refresh across instances."""

from __future__ import annotations

import math
import os
from pathlib import Path

import h5py
import numpy as np
import pytest

from annotator.clouds import KINECT_V2, Frame, depth_to_points
from annotator.errors import SchemaError, StoreDamagedError, StoreError
from annotator.geometry import CuttingPlane
from annotator.store import SCHEMA_VERSION, LabelStore, PredictionIn, recover_store


def organized_frame(seed: int = 0, h: int = 424, w: int = 512, colors: bool = True, mm: bool = False) -> Frame:
    rng = np.random.default_rng(seed)
    if mm:
        z = rng.integers(500, 1500, (h, w)).astype(np.float32) / np.float32(1000)
    else:
        z = (0.8 + 0.3 * rng.random((h, w))).astype(np.float32)
    z[rng.random((h, w)) < 0.1] = np.nan
    pts = depth_to_points(z, KINECT_V2)
    cols = rng.integers(0, 256, (h * w, 3), dtype=np.uint8) if colors else None
    return Frame(points=pts, colors=cols, shape=(h, w), intrinsics=KINECT_V2, source=f"seed{seed}", camera_id="kinect",
                 capture_time=1234.5, metadata={"scene": "test"}, extrinsics=np.eye(4))


def same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    fa, fb = np.isfinite(a), np.isfinite(b)
    return bool(np.array_equal(fa, fb) and np.array_equal(a.view(np.uint32)[fa], b.view(np.uint32)[fb]))


@pytest.fixture
def store_path(tmp_path: Path) -> Path:
    return tmp_path / "S.h5"


def small_store(path: Path) -> str:
    with LabelStore(path) as s:
        fid = s.add_cloudless_frame("head_test/0001", source="x.npy", split="test")
        s.add_roi(fid, "roi0", (0.0, 0.0, 0.0))
        s.add_roi(fid, "roi1", (0.1, 0.0, 0.0))
    return fid


@pytest.mark.parametrize("mm, encoding", [(True, "depth_u16"), (False, "depth_f32")])
def test_organized_frame_round_trip_is_bit_exact_and_compact(store_path: Path, mm: bool, encoding: str) -> None:
    frame = organized_frame(1, mm=mm)
    with LabelStore(store_path) as s:
        fid = s.add_frame(frame, group="pig7", split="train")
        assert fid == "f000001"
        assert s._state.frames[fid]["encoding"] == encoding
    with LabelStore(store_path, readonly=True) as s:
        info = s.frame_info(fid)
        assert (info.has_cloud, info.n_points, info.n_valid, info.shape) == (True, frame.n_points, frame.n_valid, (424, 512))
        assert (info.group, info.split, info.camera_id, info.metadata) == ("pig7", "train", "kinect", {"scene": "test"})
        back = s.load_frame(fid)
    assert same_bits(back.points, frame.points)
    assert np.array_equal(back.colors, frame.colors)
    assert back.intrinsics == KINECT_V2 and back.shape == frame.shape and back.capture_time == 1234.5
    assert np.array_equal(back.extrinsics, np.eye(4))
    cloud_files = list((store_path.parent / "S.frames").iterdir())
    assert len(cloud_files) == 1
    # x and y are not stored: the cloud file is much smaller than raw xyz (12 bytes/point).
    assert cloud_files[0].stat().st_size < frame.n_points * 12 / 2


def test_frame_not_matching_its_intrinsics_is_stored_as_xyz(store_path: Path) -> None:
    frame = organized_frame(2, h=40, w=50, colors=False)
    pts = frame.points.copy()
    pts[5, 0] = np.nextafter(pts[5, 0], np.float32(10))  # one x off by one ulp
    odd = Frame(points=pts, shape=(40, 50), intrinsics=KINECT_V2)
    unorganized = Frame(points=np.random.default_rng(0).normal(size=(100, 3)).astype(np.float32))
    with LabelStore(store_path) as s:
        a = s.add_frame(odd, "odd")
        b = s.add_frame(unorganized)
        assert s._state.frames[a]["encoding"] == "xyz" and s._state.frames[b]["encoding"] == "xyz"
        assert same_bits(s.load_frame(a).points, pts)
        assert same_bits(s.load_frame(b).points, unorganized.points)
        assert s.load_frame(b).shape is None
        assert s.frame_ids() == ["odd", "f000002"]


def test_latest_history_and_deleted(store_path: Path) -> None:
    fid = small_store(store_path)
    with LabelStore(store_path) as s:
        v1 = s.add_demonstration(fid, "roi0", (0, 0, 0.1), (0, 0, 1), "ann", 1, comment="first")
        v2 = s.add_demonstration(fid, "roi0", (0, 0, 0.2), (0, 0, 2), "ann", 1, status="unsure")
        other = s.add_demonstration(fid, "roi0", (0, 0, 0.3), (0, 1, 0), "ann", 2)
        s.add_demonstration(fid, "roi1", (0, 0, 0.4), (1, 0, 0), "bob", 1, status="skip")
        assert np.allclose(v2.nz, (0, 0, 1)) and v2.plane == CuttingPlane((0, 0, 0.2), (0, 0, 1))
        assert len({v1.uid, v2.uid, other.uid}) == 3
        latest = s.demonstrations(annotator="ann", round=1)
        assert [d.uid for d in latest] == [v2.uid]
        assert [d.uid for d in s.history(fid, "roi0", "ann", 1)] == [v1.uid, v2.uid]
        assert len(s.demonstrations()) == 3
        assert len(s.demonstrations(latest=False)) == 4
        assert s.annotators() == ["ann", "bob"] and s.rounds("ann") == [1, 2]
        # delete hides the label but keeps history; undo = re-add an older version
        gone = s.add_demonstration(fid, "roi0", None, None, "ann", 1, status="deleted")
        assert gone.plane is None
        assert s.demonstrations(annotator="ann", round=1) == []
        assert [d.status for d in s.demonstrations(annotator="ann", round=1, include_deleted=True)] == ["deleted"]
        old = s.history(fid, "roi0", "ann", 1)[1]
        s.add_demonstration(fid, "roi0", old.p0, old.nz, "ann", 1, status=old.status)
    with LabelStore(store_path, readonly=True) as s:  # after the checkpoint on close
        h = s.history(fid, "roi0", "ann", 1)
        assert [d.status for d in h] == ["ok", "unsure", "deleted", "unsure"]
        assert h[0].comment == "first" and h[0] == v1 and np.array_equal(h[0].p0, v1.p0)
        assert s.demonstrations(annotator="ann", round=1)[0].plane == CuttingPlane((0, 0, 0.2), (0, 0, 1))
        assert s.demonstrations(annotator="bob")[0].status == "skip"


BAD = [
    (dict(p0=(np.nan, 0, 0)), "p0"),
    (dict(p0=(np.inf, 0, 0)), "p0"),
    (dict(nz=(0, 0, 0)), "nz"),
    (dict(nz=(0, 0)), "nz"),
    (dict(frame_id="nope"), "frame_id"),
    (dict(roi_id="nope"), "roi_id"),
    (dict(round=0), "round"),
    (dict(round=1.5), "round"),
    (dict(annotator=""), "annotator"),
    (dict(annotator="  "), "annotator"),
    (dict(status="done"), "status"),
    (dict(p0=None, nz=None), "p0"),
]


@pytest.mark.parametrize("override, field", BAD)
def test_bad_demonstration_is_refused_and_nothing_written(store_path: Path, override: dict, field: str) -> None:
    fid = small_store(store_path)
    args = dict(frame_id=fid, roi_id="roi0", p0=(0, 0, 0.1), nz=(0, 0, 1), annotator="ann", round=1, status="ok")
    args.update(override)
    with LabelStore(store_path) as s:
        before = store_path.with_name("S.h5.journal").stat().st_size
        with pytest.raises(StoreError, match=field):
            s.add_demonstration(**args)
        assert s.demonstrations(latest=False) == []
        assert store_path.with_name("S.h5.journal").stat().st_size == before


def test_bad_frames_rois_predictions(store_path: Path) -> None:
    fid = small_store(store_path)
    with LabelStore(store_path) as s:
        with pytest.raises(StoreError, match="already"):
            s.add_cloudless_frame(fid)
        with pytest.raises(StoreError, match="frame_id"):
            s.add_cloudless_frame("")
        with pytest.raises(StoreError, match="center"):
            s.add_roi(fid, "r", (0, np.nan, 0))
        with pytest.raises(StoreError, match="no cloud"):
            s.load_frame(fid)
        with pytest.raises(StoreError, match="frame"):
            s.add_frame(np.zeros((3, 3)))  # type: ignore[arg-type]
        rows = [PredictionIn(fid, "roi0", (0, 0, 0), (0, 0, 1), 5.0), PredictionIn(fid, "zzz", (0, 0, 0), (0, 0, 1))]
        with pytest.raises(StoreError, match="row 1.*zzz"):
            s.add_predictions("m", rows)
        with pytest.raises(StoreError, match="row 0.*nz"):
            s.add_predictions("m", [PredictionIn(fid, "roi0", (0, 0, 0), (0, 0, 0))])
        assert s.predictions("m") == [] and s.model_ids() == []
        with pytest.raises(StoreError, match="model_id"):
            s.add_predictions("", [])


def test_predictions_and_references(store_path: Path) -> None:
    fid = small_store(store_path)
    with LabelStore(store_path) as s:
        s.add_reference(fid, "roi0", CuttingPlane((0, 0, 0.5), (0, 0, 1)))
        s.add_predictions("m1", [PredictionIn(fid, "roi0", (0, 0, 0.1), (0, 0, 1), 12.5, (0, 0, 0.4)),
                                 PredictionIn(fid, "roi1", (0, 0, 0.2), (0, 1, 0))])
        s.add_predictions("m1", [PredictionIn(fid, "roi1", (0, 0, 0.3), (0, 1, 0), 1.0)])  # replaces roi1
        s.add_predictions("m2", [PredictionIn(fid, "roi0", (1, 0, 0), (1, 0, 0))])
    with LabelStore(store_path, readonly=True) as s:
        assert s.model_ids() == ["m1", "m2"]
        p = {x.roi_id: x for x in s.predictions("m1")}
        assert p["roi0"].inference_ms == 12.5 and np.array_equal(p["roi0"].crop_center, (0, 0, 0.4))
        assert p["roi1"].p0[2] == 0.3 and p["roi1"].inference_ms == 1.0
        assert math.isnan(s.predictions("m2")[0].inference_ms) and np.isnan(s.predictions("m2")[0].crop_center).all()
        assert [r.plane for r in s.references()] == [CuttingPlane((0, 0, 0.5), (0, 0, 1))]


def test_delete_roi_refused_while_labelled(store_path: Path) -> None:
    fid = small_store(store_path)
    with LabelStore(store_path) as s:
        s.add_demonstration(fid, "roi0", (0, 0, 0), (0, 0, 1), "ann", 1)
        with pytest.raises(StoreError, match="ann round 1"):
            s.delete_roi(fid, "roi0")
        s.delete_roi(fid, "roi1")
        assert [r.roi_id for r in s.rois(fid)] == ["roi0"]
        s.add_demonstration(fid, "roi0", None, None, "ann", 1, status="deleted")
        s.delete_roi(fid, "roi0")
        assert s.rois() == []
        assert len(s.history(fid, "roi0", "ann", 1)) == 2  # labels are never dropped


def test_refresh_sees_other_instance_writes_and_checkpoints(store_path: Path) -> None:
    fid = small_store(store_path)
    writer = LabelStore(store_path, checkpoint_every=3)
    reader = LabelStore(store_path, readonly=True)
    try:
        assert reader.refresh() is False
        for i in range(7):  # crosses two checkpoints
            writer.add_demonstration(fid, "roi0", (0, 0, i), (0, 0, 1), "ann", 1)
            assert reader.refresh() is True
            assert len(reader.history(fid, "roi0", "ann", 1)) == i + 1
        assert reader.refresh() is False
        with pytest.raises(StoreError, match="read-only"):
            reader.add_demonstration(fid, "roi0", (0, 0, 0), (0, 0, 1), "ann", 1)
    finally:
        writer.close()
        reader.close()


def test_batch_is_all_or_nothing(store_path: Path) -> None:
    fid = small_store(store_path)
    with LabelStore(store_path) as s:
        with pytest.raises(StoreError):
            with s.batch():
                s.add_frame(organized_frame(3, h=8, w=8), "cloud")
                s.add_demonstration(fid, "roi0", (0, 0, 0), (0, 0, 1), "ann", 1)
                s.add_demonstration(fid, "roi0", (0, 0, 0), (0, 0, 1), "ann", 0)  # bad round
        assert s.demonstrations(latest=False) == [] and not s.has_frame("cloud")
        assert list((store_path.parent / "S.frames").iterdir()) == []
        with s.batch():
            s.add_frame(organized_frame(3, h=8, w=8), "cloud")
            s.add_roi("cloud", "r")
            s.add_demonstration("cloud", "r", (0, 0, 0), (0, 0, 1), "ann", 1)
    with LabelStore(store_path, readonly=True) as s:
        assert len(s.demonstrations()) == 1 and s.has_frame("cloud")


def test_schema_versions(tmp_path: Path) -> None:
    newer = tmp_path / "newer.h5"
    with h5py.File(newer, "w") as f:
        f.attrs["schema_version"] = SCHEMA_VERSION + 1
    with pytest.raises(SchemaError, match=r"newer.*upgrade"):
        LabelStore(newer)
    odd = tmp_path / "odd.h5"
    with h5py.File(odd, "w") as f:
        f.attrs["schema_version"] = "banana"
    with pytest.raises(SchemaError, match="unknown schema version"):
        LabelStore(odd, readonly=True)
    plain = tmp_path / "plain.h5"
    with h5py.File(plain, "w") as f:
        f["x"] = np.arange(3)
    with pytest.raises(SchemaError, match="not an annotator label store"):
        LabelStore(plain)
    junk = tmp_path / "junk.h5"
    junk.write_bytes(b"not hdf5 at all")
    with pytest.raises(SchemaError, match="not a readable HDF5"):
        LabelStore(junk)
    assert junk.read_bytes() == b"not hdf5 at all"  # refused files are left alone


def test_schema_0_file_is_migrated_with_backup(tmp_path: Path) -> None:
    path = tmp_path / "old.h5"
    rows = np.array([[0.01, 0.02, 0.03, 0, 0, 1], [0.1, 0.2, 0.3, 0, 1, 0]], dtype=np.float64)
    with h5py.File(path, "w") as f:
        f.attrs["schema_version"] = 0
        f.attrs["annotator"] = "expert"
        f["frame_ids"] = np.array(["a", "b"], dtype=object)
        f["frame_ids"]
        f["labels"] = rows
    with LabelStore(path, readonly=True) as s:  # read-only: migrated in memory, file untouched
        ro = [d.plane.as_array() for d in s.demonstrations()]
        uids = [d.uid for d in s.demonstrations()]
    assert not path.with_name("old.h5.v0.bak").exists()
    with pytest.warns(RuntimeWarning, match="migrated from schema 0"):
        s = LabelStore(path)
    with s:
        ds = s.demonstrations(annotator="expert", round=1)
        assert [d.frame_id for d in ds] == ["a", "b"] and [d.uid for d in ds] == uids
        assert np.array_equal(np.stack(ro), rows)
        s.add_demonstration("a", "roi0", (0, 0, 0), (1, 0, 0), "second", 2)
    with h5py.File(path, "r") as f:
        assert f.attrs["schema_version"] == SCHEMA_VERSION
    with h5py.File(path.with_name("old.h5.v0.bak"), "r") as f:
        assert f.attrs["schema_version"] == 0
    with LabelStore(path, readonly=True) as s:
        assert len(s.demonstrations()) == 3


def test_foreign_journal_is_refused_not_replayed(store_path: Path) -> None:
    fid = small_store(store_path)
    with LabelStore(store_path) as s:
        s.add_demonstration(fid, "roi0", (0, 0, 0), (0, 0, 1), "ann", 1)
    other = store_path.with_name("T.h5")
    with LabelStore(other) as t:
        t.add_cloudless_frame("x")
        t.add_roi("x", "r")
        t.checkpoint()
        t.add_demonstration("x", "r", (0, 0, 0), (0, 0, 1), "ann", 1)
        t._journal_records = 0  # keep the journal: simulate a crash before the next checkpoint
    os.replace(other.with_name("T.h5.journal"), store_path.with_name("S.h5.journal"))
    with pytest.raises(StoreError, match="does not belong"):
        LabelStore(store_path, readonly=True)


def test_readonly_needs_an_existing_store_and_writes_nothing(tmp_path: Path) -> None:
    with pytest.raises(StoreError, match="no such store"):
        LabelStore(tmp_path / "none.h5", readonly=True)
    path = tmp_path / "S.h5"
    small_store(path)
    before = sorted(p.name for p in tmp_path.iterdir())
    path.with_name("S.h5.lock").unlink()
    with LabelStore(path, readonly=True) as s:
        s.refresh()
    assert sorted(p.name for p in tmp_path.iterdir()) == [n for n in before if n != "S.h5.lock"]


def test_torn_and_corrupt_journal_lines(store_path: Path) -> None:
    """A corrupt record is reported and never checkpointed away: readers warn and list it, writers
    refuse until ``recover_store`` (which keeps a copy of the journal and says what it skipped)."""
    fid = small_store(store_path)
    with LabelStore(store_path) as s:
        s.checkpoint()
        s.add_demonstration(fid, "roi0", (0, 0, 1), (0, 0, 1), "ann", 1, comment="a")
        s.add_demonstration(fid, "roi0", (0, 0, 2), (0, 0, 1), "ann", 1, comment="b")
        s._journal_records = 0  # leave the journal as a crash would
    journal = store_path.with_name("S.h5.journal")
    lines = journal.read_bytes().split(b"\n")
    # corrupt the first record's payload (CRC no longer matches; 3 bits, beyond repair) and add a torn last line
    bad = lines[1].replace(b'"comment":"a"', b'"comment":"X"')
    damaged = b"\n".join([lines[0], bad, lines[2], b""]) + lines[2][:40]
    journal.write_bytes(damaged)
    with pytest.warns(RuntimeWarning, match="corrupt journal line") as rec:
        ro = LabelStore(store_path, readonly=True)
    assert any("incomplete last record" in str(w.message) for w in rec)
    assert [d.comment for d in ro.history(fid, "roi0", "ann", 1)] == ["b"]
    assert len(ro.problems) == 2 and "damaged record at byte" in ro.problems[0]
    ro.close()
    with pytest.warns(RuntimeWarning), pytest.raises(StoreDamagedError, match=r"S\.h5\.journal: 1 damaged .*annotator recover"):
        LabelStore(store_path)
    assert journal.read_bytes() == damaged  # refused: nothing rewritten
    report = recover_store(store_path)
    assert len(report.skipped) == 2 and "could not be repaired" in report.skipped[0] and "incomplete" in report.skipped[1]
    kept = [k for k in report.kept if k.startswith("S.h5.journal.damaged-")]
    assert kept and store_path.with_name(kept[0]).read_bytes() == damaged
    with LabelStore(store_path) as s:
        assert not s.problems
        s.add_demonstration(fid, "roi0", (0, 0, 3), (0, 0, 1), "ann", 1, comment="c")
    with LabelStore(store_path, readonly=True) as again:
        assert [d.comment for d in again.history(fid, "roi0", "ann", 1)] == ["b", "c"]


def test_torn_tail_is_copied_before_a_writer_truncates_it(store_path: Path) -> None:
    fid = small_store(store_path)
    with LabelStore(store_path) as s:
        s.checkpoint()
        s.add_demonstration(fid, "roi0", (0, 0, 1), (0, 0, 1), "ann", 1, comment="a")
        s._journal_records = 0
    journal = store_path.with_name("S.h5.journal")
    good = journal.read_bytes()
    journal.write_bytes(good + b"0123abcd {\"k\":\"demo\",\"fr")  # a write cut short
    with pytest.warns(RuntimeWarning, match="incomplete last record"):
        s = LabelStore(store_path)
    with pytest.warns(RuntimeWarning, match=r"copy is kept as S\.h5\.journal\.torn-"):
        s.add_demonstration(fid, "roi0", (0, 0, 2), (0, 0, 1), "ann", 1, comment="b")
    s.close()
    torn = list(store_path.parent.glob("S.h5.journal.torn-*"))
    assert len(torn) == 1 and torn[0].read_bytes() == b"0123abcd {\"k\":\"demo\",\"fr"
    with LabelStore(store_path, readonly=True) as r:
        assert [d.comment for d in r.history(fid, "roi0", "ann", 1)] == ["a", "b"]


def test_a_record_that_lost_its_newline_is_kept(store_path: Path) -> None:
    fid = small_store(store_path)
    with LabelStore(store_path) as s:
        s.checkpoint()
        s.add_demonstration(fid, "roi0", (0, 0, 1), (0, 0, 1), "ann", 1, comment="a")
        s._journal_records = 0
    journal = store_path.with_name("S.h5.journal")
    journal.write_bytes(journal.read_bytes()[:-1])
    with pytest.warns(RuntimeWarning, match="incomplete last record"):
        ro = LabelStore(store_path, readonly=True)
    assert ro.history(fid, "roi0", "ann", 1) == [] and ro.problems
    ro.close()
    with pytest.warns(RuntimeWarning):
        with LabelStore(store_path) as s:
            s.add_demonstration(fid, "roi0", (0, 0, 2), (0, 0, 1), "ann", 1, comment="b")
    with LabelStore(store_path, readonly=True) as r:
        assert [d.comment for d in r.history(fid, "roi0", "ann", 1)] == ["a", "b"]


def test_crash_between_checkpoint_rename_and_new_journal(store_path: Path) -> None:
    """The label file already holds the journal's records, the old journal is still there."""
    from annotator.store.layout import new_gen, write_checkpoint

    fid = small_store(store_path)
    s = LabelStore(store_path)
    for i in range(3):
        s.add_demonstration(fid, "roi0", (0, 0, i), (0, 0, 1), "ann", 1, comment=str(i))
    write_checkpoint(s.paths, s._state, s._journal_gen, s._journal_end, new_gen())  # ... then "crash"
    s._closed = True
    s._lock.close()
    with LabelStore(store_path) as t:
        assert [d.comment for d in t.history(fid, "roi0", "ann", 1)] == ["0", "1", "2"]  # not replayed twice
        t.add_demonstration(fid, "roi0", (0, 0, 9), (0, 0, 1), "ann", 1, comment="9")  # onto the old journal
        t._journal_records = 0
    with LabelStore(store_path, readonly=True) as r:
        assert [d.comment for d in r.history(fid, "roi0", "ann", 1)] == ["0", "1", "2", "9"]
    with LabelStore(store_path) as w:
        w.checkpoint()
    with LabelStore(store_path, readonly=True) as r:
        assert [d.comment for d in r.history(fid, "roi0", "ann", 1)] == ["0", "1", "2", "9"]


def test_reader_loads_a_frame_another_instance_added(store_path: Path) -> None:
    small_store(store_path)
    reader = LabelStore(store_path, readonly=True)
    with LabelStore(store_path) as w:
        w.add_frame(organized_frame(4, h=16, w=16), "new")
    assert not reader.has_frame("new")
    reader.refresh()
    assert reader.frame_info("new").n_points == 256
    assert same_bits(reader.load_frame("new").points, organized_frame(4, h=16, w=16).points)
    reader.close()
    with pytest.raises(StoreError, match="closed"):
        reader.refresh()


def test_damaged_cloud_file_is_a_store_error_naming_it(store_path: Path) -> None:
    with LabelStore(store_path) as s:
        s.add_frame(organized_frame(5, h=8, w=8), "f")
        cloud = next(s.paths.frames.iterdir())
        good = cloud.read_bytes()
        with h5py.File(cloud, "r+") as f:  # an edit behind the store's back fails the checksum
            del f.attrs["encoding"]
        with pytest.raises(StoreDamagedError, match=rf"{cloud.name}: the frame cloud file is damaged \(checksum mismatch\).*re-import"):
            s.load_frame("f")
        cloud.write_bytes(good[512:])  # the same file without its checksum header (as written before checksums)
        assert np.array_equal(s.load_frame("f").points, organized_frame(5, h=8, w=8).points, equal_nan=True)
        with h5py.File(cloud, "r+") as f:
            del f.attrs["encoding"]
        with pytest.raises(StoreError, match=rf"{cloud.name}.*encoding"):
            s.load_frame("f")


from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

OPS = st.lists(
    st.one_of(
        st.tuples(st.just("add"), st.sampled_from(["roi0", "roi1"]), st.sampled_from(["ann", "bob"]), st.integers(1, 2),
                  st.sampled_from(["ok", "skip", "unsure", "deleted"]), st.floats(-1, 1, allow_nan=False)),
        st.tuples(st.just("checkpoint")),
        st.tuples(st.just("reopen")),
    ),
    max_size=25,
)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(ops=OPS)
def test_history_and_latest_match_a_simple_model(tmp_path_factory, ops) -> None:
    path = tmp_path_factory.mktemp("prop") / "S.h5"
    fid = small_store(path)
    model: dict[tuple, list[tuple[str, float]]] = {}
    s = LabelStore(path, checkpoint_every=7)
    try:
        for op in ops:
            if op[0] == "add":
                _, roi, who, rnd, status, x = op
                s.add_demonstration(fid, roi, (x, 0, 0), (0, x + 2, 1), who, rnd, status=status)
                model.setdefault((fid, roi, who, rnd), []).append((status, x))
            elif op[0] == "checkpoint":
                s.checkpoint()
            else:
                s.close()
                s = LabelStore(path, checkpoint_every=7)
        for key, versions in model.items():
            assert [(d.status, d.p0[0]) for d in s.history(*key)] == versions
        live = {k: v[-1] for k, v in model.items() if v[-1][0] != "deleted"}
        got = {d.key: (d.status, d.p0[0]) for d in s.demonstrations()}
        assert got == live
        assert len(s.demonstrations(latest=False, include_deleted=True)) == sum(map(len, model.values()))
    finally:
        s.close()


def test_bundled_sample_dataset_is_compact() -> None:
    sample = Path(__file__).resolve().parent.parent / "datasets" / "sample" / "sample.h5"
    if not sample.is_file():
        pytest.skip(f"{sample} not generated (make sample)")
    files = [sample, *sample.with_suffix(".frames").iterdir()]
    journal = sample.with_name("sample.h5.journal")
    files += [journal] if journal.exists() else []
    assert sum(f.stat().st_size for f in files) <= 10_000_000
    with LabelStore(sample, readonly=True) as s:
        fids = s.frame_ids()
        assert len(fids) == 24
        assert {s._state.frames[f]["encoding"] for f in fids} <= {"depth_u16", "depth_f32"}
        fr = s.load_frame(fids[0])
        assert fr.shape == (424, 512) and fr.colors is not None and fr.n_valid == s.frame_info(fids[0]).n_valid
