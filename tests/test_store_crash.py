"""Durability and concurrency of the label store with real processes: SIGKILL at random
moments (also mid-checkpoint), two writer processes at once, a writer that holds the lock,
and threads sharing one store."""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import textwrap
import threading
import time
from collections import Counter
from pathlib import Path

import h5py
import numpy as np
import pytest

from annotator.errors import StoreLockedError
from annotator.store import LabelStore

HERE = Path(__file__).resolve().parent


def make_store(path: Path) -> None:
    with LabelStore(path) as s:
        s.add_cloudless_frame("f")
        s.add_roi("f", "r")


def check_labels(path: Path, acked: dict[str, str]) -> Counter:
    """Every acked label present exactly once with its uid and exact content; nothing else odd."""
    with LabelStore(path, readonly=True) as s:
        versions = s.history("f", "r", "crash", 1)
    counts = Counter(d.comment for d in versions)
    dup = [c for c, n in counts.items() if n > 1]
    assert not dup, f"duplicated labels: {dup[:5]}"
    by_comment = {d.comment: d for d in versions}
    missing = sorted(set(acked) - set(by_comment))
    assert not missing, f"{len(missing)} acknowledged labels lost, e.g. {missing[:5]}"
    for d in versions:
        tag, i = d.comment.split(":")
        assert np.array_equal(d.p0, (int(i) * 1e-3, len(tag), 0)) and np.array_equal(d.nz, (0, 0, 1)), d
        assert d.status == "ok" and d.annotator == "crash" and d.round == 1
        if d.comment in acked:
            assert acked[d.comment] == d.uid
    return counts


def read_acks(acks: Path) -> dict[str, str]:
    out: dict[str, str] = {}
    for f in acks.iterdir():
        assert not f.name.startswith("error-"), f.read_text()
        for line in f.read_text().splitlines():
            comment, uid = line.split()
            out[comment] = uid
    return out


