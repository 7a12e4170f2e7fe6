"""LabelStore: the durable, concurrent label store (see docs/store.md for the design).

A store at ``S.h5`` is a label file replaced only atomically at checkpoints, an fsynced
append-only journal of what was added since, and one immutable file per frame cloud. Every add
returns only once its journal line is on disk; opening replays the journal onto the label file.
Each write transaction holds an exclusive flock on ``S.h5.lock``; one internal lock makes an
instance safe to share between threads.
"""

from __future__ import annotations

import math
import os
import shutil
import threading
import time
import uuid
import warnings
from contextlib import contextmanager
from pathlib import Path
from typing import Iterable, Iterator


from annotator.atomic import commit_tmp, fsync_path
from annotator.clouds.frame import Frame
from annotator.errors import AnnotatorError, StoreDamagedError, StoreError
from annotator.geometry import CuttingPlane
from annotator.store.journal import append_lines, create_journal, decode_line, encode_line, read_journal
from annotator.store.layout import (
    SCHEMA_VERSION,
    StorePaths,
    frame_digest,
    new_gen,
    read_checkpoint,
    read_cloud,
    write_checkpoint,
    write_cloud,
)
from annotator.store.lock import DEFAULT_LOCK_TIMEOUT_S, WriteLock
from annotator.store.records import (
    PLANELESS_STATUSES,
    Demonstration,
    FrameInfo,
    Prediction,
    PredictionIn,
    Reference,
    Roi,
    check_id,
    check_plane,
    check_round,
    check_status,
    check_text,
    check_vec3,
    cloudless_frame_record,
    demo_from_dict,
    demo_to_dict,
    pred_to_dict,
)
from annotator._version import __version__
from annotator.store.state import StoreState

__all__ = ["LabelStore", "DEFAULT_CHECKPOINT_EVERY"]

#: Journal records after which a write transaction folds the journal into the label file.
DEFAULT_CHECKPOINT_EVERY = 1000


def _label_ident(path: Path) -> tuple[int, int, int, int] | None:
    try:
        st = os.stat(path)
    except FileNotFoundError:
        return None
    return (st.st_dev, st.st_ino, st.st_mtime_ns, st.st_size)


def _tool_version() -> str:
    return __version__


