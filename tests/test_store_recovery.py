"""Recovery never loses what it saved (issue 24 items 1-2): a second fault right after a
recovery, damage that only the journal or the frame files can repair, and a store that was never
checkpointed. Writers are forked and SIGKILLed before they close, as a crash would leave them."""

from __future__ import annotations

import os
import shutil
import signal
import warnings
from pathlib import Path

import numpy as np
import pytest

from annotator.clouds import Frame
from annotator.store import LabelStore, recover_store
from test_store_integrity import build_store, flip, snapshot


def killed_writer(path: Path, n: int, tag: str, *, create: bool = False,
                  target: tuple[str, str] = ("ear/000", "left")) -> list[str]:
    """Fork a writer that adds ``n`` labels to ``target`` (frame, ROI; frame "a" / ROI "r",
    created first, when ``create``), acknowledging each uid on a pipe, then SIGKILL it before
    it closes. Returns the acked uids."""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        try:
            os.close(r)
            s = LabelStore(path)
            frame, roi = ("a", "r") if create else target
            if create:
                s.add_cloudless_frame("a")
                s.add_roi("a", "r")
            for k in range(n):
                d = s.add_demonstration(frame, roi, (0.001 * k, 0.002, 0.0), (0, 0, 1), tag, 3, comment=f"{tag}{k}")
                os.write(w, (d.uid + "\n").encode())
            os.write(w, b"done\n")
            signal.pause()
        finally:
            os._exit(3)
    os.close(w)
    buf = b""
    while not buf.endswith(b"done\n"):
        chunk = os.read(r, 4096)
        assert chunk, "the writer died before acknowledging its labels"
        buf += chunk
    os.close(r)
    os.kill(pid, signal.SIGKILL)
    os.waitpid(pid, 0)
    return buf.decode().split()[:-1]


def uids(path: Path) -> set[str]:
    with LabelStore(path, readonly=True) as s:
        return {d.uid for d in s.demonstrations(latest=False, include_deleted=True)}


def recover_cli(path: Path, capsys) -> str:
    from annotator.cli import main

    assert main(["recover", str(path)]) == 0
    out = capsys.readouterr().out
    assert "nothing was lost" in out, out
    return out


