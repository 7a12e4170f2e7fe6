"""Recovering a damaged store: ``recover_store("S.h5")`` (CLI: ``annotator recover S.h5``).

What it uses, in order: the label file ``S.h5`` if it verifies, else the previous checkpoint
``S.h5.prev`` plus the journal that followed it (``S.h5.journal.prev``); then the current
journal. When neither checkpoint is intact (a store never checkpointed since it was created, or
a double fault), it rebuilds from the journals alone, with the frames they do not define rebuilt
from the frames directory's checksummed cloud files (listed: what such a frame had before the
journals began was only in the lost label files). Journal lines that fail their checksum are repaired when exactly one flipped bit
explains the damage (CRC-32 pins it down), otherwise skipped and listed. Nothing is deleted:
the damaged label file is renamed to ``S.h5.damaged-STAMP`` and damaged journals are copied
to ``S.h5.journal.damaged-STAMP`` before the rebuilt checkpoint and a fresh journal replace them.
The rebuilt checkpoint and its journal are then kept as ``S.h5.prev`` / ``S.h5.journal.prev``
as copies, not hard links, so a second fault in ``S.h5`` cannot reach its fallback.
A healthy store is left untouched.
"""

from __future__ import annotations

import os
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

from annotator.atomic import fsync_path
from annotator.errors import NewerSchemaError, StoreDamagedError, StoreError
from annotator.store.journal import create_journal, decode_line, repair_line
from annotator.store.layout import (SCHEMA_VERSION, StorePaths, frame_record_from_cloud, keep_copies, new_gen,
                                    read_checkpoint, write_checkpoint)
from annotator.store.records import cloudless_frame_record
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


def _read_base(path: Path) -> tuple[StoreState | None, dict | None, Exception | None]:
    """(state, meta, None) for a checkpoint that reads, else (None, None, why). A file written by a
    newer annotator is not damage: NewerSchemaError propagates and nothing is rewritten."""
    try:
        state, meta = read_checkpoint(path)
    except NewerSchemaError:
        raise
    except StoreError as exc:  # damaged, unreadable, missing, or not HDF5 any more (a zeroed header)
        return None, None, exc.with_traceback(None)  # its frames hold the file's bytes
    return state, meta, None


def _journal_only(paths: StorePaths, cur: _Scan, report: RecoveryReport) -> list[tuple[_Scan, int]]:
    """The journals to rebuild from when no checkpoint is intact: the previous journal, then the
    current one (past the previous one's end when they are the same generation)."""
    jp = _scan(paths.journal_prev)
    chain: list[tuple[_Scan, int]] = []
    usable = [sc for sc in (jp, cur) if sc.exists and (sc.header_ok or sc.records)]
    if not usable:
        return chain
    if jp in usable:
        chain.append((jp, 0))
    if cur in usable:
        chain.append((cur, jp.end if jp in usable and cur.header_ok and cur.gen == jp.gen else 0))
    names = " + ".join(sc.path.name for sc, _ in chain)
    report.base = f"the journal alone ({names}; no intact checkpoint)"
    return chain


def _records(recs: list[tuple[int, dict]], start: int) -> Iterator[dict]:
    for off, r in recs:
        if off >= start:
            yield from (r.get("records") or []) if r.get("k") == "batch" else [r]


