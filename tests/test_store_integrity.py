"""Damage is never silent (issue 14 items 5-7): bit flips and zeroed blocks of a checkpointed
label file and of the journal, each opened in a forked child with a time limit, so a hang is
seen as a hang and not as a stuck test run; recovery from the previous checkpoint + journal."""

from __future__ import annotations

import os
import pickle
import select
import shutil
import signal
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

from annotator.errors import AnnotatorError, StoreDamagedError
from annotator.geometry import CuttingPlane
from annotator.store import LabelStore, PredictionIn, recover_store

N_FLIPS = 60
TRIAL_TIMEOUT_S = 20.0


def build_store(path: Path, n_frames: int = 6, per_roi: int = 3, journal_tail: int = 0) -> None:
    """A realistic small store: cloud-less frames, 2 ROIs each, references, demonstration
    versions by two annotators with comments, predictions; checkpointed twice (so S.h5.prev
    exists), then ``journal_tail`` more labels left in the journal."""
    rng = np.random.default_rng(7)
    with LabelStore(path) as s:
        for i in range(n_frames):
            fid = s.add_cloudless_frame(f"ear/{i:03d}", source=f"ear_{i}.ply", split="train" if i % 3 else "test")
            for r in ("left", "right"):
                s.add_roi(fid, r, rng.normal(0, 0.05, 3))
                s.add_reference(fid, r, CuttingPlane(rng.normal(0, 0.05, 3), rng.normal(0, 1, 3)))
        s.checkpoint()
        for i in range(n_frames):
            for r in ("left", "right"):
                for k in range(per_roi):
                    who = "alice" if k % 2 == 0 else "bob"
                    s.add_demonstration(f"ear/{i:03d}", r, rng.normal(0, 0.05, 3), rng.normal(0, 1, 3), who, 1,
                                        status="ok" if k else "unsure", comment=f"cut {i}/{r}/{k}")
        s.add_predictions("model-a", [PredictionIn(f"ear/{i:03d}", "left", rng.normal(0, 0.05, 3), (0, 0, 1), 12.5)
                                      for i in range(n_frames)])
        s.checkpoint()
        for k in range(journal_tail):
            s.add_demonstration(f"ear/{k % n_frames:03d}", "left", (0.001 * k, 0, 0.02), (0, 0.1, 1), "carol", 2,
                                comment=f"journal {k}")
        if journal_tail:
            s._journal_records = 0  # keep them in the journal, as a crash before the next checkpoint would


def snapshot(s: LabelStore) -> tuple:
    """Everything a user can read from the store, exactly."""
    demos = tuple((d.uid, d.key, d.p0.tobytes(), d.nz.tobytes(), d.status, d.comment, d.created_at, d.provenance)
                  for d in s.demonstrations(latest=False, include_deleted=True))
    rois = tuple((r.frame_id, r.roi_id, r.center.tobytes()) for r in s.rois())
    refs = tuple((r.frame_id, r.roi_id, r.p0.tobytes(), r.nz.tobytes()) for r in s.references())
    preds = tuple((p.model_id, p.frame_id, p.roi_id, p.p0.tobytes(), p.nz.tobytes(), p.inference_ms)
                  for m in s.model_ids() for p in s.predictions(m))
    infos = tuple((i.frame_id, i.source, i.split, i.has_cloud, i.digest) for i in s.frame_infos())
    return demos, rois, refs, preds, infos


def open_readonly(path: Path) -> dict:
    """What a reader gets: the snapshot and the problems/warnings, or the error."""
    with warnings.catch_warnings(record=True) as ws:
        warnings.simplefilter("always")
        try:
            with LabelStore(path, readonly=True) as s:
                return {"snap": snapshot(s), "problems": list(s.problems), "warnings": [str(w.message) for w in ws]}
        except AnnotatorError as exc:
            return {"error": type(exc).__name__, "message": str(exc), "warnings": [str(w.message) for w in ws]}
        except Exception as exc:  # noqa: BLE001 - what the test counts as a raw traceback
            return {"traceback": f"{type(exc).__name__}: {exc}"}