def test_a_second_fault_after_recover_loses_no_acknowledged_label(tmp_path: Path, capsys) -> None:
    """Before: recover left S.h5.prev a hard link to the rebuilt S.h5, so one more flipped bit
    damaged both and every label was gone (3 of 3 tries)."""
    path = tmp_path / "S.h5"
    build_store(path, journal_tail=3)
    before = uids(path)
    flip(path, 8 * (path.stat().st_size // 2) + 3)
    recover_cli(path, capsys)
    assert path.stat().st_ino != path.with_name("S.h5.prev").stat().st_ino  # an independent copy, not a link
    assert path.with_name("S.h5.journal").stat().st_ino != path.with_name("S.h5.journal.prev").stat().st_ino
    acked = killed_writer(path, 6, "zed")
    flip(path, 8 * (path.stat().st_size // 3) + 5)
    recover_cli(path, capsys)
    assert before | set(acked) <= uids(path)
    with LabelStore(path) as s:  # and the store writes again
        s.add_demonstration("ear/001", "left", (0, 0, 0.1), (0, 0, 1), "zed", 3)


def test_a_copied_store_gets_its_fallback_on_the_first_write(tmp_path: Path, capsys) -> None:
    """A store copied without its .prev files (the committed sample as cloned) had its label
    file as the only copy of what it held until the next checkpoint: one flipped bit lost its
    94 labels. The first write now keeps copies of S.h5 and its journal as the fallback."""
    src = Path(__file__).resolve().parent.parent / "datasets" / "sample"
    for f in ("sample.h5", "sample.h5.journal"):
        shutil.copyfile(src / f, tmp_path / f)
    shutil.copytree(src / "sample.frames", tmp_path / "sample.frames")
    path = tmp_path / "sample.h5"
    assert not path.with_name("sample.h5.prev").exists()
    before = uids(path)
    with LabelStore(path, readonly=True) as s:
        roi = s.rois()[0]
    acked = killed_writer(path, 4, "bo", target=(roi.frame_id, roi.roi_id))
    assert path.stat().st_ino != path.with_name("sample.h5.prev").stat().st_ino
    flip(path, 8 * (path.stat().st_size // 2) + 1)
    recover_cli(path, capsys)
    assert len(before) >= 90 and before | set(acked) == uids(path)


@pytest.fixture(scope="module")
def big_store(tmp_path_factory) -> tuple[Path, tuple]:
    """A 165 KB label file (40 frames), checkpointed twice, 3 labels in the journal."""
    d = tmp_path_factory.mktemp("big")
    build_store(d / "S.h5", n_frames=40, journal_tail=3)
    with LabelStore(d / "S.h5", readonly=True) as s:
        return d, snapshot(s)


@pytest.mark.parametrize("size", [4096, 65536])
def test_zeroed_header_blocks_are_recovered(big_store, tmp_path: Path, size: int) -> None:
    """Before: a zeroed first 4 KB or 64 KB (checksum header and HDF5 superblock) read as "not a
    readable HDF5 file", and recover refused to touch it."""
    src, original = big_store
    d = tmp_path / "s"
    shutil.copytree(src, d)
    path = d / "S.h5"
    data = bytearray(path.read_bytes())
    data[:size] = bytes(size)
    path.write_bytes(bytes(data))
    with pytest.raises(Exception, match="damaged.*annotator recover"):
        LabelStore(path, readonly=True)
    report = recover_store(path)
    assert not report.skipped and report.base == "S.h5.prev", report
    with LabelStore(path, readonly=True) as s:
        assert snapshot(s) == original


@pytest.mark.parametrize("damage", ["flip", "zero_first_4k"])
def test_a_store_never_checkpointed_is_rebuilt_from_its_journal(tmp_path: Path, damage: str, capsys) -> None:
    """Before: no S.h5.prev, so recover refused and the 20 journaled labels were out of reach."""
    path = tmp_path / "S.h5"
    acked = killed_writer(path, 20, "al", create=True)
    # A store created now keeps a fallback on its first write after creation; one created
    # before that (or copied without its .prev files) has none:
    assert path.with_name("S.h5.prev").exists()
    path.with_name("S.h5.prev").unlink()
    path.with_name("S.h5.journal.prev").unlink()
    if damage == "flip":
        flip(path, 8 * (path.stat().st_size // 2))
    else:
        data = bytearray(path.read_bytes())
        data[:4096] = bytes(min(4096, len(data)))
        path.write_bytes(bytes(data))
    out = recover_cli(path, capsys)
    assert "the journal alone" in out, out
    assert set(acked) == uids(path) and len(acked) == 20
    with LabelStore(path, readonly=True) as s:
        assert [r.roi_id for r in s.rois("a")] == ["r"]


def test_with_both_checkpoints_lost_frames_come_back_from_their_cloud_files(tmp_path: Path) -> None:
    """S.h5 and S.h5.prev both damaged: the labels come back from the journals, the frame they do
    not define from its checksummed cloud file (group and split kept there), and the report says
    what may be missing instead of "nothing was lost"."""
    path = tmp_path / "S.h5"
    pts = np.random.default_rng(4).random((300, 3)).astype(np.float32)
    with LabelStore(path) as s:
        s.add_frame(Frame(points=pts, source="ear.ply"), "ear", group="pig3", split="val")
        s.add_roi("ear", "left", (0.1, 0.2, 0.3))
    with LabelStore(path) as s:
        labelled = {s.add_demonstration("ear", "left", (0.1, 0.2, 0.3 + k * 1e-3), (0, 0, 1), "al", 1).uid
                    for k in range(4)}
    for p in (path, path.with_name("S.h5.prev")):
        flip(p, 8 * (p.stat().st_size // 2))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        report = recover_store(path)
    assert "the journal alone" in report.base
    assert any("frame ear: rebuilt from its cloud file" in r for r in report.repaired), report
    assert any("frame ear: added before the surviving journals" in r for r in report.skipped), report
    assert "nothing was lost" not in str(report)
    assert sum(k.startswith(("S.h5.damaged-", "S.h5.prev.damaged-")) for k in report.kept) == 2, report.kept
    with LabelStore(path, readonly=True) as s:
        assert {d.uid for d in s.demonstrations(latest=False)} == labelled
        info = s.frame_info("ear")
        assert (info.group, info.split, info.source) == ("pig3", "val", "ear.ply")
        assert np.array_equal(s.load_frame("ear").points, pts)