def _complete_from_frames(paths: StorePaths, state: StoreState, chain: list[tuple[_Scan, int]],
                          report: RecoveryReport) -> None:
    """After a journal-only rebuild: frames the journals do not define are rebuilt from their
    checksummed cloud files (or re-created without a cloud), and each is listed as NOT RECOVERED
    history: it was added before the surviving journals began, so what it had before them was
    only in the damaged label files. A frame the journals define was added after they began, so
    they hold everything about it."""
    in_journals = {r["frame_id"] for sc, start in chain for r in _records(sc.records, start) if r.get("k") == "frame"}
    rebuilt: dict[str, dict] = {}
    for f in sorted(paths.frames.glob("*.h5")) if paths.frames.is_dir() else []:
        try:
            rec = frame_record_from_cloud(f)
        except (StoreError, OSError) as exc:
            report.skipped.append(f"{paths.frames.name}/{f.name}: not used ({exc})")
            continue
        if rec["frame_id"] not in state.frames and rec["frame_id"] not in rebuilt:
            rebuilt[rec["frame_id"]] = rec
    referenced = {d.frame_id for d in state.demos} | {k[0] for k in state.rois} | {k[0] for k in state.refs} \
        | {k[0] for by_roi in state.preds.values() for k in by_roi}
    for fid in sorted(referenced - set(state.frames) - set(rebuilt)):
        rebuilt[fid] = cloudless_frame_record(fid, "", 0.0, "", "")
    if not rebuilt:
        return
    journal_frames = dict(state.frames)
    state.frames.clear()
    state.infos.clear()
    for rec in sorted(rebuilt.values(), key=lambda r: (r["added_at"], r["frame_id"])) + list(journal_frames.values()):
        state.apply(rec)
    for fid, rec in rebuilt.items():
        where = f"from its cloud file {paths.frames.name}/{rec['cloud_file']}" if rec["has_cloud"] else \
            "without a cloud (its record and cloud file are gone; only its labels name it)"
        report.repaired.append(f"frame {fid}: rebuilt {where}")
        if fid not in in_journals:
            report.skipped.append(f"frame {fid}: added before the surviving journals, so its ROIs and labels from "
                                  "before them were only in the damaged label files (restore one from a backup and "
                                  "merge it to get them back)")


def recover_store(path: str | os.PathLike, *, lock_timeout: float = DEFAULT_LOCK_TIMEOUT_S) -> RecoveryReport:
    """Rebuild a damaged store at ``path`` in place (see the module docstring). Holds the write
    lock throughout. Raises StoreDamagedError when neither a checkpoint nor a journal is left."""
    paths = StorePaths(path)
    if not any(p.exists() for p in (paths.label, paths.prev, paths.journal, paths.journal_prev)):
        raise StoreError(f"{paths.label}: no such store (and no previous checkpoint {paths.prev.name} or journal)")
    report = RecoveryReport(str(paths.label))
    lock = WriteLock(paths.lock, str(path), lock_timeout)
    lock.acquire()
    try:
        state, meta, label_err = _read_base(paths.label)
        cur = _scan(paths.journal)
        if label_err is None and not cur.damaged:
            report.healthy = True
            return report
        chain: list[tuple[_Scan, int]] = []  # (journal, start offset)
        prev_err: Exception | None = None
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
            state, meta, prev_err = _read_base(paths.prev)
        if label_err is not None and prev_err is None:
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
        elif label_err is not None:
            chain = _journal_only(paths, cur, report)
            if not chain:
                raise StoreDamagedError(
                    f"{paths.label}: cannot recover: the label file is damaged ({label_err}), there is no intact "
                    f"previous checkpoint ({paths.prev.name}: {prev_err}) and no journal to rebuild from; restore "
                    f"{paths.label.name} from a backup", paths.label)
            state = StoreState()
        for sc, start in chain:
            report.applied[str(sc.path)] = _apply(state, sc.records, start)
            report.repaired += sc.repaired
            report.skipped += sc.skipped
        if label_err is not None and prev_err is not None:
            _complete_from_frames(paths, state, chain, report)
        # keep copies, then write the rebuilt store
        stamp = time.strftime("%Y%m%dT%H%M%S")
        for err, p in ((label_err, paths.label), (prev_err, paths.prev)):
            if err is not None and p.exists():
                dst = p.with_name(f"{p.name}.damaged-{stamp}")
                os.replace(p, dst)
                report.kept.append(dst.name)
        for sc, _ in chain:
            if sc.damaged and sc.path.exists():
                dst = sc.path.with_name(f"{sc.path.name}.damaged-{stamp}")
                shutil.copyfile(sc.path, dst)
                report.kept.append(dst.name)
        fsync_path(paths.label.parent)
        nxt = new_gen()
        report.demonstration_versions = len(state.demos)
        write_checkpoint(paths, state, "", 0, nxt, keep_prev=False)
        del state, chain  # what follows reads the files back
        create_journal(paths.journal, nxt, SCHEMA_VERSION, "")
        keep_copies(paths)  # the rebuilt checkpoint and its (empty) journal are the new fallback
        return report
    finally:
        lock.close()