def in_child(fn, *args, timeout: float = TRIAL_TIMEOUT_S) -> dict:
    """Run fn(*args) in a forked child; {"hang": True} if it runs past ``timeout``."""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        os.close(r)
        try:
            out = pickle.dumps(fn(*args))
        except BaseException as exc:  # noqa: BLE001
            out = pickle.dumps({"traceback": f"{type(exc).__name__}: {exc}"})
        os.write(w, out)
        os._exit(0)
    os.close(w)
    chunks, deadline = [], time.monotonic() + timeout
    try:
        while True:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([r], [], [], left)[0]:
                os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
                return {"hang": True}
            b = os.read(r, 1 << 20)
            if not b:
                break
            chunks.append(b)
    finally:
        os.close(r)
    _, status = os.waitpid(pid, 0)
    if not chunks:
        return {"traceback": f"child died (status {status})"}
    return pickle.loads(b"".join(chunks))


def classify(res: dict, original: tuple, damaged_file: Path, skipped_must_be_reported: bool = False) -> str:
    if res.get("hang"):
        return "hang"
    if "traceback" in res:
        return "traceback"
    if "error" in res:
        msg = res["message"]
        assert damaged_file.name in msg or "S.h5" in msg, msg
        assert res["error"] != "StoreDamagedError" or "annotator recover" in msg or "backup" in msg, msg
        return "error"
    if res["snap"] == original:
        return "same"
    if skipped_must_be_reported and res["problems"] and res["warnings"]:
        return "reported"
    return "silent"


def flip(path: Path, bit: int) -> bytes:
    data = bytearray(path.read_bytes())
    data[bit >> 3] ^= 1 << (bit & 7)
    path.write_bytes(bytes(data))
    return bytes(data)


def test_single_bit_flips_of_a_checkpointed_label_file_are_never_silent(tmp_path: Path) -> None:
    path = tmp_path / "S.h5"
    build_store(path)
    with LabelStore(path, readonly=True) as s:
        original = snapshot(s)
    good = path.read_bytes()
    rng = np.random.default_rng(2024)
    counts: dict[str, int] = {}
    t0 = time.monotonic()
    for bit in rng.choice(len(good) * 8, N_FLIPS, replace=False):
        flip(path, int(bit))
        kind = classify(in_child(open_readonly, path), original, path)
        counts[kind] = counts.get(kind, 0) + 1
        path.write_bytes(good)
    print(f"\n{N_FLIPS} single-bit flips of a {len(good)}-byte S.h5: {counts} in {time.monotonic() - t0:.1f} s")
    assert counts.get("silent", 0) == 0 and counts.get("traceback", 0) == 0 and counts.get("hang", 0) == 0, counts


def test_zeroed_blocks_never_hang_an_open(tmp_path: Path) -> None:
    path = tmp_path / "S.h5"
    build_store(path, n_frames=40)
    with LabelStore(path, readonly=True) as s:
        original = snapshot(s)
    good = path.read_bytes()
    rng = np.random.default_rng(6)
    counts: dict[str, int] = {}
    for start in rng.integers(0, max(1, len(good) - 4096), 10):
        data = bytearray(good)
        data[int(start):int(start) + 4096] = bytes(min(4096, len(good) - int(start)))
        path.write_bytes(bytes(data))
        kind = classify(in_child(open_readonly, path, timeout=10.0), original, path)
        counts[kind] = counts.get(kind, 0) + 1
    assert set(counts) <= {"error", "same"}, counts


