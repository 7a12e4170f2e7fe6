"""Crash-test helper: a process that forks label writers on demand, so a test can SIGKILL many
writers quickly without paying Python's start-up for each.

    python tests/store_crash_helper.py STORE ACKS_DIR CHECKPOINT_EVERY

Reads commands on stdin, answers on stdout, one line each:
    spawn TAG  -> "pid PID"    fork a writer: it opens STORE and adds labels until killed; after
                               each add (or batch) returns it appends "TAG:I UID" to ACKS_DIR/TAG
    reap PID   -> "status PID CODE"   waitpid; CODE = -signal or the exit code
    quit
The writers label frame "f", ROI "r" as annotator "crash", round 1; label I of TAG has
p0 = (I * 1e-3, len(TAG), 0), nz = (0, 0, 1), comment "TAG:I". Every 5th step is a batch of 3.
"""

from __future__ import annotations

import os
import sys
import traceback

from annotator.store import LabelStore


def writer(store: str, acks_dir: str, tag: str, every: int) -> None:
    fd = os.open(os.path.join(acks_dir, tag), os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    s = LabelStore(store, checkpoint_every=every, lock_timeout=30)
    i = 0
    while True:
        if i % 5 == 4:
            with s.batch():
                ds = [s.add_demonstration("f", "r", (j * 1e-3, len(tag), 0), (0, 0, 1), "crash", 1, comment=f"{tag}:{j}")
                      for j in range(i, i + 3)]
            os.write(fd, "".join(f"{tag}:{j} {d.uid}\n" for j, d in zip(range(i, i + 3), ds)).encode())
            i += 3
        else:
            d = s.add_demonstration("f", "r", (i * 1e-3, len(tag), 0), (0, 0, 1), "crash", 1, comment=f"{tag}:{i}")
            os.write(fd, f"{tag}:{i} {d.uid}\n".encode())
            i += 1


def main() -> None:
    store, acks_dir, every = sys.argv[1], sys.argv[2], int(sys.argv[3])
    for line in sys.stdin:
        cmd, *args = line.split()
        if cmd == "spawn":
            pid = os.fork()
            if pid == 0:
                try:
                    writer(store, acks_dir, args[0], every)
                except BaseException:
                    with open(os.path.join(acks_dir, f"error-{args[0]}"), "w") as f:
                        f.write(traceback.format_exc())
                    os._exit(3)
                os._exit(0)
            print(f"pid {pid}", flush=True)
        elif cmd == "reap":
            pid = int(args[0])
            _, status = os.waitpid(pid, 0)
            code = -os.WTERMSIG(status) if os.WIFSIGNALED(status) else os.WEXITSTATUS(status)
            print(f"status {pid} {code}", flush=True)
        elif cmd == "quit":
            return


if __name__ == "__main__":
    main()
