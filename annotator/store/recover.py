"""Recovering a damaged store: ``recover_store("S.h5")`` (CLI: ``annotator recover S.h5``).

What it uses, in order: the label file ``S.h5`` if it verifies, else the previous checkpoint
``S.h5.prev`` plus the journal that followed it (``S.h5.journal.prev``); then the current
journal. Journal lines that fail their checksum are repaired when exactly one flipped bit
explains the damage (CRC-32 pins it down), otherwise skipped and listed. Nothing is deleted:
the damaged label file is renamed to ``S.h5.damaged-STAMP`` and damaged journals are copied
to ``S.h5.journal.damaged-STAMP`` before the rebuilt checkpoint and a fresh journal replace them.
A healthy store is left untouched.
"""

from __future__ import annotations

import os
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path

from annotator.atomic import fsync_path
from annotator.errors import StoreDamagedError, StoreError
from annotator.store.journal import create_journal, decode_line, repair_line
from annotator.store.layout import SCHEMA_VERSION, StorePaths, keep_previous, new_gen, read_checkpoint, write_checkpoint
from annotator.store.lock import DEFAULT_LOCK_TIMEOUT_S, WriteLock
from annotator.store.state import StoreState

__all__ = ["RecoveryReport", "recover_store"]


@dataclass
class RecoveryReport:
    """What ``recover_store`` found and did. ``healthy``: nothing was wrong, nothing changed."""

    path: str
    healthy: bool = False
    base: str = ""  # the checkpoint the store was rebuilt from
    applied: dict[str, int] = field(default_factory=dict)  # journal file -> records applied
    repaired: list[str] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)  # records (or journals) that could not be used
    kept: list[str] = field(default_factory=list)  # copies of the damaged files
    demonstration_versions: int = 0

    def __str__(self) -> str:
        if self.healthy:
            return f"{self.path}: not damaged; nothing to recover, nothing changed"
        lines = [f"recovered {self.path} from {self.base}"
                 + "".join(f" + {n} records of {Path(j).name}" for j, n in self.applied.items())
                 + f": {self.demonstration_versions} demonstration versions"]
        lines += [f"  repaired: {r}" for r in self.repaired]
        lines += [f"  NOT RECOVERED: {r}" for r in self.skipped]
        lines += [f"  kept: {k}" for k in self.kept]
        if not self.skipped:
            lines.append("  nothing was lost")
        return "\n".join(lines)


@dataclass
class _Scan:
    path: Path
    exists: bool = False
    gen: str | None = None
    prev: str | None = None
    header_ok: bool = False
    records: list[tuple[int, dict]] = field(default_factory=list)  # (offset, record)
    end: int = 0
    repaired: list[str] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)

    @property
    def damaged(self) -> bool:
        return bool(self.repaired or self.skipped) or (self.exists and not self.header_ok)


def _split_repair(line: bytes) -> list[dict] | None:
    """Two records glued by a flipped newline."""
    for i, b in enumerate(line):
        if bin(b ^ 0x0A).count("1") == 1:
            a, c = decode_line(line[:i]), decode_line(line[i + 1:])
            if a is not None and c is not None:
                return [a, c]
    return None