def wait_for_first_ack(path: Path, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while not (path.exists() and path.stat().st_size) and time.monotonic() < deadline:
        time.sleep(0.005)


@pytest.mark.parametrize("checkpoint_every", [4, 1000])
def test_sigkill_at_random_moments_loses_no_acknowledged_label(tmp_path: Path, checkpoint_every: int) -> None:
    path = tmp_path / "S.h5"
    acks = tmp_path / "acks"
    acks.mkdir()
    make_store(path)
    rng = random.Random(1234 + checkpoint_every)
    helper = subprocess.Popen(
        [sys.executable, str(HERE / "store_crash_helper.py"), str(path), str(acks), str(checkpoint_every)],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1,
    )
    kills = mid_checkpoint = 0
    # At least 60 kills, more than 60 labels acked and (with frequent checkpoints) 3 kills inside
    # a checkpoint's file writes. How many of each 60 kills give depends on the machine's speed
    # and load (a writer slow to open the store acks nothing before its kill), so it kills until
    # they are reached; every other writer is killed only after its first ack.
    try:
        for k in range(300):
            if kills >= 60 and len(read_acks(acks)) > 60 and (checkpoint_every >= 10 or mid_checkpoint >= 3):
                break
            helper.stdin.write(f"spawn t{k}\n")
            helper.stdin.flush()
            pid = int(helper.stdout.readline().split()[1])
            if k % 2:
                wait_for_first_ack(acks / f"t{k}")
            time.sleep(rng.uniform(0.0, 0.2))
            os.kill(pid, signal.SIGKILL)
            helper.stdin.write(f"reap {pid}\n")
            helper.stdin.flush()
            code = int(helper.stdout.readline().split()[2])
            assert code == -signal.SIGKILL, f"writer t{k} ended by itself with {code}: {list(acks.glob('error-*'))}"
            kills += 1
            # a leftover tmp file means the kill landed inside a checkpoint's file writes
            leftovers = [p for p in (path.with_name("S.h5.tmp"), path.with_name("S.h5.journal.tmp")) if p.exists()]
            mid_checkpoint += bool(leftovers)
            for p in leftovers:
                p.unlink()
            if k % 15 == 14:  # the store opens after a crash, and holds what was acked so far
                check_labels(path, read_acks(acks))
    finally:
        helper.stdin.write("quit\n")
        helper.stdin.close()
        helper.wait(10)
    assert kills >= 50
    if checkpoint_every < 10:
        assert mid_checkpoint >= 3, f"only {mid_checkpoint} of {kills} kills landed inside a checkpoint"
    acked = read_acks(acks)
    assert len(acked) > 60, f"only {len(acked)} labels acked: writers barely ran"
    counts = check_labels(path, acked)
    # A crashed writer may have made a label durable without getting to ack it; at most one
    # add (or one batch of 3) per kill.
    assert len(counts) - len(acked) <= 3 * kills
    # The writable open repairs a torn tail, and a last checkpoint folds everything in.
    with LabelStore(path) as s:
        s.checkpoint()
    assert check_labels(path, acked) == counts
    with h5py.File(path, "r") as f:  # the label file is plain, readable HDF5
        assert f["demonstrations/comment"].shape[0] == sum(counts.values())


WRITER = textwrap.dedent(
    """
    import sys
    from annotator.store import LabelStore
    path, tag, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
    s = LabelStore(path, lock_timeout=20, checkpoint_every=25)
    for i in range(n):
        s.add_demonstration("f", "r", (i * 1e-3, len(tag), 0), (0, 0, 1), "crash", 1, comment=f"{tag}:{i}")
    s.close()
    print("done", tag)
    """
)


def test_two_processes_writing_at_once_both_succeed(tmp_path: Path) -> None:
    path = tmp_path / "S.h5"
    make_store(path)
    procs = [subprocess.Popen([sys.executable, "-c", WRITER, str(path), tag, "150"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for tag in ("a", "bb")]
    outs = [p.communicate(timeout=120) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    acked = {f"{tag}:{i}": "" for tag in ("a", "bb") for i in range(150)}
    with LabelStore(path, readonly=True) as s:
        versions = s.history("f", "r", "crash", 1)
    assert sorted(d.comment for d in versions) == sorted(acked)
    tags = [d.comment.split(":")[0] for d in versions]
    assert tags.count("a") == tags.count("bb") == 150


HOLDER = textwrap.dedent(
    """
    import sys, time
    from annotator.store import LabelStore
    s = LabelStore(sys.argv[1])
    with s.batch():
        s.add_demonstration("f", "r", (0, 1, 0), (0, 0, 1), "crash", 1, comment="x:0")
        print("holding", flush=True)
        sys.stdin.readline()
    print("released", flush=True)
    sys.stdin.readline()
    """
)


def test_a_writer_holding_the_lock_makes_another_fail_fast_with_its_pid(tmp_path: Path) -> None:
    path = tmp_path / "S.h5"
    make_store(path)
    holder = subprocess.Popen([sys.executable, "-c", HOLDER, str(path)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "holding"
        s = LabelStore(path, lock_timeout=0.5)  # opening to read does not need the lock
        t0 = time.monotonic()
        with pytest.raises(StoreLockedError, match=rf"store .*S\.h5 is in use by PID {holder.pid}"):
            s.add_demonstration("f", "r", (0, 2, 0), (0, 0, 1), "crash", 1, comment="y:0")
        assert time.monotonic() - t0 < 3
        assert s.history("f", "r", "crash", 1) == []
        holder.stdin.write("go\n")
        holder.stdin.flush()
        assert holder.stdout.readline().strip() == "released"
        s.add_demonstration("f", "r", (0, 2, 0), (0, 0, 1), "crash", 1, comment="y:0")
        assert [d.comment for d in s.history("f", "r", "crash", 1)] == ["x:0", "y:0"]  # saw the holder's batch
        s.close()
    finally:
        holder.stdin.write("go\n")
        holder.stdin.close()
        holder.wait(10)


def test_threads_share_one_store(tmp_path: Path) -> None:
    path = tmp_path / "S.h5"
    make_store(path)
    errors: list[BaseException] = []
    with LabelStore(path, checkpoint_every=30) as s:
        def work(t: int) -> None:
            try:
                for i in range(40):
                    s.add_demonstration("f", "r", (i * 1e-3, t, 0), (0, 0, 1), "crash", 1, comment=f"{'x' * t}:{i}")
                    s.demonstrations()
                    s.refresh()
            except BaseException as exc:  # pragma: no cover - reported below
                errors.append(exc)

        threads = [threading.Thread(target=work, args=(t,)) for t in range(1, 7)]
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        assert not errors, errors
        assert len(s.history("f", "r", "crash", 1)) == 240
    acked = {f"{'x' * t}:{i}": "" for t in range(1, 7) for i in range(40)}
    counts = check_labels(path, {})
    assert set(counts) == set(acked) and set(counts.values()) == {1}