def test_single_bit_flips_of_the_journal_are_reported_and_recovered(tmp_path: Path) -> None:
    """Each flip: a reader either sees everything, or is told what was not applied; a writer
    refuses; recover_store brings back every record it can and lists the rest."""
    base = tmp_path / "base"
    base.mkdir()
    build_store(base / "S.h5", journal_tail=12)
    with LabelStore(base / "S.h5", readonly=True) as s:
        original = snapshot(s)
    journal_good = (base / "S.h5.journal").read_bytes()
    rng = np.random.default_rng(99)
    counts: dict[str, int] = {}
    recovered = {"all": 0, "listed": 0}
    t0 = time.monotonic()
    for n, bit in enumerate(rng.choice(len(journal_good) * 8, N_FLIPS, replace=False)):
        d = tmp_path / f"t{n}"
        d.mkdir()
        for f in base.iterdir():
            if f.is_file():
                os.link(f, d / f.name) if f.name != "S.h5.journal" else (d / f.name).write_bytes(journal_good)
        journal = d / "S.h5.journal"
        flip(journal, int(bit))
        res = in_child(open_readonly, d / "S.h5")
        kind = classify(res, original, journal, skipped_must_be_reported=True)
        counts[kind] = counts.get(kind, 0) + 1
        if kind == "reported":
            with pytest.raises(StoreDamagedError, match="annotator recover"), warnings.catch_warnings():
                warnings.simplefilter("ignore")
                LabelStore(d / "S.h5")
        if kind in ("reported", "error"):
            report = recover_store(d / "S.h5")
            with warnings.catch_warnings():
                warnings.simplefilter("error")  # the recovered store is clean
                with LabelStore(d / "S.h5", readonly=True) as s:
                    snap = snapshot(s)
            if snap == original:
                recovered["all"] += 1
            else:
                missing = len(set(original[0]) - set(snap[0]))
                assert report.skipped and missing <= len(report.skipped) * 3, (report, missing)  # a batch line holds 3
                recovered["listed"] += 1
    print(f"\n{N_FLIPS} single-bit flips of a {len(journal_good)}-byte journal: {counts}; recover_store: "
          f"{recovered['all']} fully recovered, {recovered['listed']} with the loss listed; {time.monotonic() - t0:.1f} s")
    assert counts.get("silent", 0) == 0 and counts.get("traceback", 0) == 0 and counts.get("hang", 0) == 0, counts