def _scan(path: Path) -> _Scan:
    """Read a journal tolerating damage: repair single flipped bits, list what cannot be read."""
    sc = _Scan(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        return sc
    sc.exists = True
    pos = 0
    parts = data.split(b"\n")
    tail = parts.pop()  # bytes after the last newline ("" when the file ends with one)
    for line in parts:
        off = pos
        pos += len(line) + 1
        recs: list[dict] | None = None
        rec = decode_line(line)
        if rec is not None:
            recs = [rec]
        else:
            fixed = repair_line(line)
            if fixed is not None:
                recs = [fixed[0]]
                sc.repaired.append(f"{path.name} byte {off}: one flipped bit (bit {fixed[1]} of the line) undone")
            else:
                recs = _split_repair(line)
                if recs is not None:
                    sc.repaired.append(f"{path.name} byte {off}: a damaged newline between two records restored")
        if recs is None:
            sc.skipped.append(f"{path.name} byte {off}: a damaged record ({len(line) + 1} bytes) could not be "
                              "repaired and is not applied")
            continue
        for r in recs:
            if r.get("k") == "header":
                if off == 0:
                    sc.gen, sc.header_ok = str(r.get("gen")), True
                    sc.prev = None if r.get("prev") is None else str(r.get("prev"))
                continue
            sc.records.append((off, r))
    sc.end = pos
    if tail:
        rec = decode_line(tail) or decode_line(tail[:-1])
        if rec is not None:
            sc.records.append((pos, rec))
            sc.repaired.append(f"{path.name} byte {pos}: the last record's newline was missing or damaged; kept it")
        else:
            sc.skipped.append(f"{path.name} byte {pos}: an incomplete last record ({len(tail)} bytes; a write cut "
                              "short by a crash is never acknowledged) is not applied")
    return sc


def _apply(state: StoreState, recs: list[tuple[int, dict]], start: int = 0) -> int:
    n = 0
    for off, r in recs:
        if off >= start:
            state.apply(r)
            n += 1
    return n


def recover_store(path: str | os.PathLike, *, lock_timeout: float = DEFAULT_LOCK_TIMEOUT_S) -> RecoveryReport:
    """Rebuild a damaged store at ``path`` in place (see the module docstring). Holds the write
    lock throughout. Raises StoreDamagedError when no intact checkpoint is left."""
    paths = StorePaths(path)
    if not paths.label.exists() and not paths.prev.exists():
        raise StoreError(f"{paths.label}: no such store (and no previous checkpoint {paths.prev.name})")
    report = RecoveryReport(str(paths.label))
    lock = WriteLock(paths.lock, str(path), lock_timeout)
    lock.acquire()
    try:
        label_err: Exception | None = None
        try:
            state, meta = read_checkpoint(paths.label)
        except StoreDamagedError as exc:
            label_err = exc
        except StoreError as exc:
            if not paths.label.exists():
                label_err = exc
            else:
                raise
        cur = _scan(paths.journal)
        if label_err is None and not cur.damaged:
            report.healthy = True
            return report
        chain: list[tuple[_Scan, int]] = []  # (journal, start offset)
        if label_err is None:
            report.base = paths.label.name
            if cur.exists:
                if cur.gen == meta["journal_gen"]:
                    chain.append((cur, meta["journal_offset"]))
                elif cur.gen == meta["journal_next_gen"] or not cur.header_ok:
                    chain.append((cur, 0))
                    if not cur.header_ok:
                        report.repaired.append(f"{cur.path.name}: header unreadable; its records are applied "
                                               "(demonstration uids keep them from doubling)")
                else:
                    report.skipped.append(f"{cur.path.name}: generation {cur.gen} does not follow {paths.label.name}; "
                                          "not applied")
        else:
            try:
                state, meta = read_checkpoint(paths.prev)
            except (StoreError, FileNotFoundError) as exc:
                raise StoreDamagedError(
                    f"{paths.label}: cannot recover: the label file is damaged ({label_err}) and there is no intact "
                    f"previous checkpoint ({paths.prev.name}: {exc}); restore {paths.label.name} from a backup",
                    paths.label) from exc
            report.base = paths.prev.name
            jp = _scan(paths.journal_prev)
            follows_prev = True
            if jp.exists:
                if jp.gen == meta["journal_gen"]:
                    chain.append((jp, meta["journal_offset"]))
                elif jp.gen == meta["journal_next_gen"] or not jp.header_ok:
                    chain.append((jp, 0))
                else:
                    follows_prev = False
                    report.skipped.append(f"{jp.path.name}: generation {jp.gen} does not follow {paths.prev.name}; "
                                          "not applied")
            if cur.exists:
                last = jp if jp.exists and follows_prev else None
                if last is not None and cur.gen == last.gen:
                    chain.append((cur, last.end))  # the same journal (a crash inside a checkpoint)
                elif (last is not None and cur.prev == last.gen) or cur.gen == meta["journal_next_gen"] \
                        or cur.prev is None or not cur.header_ok:
                    chain.append((cur, 0))
                    if cur.prev is None or not cur.header_ok:
                        report.repaired.append(f"{cur.path.name}: its header does not record what it follows; "
                                               "its records are applied (demonstration uids keep them from doubling)")
                else:
                    report.skipped.append(f"{cur.path.name}: generation {cur.gen} does not follow "
                                          f"{paths.journal_prev.name}; not applied")
        for sc, start in chain:
            report.applied[str(sc.path)] = _apply(state, sc.records, start)
            report.repaired += sc.repaired
            report.skipped += sc.skipped
        # keep copies, then write the rebuilt store
        stamp = time.strftime("%Y%m%dT%H%M%S")
        if label_err is not None and paths.label.exists():
            dst = paths.label.with_name(f"{paths.label.name}.damaged-{stamp}")
            os.replace(paths.label, dst)
            report.kept.append(dst.name)
        for sc, _ in chain:
            if sc.damaged and sc.path.exists():
                dst = sc.path.with_name(f"{sc.path.name}.damaged-{stamp}")
                shutil.copyfile(sc.path, dst)
                report.kept.append(dst.name)
        fsync_path(paths.label.parent)
        nxt = new_gen()
        write_checkpoint(paths, state, "", 0, nxt, keep_prev=False)
        create_journal(paths.journal, nxt, SCHEMA_VERSION, "")
        keep_previous(paths)  # the rebuilt checkpoint and its (empty) journal are the new fallback
        report.demonstration_versions = len(state.demos)
        return report
    finally:
        lock.close()