class LabelStore:
    """The label store at ``path`` (created if missing unless ``readonly``).

    ``readonly=True`` never writes anything (no lock file, no checkpoint, no repair).
    ``lock_timeout`` (s): how long a write waits for another process's transaction before it
    raises StoreLockedError. ``checkpoint_every``: journal records between checkpoints.
    """

    def __init__(
        self,
        path: str | os.PathLike,
        readonly: bool = False,
        *,
        lock_timeout: float = DEFAULT_LOCK_TIMEOUT_S,
        checkpoint_every: int = DEFAULT_CHECKPOINT_EVERY,
    ) -> None:
        self.paths = StorePaths(path)
        self.path = self.paths.label
        self.readonly = bool(readonly)
        self.checkpoint_every = max(1, int(checkpoint_every))
        self._mutex = threading.RLock()
        self._lock = None if self.readonly else WriteLock(self.paths.lock, str(path), lock_timeout)
        self._depth = 0
        self._batch: list[dict] | None = None
        self._batch_files: list[Path] = []
        self._closed = False
        self._state = StoreState()
        self._meta: dict = {}
        self._label_id: tuple | None = None
        self._journal_id: tuple[int, int] | None = None
        self._journal_gen: str | None = None
        self._journal_end = 0
        self._journal_records = 0
        self._journal_damage: list[tuple[int, int]] = []  # (offset, length) of journal lines not applied
        self._problems: list[str] = []
        if self.readonly:
            if not self.path.exists():
                raise StoreError(f"{self.path}: no such store")
            self._load_full()
        else:
            if not self.path.parent.is_dir():
                raise StoreError(f"{self.path}: directory {self.path.parent} does not exist")
            try:
                if self.path.exists() and self.paths.journal.exists():
                    self._load_full()  # no lock needed to read: a long writer elsewhere does not block opening
                    self._refuse_if_damaged()
                if self._journal_id is None or self._meta.get("migrated_from") is not None:
                    with self._write():  # create, migrate or start the journal
                        pass
            except BaseException:
                self._lock.close()
                raise

    # ------------------------------------------------------------------ lifecycle

    def __enter__(self) -> "LabelStore":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __repr__(self) -> str:
        mode = "readonly" if self.readonly else "rw"
        return f"LabelStore({str(self.path)!r}, {mode}, {len(self._state.frames)} frames, {len(self._state.demos)} demonstration versions)"

    def close(self) -> None:
        """Checkpoint (when the journal holds records, whoever wrote them) and close. A checkpoint
        that fails, e.g. because another process keeps the lock past ``lock_timeout``, is skipped
        with a warning: the journal already holds everything."""
        with self._mutex:
            if self._closed:
                return
            try:
                if not self.readonly and self._journal_records > 0:
                    try:
                        self.checkpoint()
                    except (AnnotatorError, OSError) as exc:  # the journal already holds everything
                        warnings.warn(f"{self.path}: checkpoint on close skipped: {exc}", RuntimeWarning, stacklevel=2)
            finally:
                self._closed = True
                if self._lock is not None:
                    self._lock.close()

    def _check_open(self) -> None:
        if self._closed:
            raise StoreError(f"{self.path}: the store is closed")

    # ------------------------------------------------------------------ loading and refresh

    def _load_full(self) -> None:
        """Read the label file and replay its journal; retried while a checkpoint replaces them."""
        p = self.paths
        for _ in range(50):
            before = _label_ident(p.label)
            if before is None:
                raise StoreError(f"{p.label}: the label file is missing")
            try:
                state, meta = read_checkpoint(p.label)
            except StoreDamagedError as exc:
                raise StoreDamagedError(f"{exc}. Nothing was changed. {self._recovery_hint()}", p.label,
                                        self._recovery_command()) from exc
            try:
                jr = read_journal(p.journal, 0)
            except StoreDamagedError as exc:
                raise StoreDamagedError(f"{exc}. Nothing was changed. {self._recovery_hint(journal=True)}", p.journal,
                                        self._recovery_command()) from exc
            if _label_ident(p.label) != before:
                continue
            if jr.gen is None:
                records = []
            elif jr.gen == meta["journal_gen"]:
                records = [r for r, o in zip(jr.records, jr.offsets) if o >= meta["journal_offset"]]
            elif jr.gen == meta["journal_next_gen"]:
                records = jr.records
            else:
                time.sleep(0.01)
                if _label_ident(p.label) != before:
                    continue
                raise StoreError(
                    f"{p.journal} does not belong to {p.label} (journal generation {jr.gen}, the label file "
                    f"expects {meta['journal_next_gen'] or 'none'}): was one of them copied or restored alone? "
                    "Move the journal aside to open the store without it"
                )
            for rec in records:
                state.apply(rec)
            self._state = state
            self._meta = meta
            self._label_id = before
            self._journal_id = jr.ident
            self._journal_gen = jr.gen
            self._journal_end = jr.end
            self._journal_records = len(records)
            self._journal_damage = list(jr.damaged)
            self._problems = [f"{p.journal}: a damaged record at byte {o} ({n} bytes) was not applied"
                              for o, n in jr.damaged]
            self._check_tail(jr)
            return
        raise StoreError(f"{p.label}: the store kept changing while it was being read")

    def _refresh_nolock(self) -> bool:
        """Catch up with other processes' writes. Returns True when anything changed."""
        p = self.paths
        ident = _label_ident(p.label)
        if ident is None:
            raise StoreError(f"{p.label}: the label file disappeared")
        if ident != self._label_id or self._journal_id is None:
            if ident == self._label_id and not p.journal.exists():
                return False
            self._load_full()
            return True
        try:
            jr = read_journal(p.journal, self._journal_end, expect_ident=self._journal_id)
        except FileNotFoundError:
            self._load_full()
            return True
        for rec in jr.records:
            self._state.apply(rec)
        self._journal_end = jr.end
        self._journal_records += len(jr.records)
        if jr.damaged:
            self._journal_damage += jr.damaged
            self._problems += [f"{p.journal}: a damaged record at byte {o} ({n} bytes) was not applied" for o, n in jr.damaged]
        return bool(jr.records)

    def refresh(self) -> bool:
        """Pick up what other processes wrote (cheap when nothing changed: two stats).

        Returns True when the store changed.
        """
        with self._mutex:
            self._check_open()
            return self._refresh_nolock()

    @property
    def problems(self) -> tuple[str, ...]:
        """What the last read found wrong and did not apply (damaged journal records, an
        incomplete last record); empty for a healthy store. Each one was also warned about."""
        with self._mutex:
            return tuple(self._problems)

    def _recovery_command(self) -> str:
        return f"annotator recover {self.path}"

    def _recovery_hint(self, journal: bool = False) -> str:
        p = self.paths
        cmd = self._recovery_command()
        if journal:
            return (f"Run {cmd} (Python: annotator.store.recover_store): it undoes single flipped bits, lists every "
                    "record it cannot repair, and keeps a copy of the damaged journal")
        if p.prev.exists():
            return (f"Recover it from the previous checkpoint {p.prev.name} and the journal with: {cmd} "
                    "(Python: annotator.store.recover_store); the damaged file is kept")
        return (f"No previous checkpoint ({p.prev.name}) is kept for it: rebuild the store from its journal and "
                f"frame files with: {cmd} (it lists anything it cannot bring back), or restore {p.label.name} from a "
                "backup")

    def _refuse_if_damaged(self) -> None:
        """Writers stop at a damaged journal: a checkpoint would rewrite it without the damaged
        records. Readers get the warnings and ``problems``."""
        if self._journal_damage:
            where = ", ".join(f"byte {o}" for o, _ in self._journal_damage[:5])
            more = f" and {len(self._journal_damage) - 5} more" if len(self._journal_damage) > 5 else ""
            raise StoreDamagedError(
                f"{self.paths.journal}: {len(self._journal_damage)} damaged journal record(s) (at {where}{more}) cannot "
                f"be applied, so the store will not write (a checkpoint would drop them). It still opens read-only. "
                f"{self._recovery_hint(journal=True)}", self.paths.journal, self._recovery_command())

    def _writer_active(self) -> bool:
        """Whether another process holds the write lock now (a reader's view; never creates the lock file)."""
        import fcntl

        try:
            fd = os.open(self.paths.lock, os.O_RDONLY)
        except OSError:
            return False
        try:
            fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
            fcntl.flock(fd, fcntl.LOCK_UN)
            return False
        except BlockingIOError:
            return True
        finally:
            os.close(fd)

    def _check_tail(self, jr) -> None:
        """Report an incomplete last journal line that is not a write in progress (no writer holds
        the lock and the file did not grow). Under our own lock the writer handles it instead."""
        if jr.size <= jr.end or (self._lock is not None and self._lock.held):
            return
        if self._writer_active():
            return
        try:
            if os.stat(self.paths.journal).st_size != jr.size:
                return
        except FileNotFoundError:
            return
        msg = (f"{self.paths.journal}: an incomplete last record ({jr.size - jr.end} bytes at byte {jr.end}) is not "
               "applied: a write cut short by a crash (never acknowledged), or damage; the next writer keeps a copy")
        self._problems.append(msg)
        warnings.warn(msg, RuntimeWarning, stacklevel=4)

    def _settle_tail_locked(self) -> None:
        """Under the write lock: the journal's bytes past the last complete line are a crashed
        write (or damage). A complete record missing only its newline is kept (the newline is
        added); anything else is copied to ``S.h5.journal.torn-OFFSET`` and reported before the
        next append truncates it."""
        p = self.paths
        try:
            size = os.stat(p.journal).st_size
        except FileNotFoundError:
            return
        if size <= self._journal_end or self._journal_id is None:
            return
        with open(p.journal, "rb") as fh:
            fh.seek(self._journal_end)
            tail = fh.read(size - self._journal_end)
        if b"\n" in tail:  # a writer got further than our last read: read on first
            return
        rec = decode_line(tail)
        if rec is not None and rec.get("k") != "header":
            self._journal_end = append_lines(p.journal, b"\n", self._journal_id, truncate_to=None)
            self._state.apply(rec)
            self._journal_records += 1
            warnings.warn(f"{p.journal}: the last record had lost its newline; kept it and added the newline",
                          RuntimeWarning, stacklevel=4)
            return
        if len(tail) > 1 and decode_line(tail[:-1]) is not None:  # the newline itself was damaged
            self._journal_damage.append((self._journal_end, len(tail)))
            self._problems.append(f"{p.journal}: the last record's newline is damaged (byte {size - 1})")
            return
        copy = p.journal.with_name(f"{p.journal.name}.torn-{self._journal_end}")
        with open(copy, "wb") as fh:
            fh.write(tail)
            fh.flush()
            os.fsync(fh.fileno())
        fsync_path(copy.parent)
        warnings.warn(f"{p.journal}: dropped an incomplete last record ({len(tail)} bytes at byte {self._journal_end}: "
                      f"a write cut short by a crash, never acknowledged, or damage); a copy is kept as {copy.name}",
                      RuntimeWarning, stacklevel=4)

    def _sync_locked(self) -> None:
        """Under the write lock: create, catch up, migrate, and make sure the journal exists."""
        p = self.paths
        if not p.label.exists():
            if p.journal.exists():
                raise StoreError(f"{p.journal} exists without its label file {p.label}; move it aside or restore {p.label.name}")
            write_checkpoint(p, StoreState(), "", 0, new_gen())
            self._load_full()
        else:
            self._refresh_nolock()
            self._settle_tail_locked()
        self._refuse_if_damaged()
        if self._meta.get("migrated_from") is not None:
            old = self._meta["migrated_from"]
            backup = p.label.with_name(f"{p.label.name}.v{old}.bak")
            shutil.copy2(p.label, backup)
            fsync_path(backup.parent)
            warnings.warn(f"{p.label}: migrated from schema {old} to {SCHEMA_VERSION}; the original is kept as {backup.name}",
                          RuntimeWarning, stacklevel=3)
            self._checkpoint_locked()
        if self._journal_id is None:
            self._journal_end, self._journal_id = create_journal(p.journal, self._meta["journal_next_gen"], SCHEMA_VERSION,
                                                                 self._meta.get("journal_gen") or "")
            self._journal_gen = self._meta["journal_next_gen"]

    # ------------------------------------------------------------------ write transactions

    @contextmanager
    def _write(self) -> Iterator[None]:
        with self._mutex:
            self._check_open()
            if self.readonly:
                raise StoreError(f"{self.path}: the store was opened read-only")
            outer = self._depth == 0
            if outer:
                self._lock.acquire()
                try:
                    self._sync_locked()
                except OSError as exc:
                    self._lock.release()
                    raise StoreError(f"{self.path}: cannot prepare the store for writing: {exc}") from exc
                except BaseException:
                    self._lock.release()
                    raise
            self._depth += 1
            try:
                yield
            except OSError as exc:
                raise StoreError(f"{self.path}: write failed: {exc}") from exc
            finally:
                self._depth -= 1
                if outer:
                    try:
                        if self._journal_records >= self.checkpoint_every:
                            try:
                                self._checkpoint_locked()
                            except (OSError, AnnotatorError) as exc:  # the journal holds everything
                                warnings.warn(f"{self.path}: checkpoint failed ({exc}); will retry", RuntimeWarning, stacklevel=3)
                    finally:
                        self._lock.release()

    @contextmanager
    def batch(self) -> Iterator["LabelStore"]:
        """Hold the write lock for several adds and commit them as ONE journal record: all or
        nothing, durable when the block exits (not per add); an exception inside discards them."""
        with self._write():
            if self._batch is not None:
                yield self
                return
            self._batch, self._batch_files = [], []
            try:
                yield self
                if self._batch:
                    self._append(self._batch)
            except BaseException:
                self._discard(self._batch_files)
                raise
            finally:
                self._batch, self._batch_files = None, []

    def _discard(self, files: list[Path]) -> None:
        for f in files:
            try:
                f.unlink()
            except FileNotFoundError:
                pass
        self._load_full()  # drop the in-memory effects of the discarded records

    def _append(self, recs: list[dict]) -> None:
        """Journal ``recs`` as one line (several go into one ``batch`` record: all or nothing) and fsync."""
        try:
            line = encode_line(recs[0] if len(recs) == 1 else {"k": "batch", "records": recs})
        except (UnicodeEncodeError, ValueError) as exc:  # validated before; a last guard: nothing written
            raise StoreError(f"{self.path}: cannot record this change: {exc}") from exc
        self._journal_end = append_lines(self.paths.journal, line, self._journal_id, truncate_to=self._journal_end)
        self._journal_records += len(recs)

    def _emit(self, rec: dict) -> None:
        """Record one change (inside _write): journal + fsync, then apply; or stage it in a batch."""
        if self._batch is not None:
            self._state.apply(rec)
            self._batch.append(rec)
            return
        self._append([rec])
        self._state.apply(rec)

    def _emit_many(self, recs: list[dict]) -> None:
        if not recs:
            return
        if self._batch is not None:
            for r in recs:
                self._emit(r)
            return
        self._append(recs)
        for r in recs:
            self._state.apply(r)

    def checkpoint(self) -> None:
        """Fold the journal into the label file now (atomic replace; the journal starts afresh)."""
        with self._write():
            if self._batch is not None:
                raise StoreError("checkpoint() inside batch()")
            self._checkpoint_locked()

    def _checkpoint_locked(self) -> None:
        """Write the label file and start a fresh journal. Refused over a damaged journal. A
        failure (a full disk) leaves the label file and the journal as they were: the journal
        stays authoritative, nothing is lost, and StoreError says so."""
        p = self.paths
        self._refuse_if_damaged()
        meta = {"schema_version": SCHEMA_VERSION, "journal_gen": self._journal_gen or "",
                "journal_offset": self._journal_end, "journal_next_gen": new_gen(), "migrated_from": None}
        try:
            write_checkpoint(p, self._state, meta["journal_gen"], meta["journal_offset"], meta["journal_next_gen"])
        except OSError as exc:
            raise StoreError(f"{p.label}: checkpoint not written ({exc.strerror or exc}); the journal keeps every "
                             "record and stays authoritative, nothing is lost") from exc
        try:
            self._journal_end, self._journal_id = create_journal(p.journal, meta["journal_next_gen"], SCHEMA_VERSION,
                                                                 meta["journal_gen"])
        except OSError as exc:  # the new label file holds everything; the old journal still chains to it
            self._label_id = None  # reload on the next access
            raise StoreError(f"{p.journal}: checkpoint written but a fresh journal could not be started "
                             f"({exc.strerror or exc}); the old journal stays in use, nothing is lost") from exc
        self._journal_gen = meta["journal_next_gen"]
        self._label_id = _label_ident(p.label)
        self._meta = meta  # what the label file now says (read_checkpoint would give the same)
        self._journal_records = 0

    # ------------------------------------------------------------------ frames

    def _next_frame_id(self) -> str:
        n = len(self._state.frames) + 1
        while f"f{n:06d}" in self._state.frames:
            n += 1
        return f"f{n:06d}"

    def _make_frames_dir(self) -> None:
        """Create ``S.frames/`` durably on first use (inside _write)."""
        if not self.paths.frames.is_dir():
            self.paths.frames.mkdir(exist_ok=True)
            fsync_path(self.paths.frames.parent)

    def add_frame(self, frame: Frame, frame_id: str | None = None, group: str = "", split: str = "") -> str:
        """Store a frame's cloud (immutable once written). ``group``: animal/scene id for
        leakage-free splits. Returns the frame id (``f000001``... when None)."""
        if not isinstance(frame, Frame):
            raise StoreError(f"frame must be an annotator.clouds.Frame, got {type(frame).__name__}")
        if frame_id is not None:
            check_id(frame_id, "frame_id")
        check_text(group, "group")
        check_text(split, "split")
        check_text(frame.source, "frame source")
        check_text(frame.camera_id, "frame camera_id")
        for k, v in frame.metadata.items():
            check_text(str(k), "frame metadata key")
            check_text(str(v), f"frame metadata {str(k)[:40]!r}")
        with self._write():
            fid = self._next_frame_id() if frame_id is None else frame_id
            if fid in self._state.frames:
                raise StoreError(f"frame_id {fid!r} is already in the store")
            p = self.paths
            self._make_frames_dir()
            name = p.cloud_name(fid)
            added_at = time.time()
            encoding = write_cloud(p.frames / name, frame, fid, {"group": group, "split": split})
            if self._batch is not None:
                self._batch_files.append(p.frames / name)
            self._emit({
                "k": "frame", "frame_id": fid, "has_cloud": True, "cloud_file": name, "encoding": encoding,
                "n_points": frame.n_points, "n_valid": frame.n_valid, "shape": list(frame.shape) if frame.shape else None,
                "camera_id": frame.camera_id, "source": frame.source, "group": group, "split": split,
                "metadata": {str(k): str(v) for k, v in frame.metadata.items()},
                "capture_time": frame.capture_time if frame.capture_time is not None and math.isfinite(frame.capture_time) else None,
                "added_at": added_at, "digest": frame_digest(frame),
            })
            return fid

    def copy_frame_from(self, src: "LabelStore", frame_id: str) -> None:
        """Copy frame ``frame_id`` of store ``src`` as it is: its record and its cloud file byte for
        byte (verified first). Used by merge; StoreError if the id is already here."""
        with src._mutex:
            rec = dict(src._frame(frame_id))
        if rec["has_cloud"]:
            read_cloud(src.paths.frames / rec["cloud_file"])  # never copy a damaged cloud
        with self._write():
            if frame_id in self._state.frames:
                raise StoreError(f"frame_id {frame_id!r} is already in the store")
            if rec["has_cloud"]:
                p = self.paths
                self._make_frames_dir()
                name = p.cloud_name(frame_id)
                tmp = p.frames / (name + ".tmp")
                shutil.copyfile(src.paths.frames / rec["cloud_file"], tmp)
                commit_tmp(tmp, p.frames / name)
                if self._batch is not None:
                    self._batch_files.append(p.frames / name)
                rec["cloud_file"] = name
            self._emit(rec)

    def add_cloudless_frame(self, frame_id: str, source: str = "", group: str = "", split: str = "") -> str:
        """A frame without a cloud (planes-only samples, e.g. imported label arrays)."""
        check_id(frame_id, "frame_id")
        for v, n in ((source, "source"), (group, "group"), (split, "split")):
            check_text(v, n)
        with self._write():
            if frame_id in self._state.frames:
                raise StoreError(f"frame_id {frame_id!r} is already in the store")
            self._emit(cloudless_frame_record(frame_id, source, time.time(), group, split))
            return frame_id

    def frame_ids(self) -> list[str]:
        """Frame ids in insertion order."""
        with self._mutex:
            return list(self._state.frames)

    def has_frame(self, frame_id: str) -> bool:
        with self._mutex:
            return frame_id in self._state.frames

    def _frame(self, frame_id: str) -> dict:
        rec = self._state.frames.get(frame_id)
        if rec is None:
            raise StoreError(f"unknown frame_id {frame_id!r}")
        return rec

    def frame_info(self, frame_id: str) -> FrameInfo:
        with self._mutex:
            self._frame(frame_id)
            return self._state.infos[frame_id]

    def frame_infos(self) -> list[FrameInfo]:
        with self._mutex:
            return list(self._state.infos.values())

    def load_frame(self, frame_id: str) -> Frame:
        """The frame's full cloud (StoreError for a cloud-less frame)."""
        with self._mutex:
            rec = self._frame(frame_id)
            if not rec["has_cloud"]:
                raise StoreError(f"frame {frame_id!r} has no cloud (a planes-only sample)")
            path = self.paths.frames / rec["cloud_file"]
        return read_cloud(path)

    # ------------------------------------------------------------------ ROIs and references

    def _roi(self, frame_id: str, roi_id: str) -> Roi:
        self._frame(frame_id)
        roi = self._state.rois.get((frame_id, roi_id))
        if roi is None:
            raise StoreError(f"unknown roi_id {roi_id!r} on frame {frame_id!r}")
        return roi

    def add_roi(self, frame_id: str, roi_id: str, center: object = (0.0, 0.0, 0.0), provenance: str = "") -> Roi:
        """Add (or move) a region of interest; ``center`` (3,) metres in the frame's camera frame;
        ``provenance`` who placed it (``model:NAME`` for a detector's; "" for a person or an import)."""
        check_id(roi_id, "roi_id")
        c = check_vec3(center, "center")
        prov = check_text(provenance, "provenance")
        with self._write():
            self._frame(frame_id)
            rec = {"k": "roi", "frame_id": frame_id, "roi_id": roi_id, "center": c.tolist()}
            if prov:  # only then: a store without detector ROIs stays as older versions wrote it
                rec["provenance"] = prov
            self._emit(rec)
            return self._state.rois[(frame_id, roi_id)]

    def rois(self, frame_id: str | None = None) -> list[Roi]:
        with self._mutex:
            if frame_id is not None:
                self._frame(frame_id)
                return list(self._state.rois_of.get(frame_id, {}).values())  # an index: O(ROIs of the frame)
            return list(self._state.rois.values())

    def delete_roi(self, frame_id: str, roi_id: str) -> None:
        """Remove an ROI. Refused while it has labels that are not deleted (labels are kept)."""
        with self._write():
            self._roi(frame_id, roi_id)
            live = [d for d in self._latest_iter() if d.frame_id == frame_id and d.roi_id == roi_id and d.status != "deleted"]
            if live:
                who = sorted({f"{d.annotator} round {d.round}" for d in live})
                raise StoreError(f"roi {roi_id!r} on frame {frame_id!r} has labels ({', '.join(who)}); delete them first")
            self._emit({"k": "roi_del", "frame_id": frame_id, "roi_id": roi_id})

    def add_reference(self, frame_id: str, roi_id: str, plane: CuttingPlane) -> Reference:
        """Store the reference (ground-truth) plane of an ROI; a later one replaces it."""
        if not isinstance(plane, CuttingPlane):
            try:
                plane = CuttingPlane.from_array(plane)
            except (TypeError, ValueError) as exc:
                raise StoreError(f"reference plane: {exc}") from exc
        with self._write():
            self._roi(frame_id, roi_id)
            self._emit({"k": "ref", "frame_id": frame_id, "roi_id": roi_id, "p0": plane.p0.tolist(), "nz": plane.nz.tolist()})
            return self._state.refs[(frame_id, roi_id)]

    def references(self, frame_id: str | None = None) -> list[Reference]:
        with self._mutex:
            return [r for r in self._state.refs.values() if frame_id is None or r.frame_id == frame_id]

    # ------------------------------------------------------------------ demonstrations

    def add_demonstration(
        self,
        frame_id: str,
        roi_id: str,
        p0: object,
        nz: object,
        annotator: str,
        round: int,
        status: str = "ok",
        comment: str = "",
        provenance: str = "",
    ) -> Demonstration:
        """Append a version of the label (frame, roi, annotator, round); durable on return.

        ``p0`` m and ``nz`` (normalised here) in the frame's camera frame; both may be None for
        ``skip`` and ``deleted``. Bad input raises StoreError naming the field; nothing is written.
        """
        status = check_status(status)
        check_id(annotator, "annotator")
        rnd = check_round(round)
        check_text(comment, "comment")
        check_text(provenance, "provenance")
        if p0 is None and nz is None and status in PLANELESS_STATUSES:
            p0v = nzv = None
        else:
            if p0 is None or nz is None:
                raise StoreError(f"status {status!r} needs a plane: p0 and nz are required")
            plane = check_plane(p0, nz)
            p0v, nzv = plane.p0.tolist(), plane.nz.tolist()
        rec = {
            "k": "demo", "frame_id": frame_id, "roi_id": roi_id, "annotator": annotator, "round": rnd,
            "p0": p0v, "nz": nzv, "status": status, "comment": comment, "created_at": time.time(),
            "tool_version": _tool_version(), "provenance": provenance, "uid": uuid.uuid4().hex,
        }
        with self._write():
            self._roi(frame_id, roi_id)
            self._emit(rec)
            return self._state.demos[-1] if self._state.demos[-1].uid == rec["uid"] else demo_from_dict(rec)

    _copy_frame = copy_frame_from  # the old private name

    def import_demonstration(self, d: Demonstration) -> bool:
        """Add an existing version as it is, uid and times kept (merge/import); False if its uid
        is already present. StoreError for an unknown frame or ROI."""
        with self._write():
            if d.uid in self._state.demo_uids:
                return False
            self._roi(d.frame_id, d.roi_id)
            self._emit(demo_to_dict(d))
            return True

    def import_prediction(self, p: Prediction) -> None:
        """Add an existing prediction as it is (merge), keeping its created_at."""
        with self._write():
            self._roi(p.frame_id, p.roi_id)
            self._emit(pred_to_dict(p))

    _import_demonstration = import_demonstration  # the old private names
    _import_prediction = import_prediction

    def _latest_iter(self) -> Iterable[Demonstration]:
        s = self._state
        return (s.demos[idx[-1]] for idx in s.by_key.values())

    def demonstrations(
        self,
        annotator: str | None = None,
        round: int | None = None,
        latest: bool = True,
        frame_id: str | None = None,
        include_deleted: bool = False,
        roi_id: str | None = None,
    ) -> list[Demonstration]:
        """Demonstrations, filtered. ``latest``: the last version per (frame, roi, annotator,
        round), hiding labels whose latest is ``deleted`` unless ``include_deleted``;
        otherwise every version in append order."""
        with self._mutex:
            src = self._latest_iter() if latest else iter(self._state.demos)
            return [
                d for d in src
                if (annotator is None or d.annotator == annotator)
                and (round is None or d.round == round)
                and (frame_id is None or d.frame_id == frame_id)
                and (roi_id is None or d.roi_id == roi_id)
                and (include_deleted or d.status != "deleted")
            ]

    def history(self, frame_id: str, roi_id: str, annotator: str, round: int) -> list[Demonstration]:
        """Every version of one label, oldest first ([] if never labelled)."""
        with self._mutex:
            s = self._state
            return [s.demos[i] for i in s.by_key.get((frame_id, roi_id, annotator, int(round)), [])]

    def latest(self, frame_id: str, roi_id: str, annotator: str, round: int) -> Demonstration | None:
        """The latest version of one label (None if never labelled; may have status deleted)."""
        with self._mutex:
            return self._state.latest((frame_id, roi_id, annotator, int(round)))

    def annotators(self) -> list[str]:
        with self._mutex:
            return sorted({k[2] for k in self._state.by_key})

    def rounds(self, annotator: str | None = None) -> list[int]:
        with self._mutex:
            return sorted({k[3] for k in self._state.by_key if annotator is None or k[2] == annotator})

    # ------------------------------------------------------------------ predictions

    def add_predictions(self, model_id: str, rows: Iterable[PredictionIn]) -> list[Prediction]:
        """Store a model's predictions, all or nothing, durable on return. A later prediction of
        the same model for the same (frame, roi) replaces the earlier one."""
        check_id(model_id, "model_id")
        recs = []
        now = time.time()
        for i, r in enumerate(rows):
            if not isinstance(r, PredictionIn):
                raise StoreError(f"predictions row {i}: expected PredictionIn, got {type(r).__name__}")
            try:
                plane = check_plane(r.p0, r.nz)
                ms = math.nan if r.inference_ms is None else float(r.inference_ms)
                if not (math.isnan(ms) or (math.isfinite(ms) and ms >= 0)):
                    raise StoreError(f"inference_ms must be >= 0, got {r.inference_ms!r}")
                cc = None if r.crop_center is None else check_vec3(r.crop_center, "crop_center").tolist()
            except (StoreError, TypeError, ValueError) as exc:
                raise StoreError(f"predictions row {i} ({r.frame_id!r}, {r.roi_id!r}): {exc}") from exc
            recs.append({
                "k": "pred", "model_id": model_id, "frame_id": r.frame_id, "roi_id": r.roi_id,
                "p0": plane.p0.tolist(), "nz": plane.nz.tolist(), "inference_ms": None if math.isnan(ms) else ms,
                "crop_center": cc, "created_at": now,
            })
        with self._write():
            for i, rec in enumerate(recs):
                try:
                    self._roi(rec["frame_id"], rec["roi_id"])
                except StoreError as exc:
                    raise StoreError(f"predictions row {i}: {exc}") from exc
            self._emit_many(recs)
            preds = self._state.preds.get(model_id, {})
            return [preds[(r["frame_id"], r["roi_id"])] for r in recs]

    def predictions(self, model_id: str) -> list[Prediction]:
        """The model's predictions ([] for a model with none)."""
        with self._mutex:
            return list(self._state.preds.get(model_id, {}).values())

    def model_ids(self) -> list[str]:
        with self._mutex:
            return list(self._state.preds)

    # ------------------------------------------------------------------ summary

    def summary(self) -> dict:
        """Counts for ``annotator info``: frames, rois, annotators and rounds, labelled/unlabelled
        ROIs per (annotator, round), statuses, models, journal state."""
        with self._mutex:
            s = self._state
            latest = [d for d in self._latest_iter()]
            n_rois = len(s.rois)
            per: dict[str, dict] = {}
            for d in latest:
                e = per.setdefault(f"{d.annotator} round {d.round}", {"annotator": d.annotator, "round": d.round,
                                                                     "labelled": 0, "ok": 0, "skip": 0, "unsure": 0, "deleted": 0})
                e[d.status] += 1
                if d.status != "deleted":
                    e["labelled"] += 1
            for e in per.values():
                e["unlabelled"] = n_rois - e["labelled"]
            splits: dict[str, int] = {}
            for info in s.infos.values():
                splits[info.split] = splits.get(info.split, 0) + 1
            return {
                "path": str(self.path),
                "schema_version": SCHEMA_VERSION,
                "frames": len(s.frames),
                "frames_with_cloud": sum(1 for r in s.frames.values() if r["has_cloud"]),
                "splits": splits,
                "rois": n_rois,
                "rois_without_label": len(set(s.rois) - {(d.frame_id, d.roi_id) for d in latest if d.status != "deleted"}),
                "references": len(s.refs),
                "demonstration_versions": len(s.demos),
                "labels": per,
                "models": {m: len(v) for m, v in s.preds.items()},
                "journal_records": self._journal_records,
            }
