"""A full disk and killed merges (issue 14 items 8 and 9; issue 13 item 6's public merge API).

The full disk is real where the test may mount a small tmpfs (root); everywhere, a per-process
file-size limit (RLIMIT_FSIZE) makes the checkpoint's write fail with EFBIG the way a full disk
fails it with ENOSPC, through the real CLI process."""

from __future__ import annotations

import ast
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from annotator.clouds import Frame
from annotator.store import LabelStore
from annotator.store.merge import merge_stores

REPO = Path(__file__).resolve().parent.parent


def labelled_store(path: Path, n_demos: int = 200) -> None:
    with LabelStore(path) as s:
        s.add_cloudless_frame("f")
        s.add_roi("f", "r")
        with s.batch():
            for i in range(n_demos):
                s.add_demonstration("f", "r", (i * 1e-3, 0, 0.5), (0, 0, 1), "alice", 1, comment=f"version {i} " + "x" * 40)


def run_label(store: Path, preexec=None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "annotator", "label", str(store), "--frame", "f", "--roi", "r", "--p0", "0.01", "0.02",
         "0.5", "--nz", "0", "0", "1", "--annotator", "bob", "--comment", "acked"],
        capture_output=True, text=True, timeout=120, preexec_fn=preexec, cwd=REPO)


def assert_label_kept(store: Path) -> None:
    with LabelStore(store, readonly=True) as s:
        assert [d.comment for d in s.demonstrations(annotator="bob")] == ["acked"]
        assert len(s.demonstrations(latest=False)) == 201


def test_failed_checkpoint_after_an_acked_label_exits_0_and_keeps_the_journal(tmp_path: Path) -> None:
    store = tmp_path / "S.h5"
    labelled_store(store)
    size = store.stat().st_size
    assert size > 16384

    def limit() -> None:  # files may not grow past 16 KB: the journal append fits, the checkpoint does not
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (16384, 16384))

    before = store.read_bytes()
    r = run_label(store, limit)
    assert r.returncode == 0, (r.returncode, r.stdout, r.stderr)
    assert "labelled f/r by bob" in r.stdout
    assert "checkpoint" in r.stderr and "journal keeps every record" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr
    assert store.read_bytes() == before  # the label file is untouched ...
    assert not store.with_name("S.h5.tmp").exists()  # ... and no partial checkpoint is left
    assert_label_kept(store)  # the journal is authoritative
    with LabelStore(store) as s:  # with room again, the next checkpoint folds it in
        s.checkpoint()
    assert_label_kept(store)


def _can_mount() -> bool:
    return os.geteuid() == 0 and shutil.which("mount") is not None


@pytest.mark.skipif(not _can_mount(), reason="mounting a small tmpfs needs root")
def test_label_on_a_nearly_full_tmpfs_exits_0_and_keeps_the_label(tmp_path: Path) -> None:
    mnt = tmp_path / "mnt"
    mnt.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", str(mnt)], capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {r.stderr.strip()}")
    try:
        store = mnt / "S.h5"
        labelled_store(store)
        with LabelStore(store) as s:
            s.add_demonstration("f", "r", (0, 0, 0.5), (0, 0, 1), "alice", 2)
            s.checkpoint()
        filler = mnt / "filler"
        with open(filler, "wb", buffering=0) as fh:  # fill the disk, then give back 12 KB
            try:
                while True:
                    fh.write(b"\0" * 4096)
            except OSError:
                pass
        os.truncate(filler, max(0, filler.stat().st_size - 12 * 1024))
        st = os.statvfs(mnt)
        assert st.f_bavail * st.f_frsize <= 16 * 1024
        r = run_label(store)
        assert r.returncode == 0, (r.returncode, r.stdout, r.stderr)
        assert "labelled f/r by bob" in r.stdout and "Traceback" not in r.stderr
        assert "checkpoint" in r.stderr and "No space left" in r.stderr, r.stderr
        filler.unlink()
        with LabelStore(store, readonly=True) as s:
            assert [d.comment for d in s.demonstrations(annotator="bob")] == ["acked"]
    finally:
        subprocess.run(["umount", str(mnt)], check=False)


# ---------------------------------------------------------------- merge (item 9)


def _cloud_store(path: Path, tag: str, n: int) -> None:
    rng = np.random.default_rng(len(tag))
    with LabelStore(path) as s:
        for i in range(n):
            fid = s.add_frame(Frame(points=rng.random((120 * 160, 3)).astype(np.float32)), f"{tag}{i:03d}")
            s.add_roi(fid, "r", (0, 0, 0.9))
            s.add_demonstration(fid, "r", (0, 0, 0.9), (0, 0, 1), tag, 1)


def _merge_child(inputs: list[Path], out: Path) -> int:
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        try:
            merge_stores(inputs, out)
            os._exit(0)
        except BaseException:
            os._exit(3)
    return pid


def test_killed_merge_leaves_nothing_that_blocks_a_rerun(tmp_path: Path) -> None:
    a, b = tmp_path / "A.h5", tmp_path / "B.h5"
    _cloud_store(a, "a", 12)
    _cloud_store(b, "b", 12)
    out = tmp_path / "C.h5"
    t0 = time.monotonic()
    merge_stores([a, b], out)
    full = time.monotonic() - t0
    with LabelStore(out, readonly=True) as s:
        expect = (len(s.frame_ids()), len(s.demonstrations()))
    assert expect == (24, 24)
    rng = random.Random(5)
    outcomes = {"nothing": 0, "complete": 0}
    for _ in range(12):
        os.unlink(out)
        shutil.rmtree(tmp_path / "C.frames")
        for f in tmp_path.glob("C.h5*"):
            f.unlink()
        pid = _merge_child([a, b], out)
        time.sleep(rng.uniform(0, full * 1.1))
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        if out.exists():  # the kill came after the label file was in place: a complete store
            with LabelStore(out, readonly=True) as s:
                assert (len(s.frame_ids()), len(s.demonstrations())) == expect
                s.load_frame("b011")
            outcomes["complete"] += 1
            continue
        outcomes["nothing"] += 1
        report = merge_stores([a, b], out)  # the rerun is not blocked
        assert report.frames == 24
        assert not list(tmp_path.glob(".C.h5.merge-*"))  # the killed merge's temporary store is gone
    print(f"\n12 kills of a {full:.2f} s merge: {outcomes}")
    assert outcomes["nothing"] >= 3


def test_merge_uses_only_the_public_store_api() -> None:
    tree = ast.parse((REPO / "annotator" / "store" / "merge.py").read_text())
    private = sorted({f"{ast.unparse(n.value)}.{n.attr}" for n in ast.walk(tree)
                      if isinstance(n, ast.Attribute) and n.attr.startswith("_") and not n.attr.startswith("__")})
    assert private == [], private