def test_damaged_label_file_is_recovered_from_the_previous_checkpoint_and_journals(tmp_path: Path) -> None:
    path = tmp_path / "S.h5"
    build_store(path, journal_tail=5)
    with LabelStore(path) as s:  # a third checkpoint: S.h5.prev = the second, S.h5.journal.prev its journal
        s.checkpoint()
        s.add_demonstration("ear/000", "right", (0.01, 0.02, 0.03), (0, 0, 1), "dave", 1, comment="after")
        s._journal_records = 0
    with LabelStore(path, readonly=True) as s:
        original = snapshot(s)
    assert path.with_name("S.h5.prev").exists() and path.with_name("S.h5.journal.prev").exists()
    damaged = flip(path, 8 * (len(path.read_bytes()) // 2) + 3)
    with pytest.raises(StoreDamagedError, match=r"S\.h5: the label file is damaged \(checksum mismatch\)\. Nothing was "
                                                r"changed\. Recover it from the previous checkpoint S\.h5\.prev .*annotator recover"):
        LabelStore(path)
    assert path.read_bytes() == damaged
    report = recover_store(path)
    assert report.base == "S.h5.prev" and not report.skipped, report
    assert "nothing was lost" in str(report)
    kept = [k for k in report.kept if k.startswith("S.h5.damaged-")]
    assert kept and path.with_name(kept[0]).read_bytes() == damaged
    with LabelStore(path) as s:
        assert snapshot(s) == original
        s.add_demonstration("ear/001", "right", (0.0, 0.0, 0.0), (0, 0, 1), "dave", 1)
    assert recover_store(path).healthy


def test_no_previous_checkpoint_names_the_rebuild_from_the_journals(tmp_path: Path) -> None:
    """Without S.h5.prev the message names ``annotator recover`` (which rebuilds from the journals
    and frame files, issue 24) and a backup; the journals hold frame "a", so it comes back."""
    path = tmp_path / "S.h5"
    with LabelStore(path) as s:
        s.add_cloudless_frame("a")
    # the close checkpointed, keeping the checkpoint before (the creation one) as the fallback: take it away
    assert path.with_name("S.h5.prev").is_file()
    path.with_name("S.h5.prev").unlink()
    flip(path, 8 * 600)
    with pytest.raises(StoreDamagedError, match=r"rebuild the store from its journal and frame files with: annotator "
                                                r"recover .*S\.h5 .*or restore S\.h5 from a backup"):
        LabelStore(path, readonly=True)
    report = recover_store(path)
    assert not report.skipped, report
    with LabelStore(path, readonly=True) as s:
        assert s.frame_ids() == ["a"]


def test_truncated_journal_is_reported_and_the_cut_bytes_kept(tmp_path: Path) -> None:
    """30 truncations: a reader is told that the last record is incomplete (only a cut exactly
    at a line end cannot be told from a shorter journal; the seeded cuts include none), and the
    next writer keeps the cut record's bytes before truncating them."""
    base = tmp_path / "base"
    base.mkdir()
    build_store(base / "S.h5", journal_tail=12)
    good = (base / "S.h5.journal").read_bytes()
    header_end = good.index(b"\n") + 1
    line_ends = {i + 1 for i, b in enumerate(good) if b == 0x0A}
    rng = np.random.default_rng(3)
    cuts = [int(c) for c in rng.integers(header_end + 1, len(good) - 1, 30)]
    assert not set(cuts) & line_ends
    for n, cut in enumerate(cuts):
        d = tmp_path / f"t{n}"
        shutil.copytree(base, d)
        (d / "S.h5.journal").write_bytes(good[:cut])
        res = in_child(open_readonly, d / "S.h5")
        assert any("incomplete last record" in p for p in res["problems"]), res.get("problems")
        with warnings.catch_warnings(record=True) as ws:
            warnings.simplefilter("always")
            with LabelStore(d / "S.h5") as s:
                s.add_demonstration("ear/000", "left", (0, 0, 0.5), (0, 0, 1), "eve", 1)
        assert any("a copy is kept as S.h5.journal.torn-" in str(w.message) for w in ws), [str(w.message) for w in ws]
        start = max(e for e in line_ends if e <= cut)
        assert (d / f"S.h5.journal.torn-{start}").read_bytes() == good[start:cut]


def test_a_store_written_before_checksums_opens_and_gains_one_at_its_next_checkpoint(tmp_path: Path) -> None:
    path = tmp_path / "S.h5"
    build_store(path)
    with LabelStore(path, readonly=True) as s:
        original = snapshot(s)
    path.write_bytes(path.read_bytes()[512:])  # the layout as written before checksums: HDF5 from byte 0
    with LabelStore(path, readonly=True) as s:
        assert snapshot(s) == original
    with LabelStore(path) as s:
        s.checkpoint()
    assert path.read_bytes().startswith(b"annotator-checksum v1\n")
    with LabelStore(path, readonly=True) as s:
        assert snapshot(s) == original


def test_cli_on_a_damaged_store_prints_one_clear_line(tmp_path: Path, capsys) -> None:
    from annotator.cli import main

    path = tmp_path / "S.h5"
    build_store(path)
    flip(path, 8 * 5000 + 1)
    for argv in (["info", str(path)], ["export-labels", str(path), "--format", "json", "--out", str(tmp_path / "x.json")]):
        assert main(argv) != 0
        err = capsys.readouterr().err
        assert "the label file is damaged (checksum mismatch)" in err and f"annotator recover {path}" in err, err
        assert "Traceback" not in err
    assert not (tmp_path / "x.json").exists()


def test_bit_flips_of_a_frame_cloud_file_are_caught(tmp_path: Path) -> None:
    from annotator.clouds import Frame

    path = tmp_path / "S.h5"
    pts = np.random.default_rng(1).random((5000, 3)).astype(np.float32)
    with LabelStore(path) as s:
        s.add_frame(Frame(points=pts), "f")
        cloud = next(s.paths.frames.iterdir())
        good = cloud.read_bytes()
        rng = np.random.default_rng(8)
        for bit in rng.choice(len(good) * 8, 20, replace=False):
            flip(cloud, int(bit))
            try:
                same = np.array_equal(s.load_frame("f").points, pts)
            except StoreDamagedError as exc:
                assert cloud.name in str(exc) and "re-import" in str(exc)
                same = None
            assert same is None or (same and bit < 512 * 8), bit  # only the header's padding may flip unnoticed
            cloud.write_bytes(good)
