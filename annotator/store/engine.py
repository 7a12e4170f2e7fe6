"""The durability engine under LabelStore (see docs/store.md for the design).

A store at ``S.h5`` is a label file replaced only atomically at checkpoints, an fsynced
append-only journal of what was added since, and one immutable file per frame cloud. Every
change returns only once its journal line is on disk; opening replays the journal onto the
label file. Each write transaction holds an exclusive flock on ``S.h5.lock``; one internal lock
makes an instance safe to share between threads. :class:`StoreEngine` owns all of that (loading,
catching up with other processes, damaged and torn journal records, migration, write
transactions and batches, checkpoints); the record API (:class:`annotator.store.LabelStore`)
builds on it and only validates, emits records (``_emit``) and reads the state (``_state``).
"""

from __future__ import annotations

import os
import shutil
import threading
import time
import warnings
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

from annotator.atomic import fsync_path
from annotator.errors import AnnotatorError, StoreDamagedError, StoreError
from annotator.store.journal import append_lines, create_journal, decode_line, encode_line, read_journal
from annotator.store.layout import SCHEMA_VERSION, StorePaths, keep_copies, new_gen, read_checkpoint, write_checkpoint
from annotator.store.lock import DEFAULT_LOCK_TIMEOUT_S, WriteLock
from annotator.store.state import StoreState

__all__ = ["DEFAULT_CHECKPOINT_EVERY", "StoreEngine"]

#: Journal records after which a write transaction folds the journal into the label file.
DEFAULT_CHECKPOINT_EVERY = 1000


def _label_ident(path: Path) -> tuple[int, int, int, int] | None:
    try:
        st = os.stat(path)
    except FileNotFoundError:
        return None
    return (st.st_dev, st.st_ino, st.st_mtime_ns, st.st_size)



class StoreEngine:
    """The durable, concurrent store at ``path`` (created if missing unless ``readonly``); the
    base of :class:`annotator.store.LabelStore`, whose docstring gives the arguments.

    What the record API uses: ``_state`` (the :class:`StoreState` replayed so far), ``_mutex``
    (held for every read), ``_write()`` (a write transaction), ``_emit`` / ``_emit_many``
    (journal and apply records inside one), ``_batch`` (the records of an open ``batch``, None
    outside one) with ``_batch_files`` (the cloud files it removes again if it fails), and
    ``_make_frames_dir``.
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

    def __enter__(self) -> "StoreEngine":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __repr__(self) -> str:
        mode = "readonly" if self.readonly else "rw"
        return f"{type(self).__name__}({str(self.path)!r}, {mode}, {len(self._state.frames)} frames, {len(self._state.demos)} demonstration versions)"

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
                    self._keep_a_fallback()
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

    def _keep_a_fallback(self) -> None:
        """Before the first write to a store that has no ``S.h5.prev`` (a copied store, e.g. the
        committed sample), keep copies of its label file and journal as the fallback, so that
        one flipped bit of ``S.h5`` before its next checkpoint does not lose what only it held."""
        p = self.paths
        if p.prev.exists() or not p.label.exists() or not p.journal.exists():
            return
        try:
            keep_copies(p)
        except (StoreError, OSError) as exc:  # the write goes on: its journal line is durable either way
            warnings.warn(f"{p.label}: no fallback {p.prev.name} kept: {exc}", RuntimeWarning, stacklevel=4)

    @contextmanager
    def batch(self) -> Iterator["StoreEngine"]:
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

    def _make_frames_dir(self) -> None:
        """Create ``S.frames/`` durably on first use (inside _write)."""
        if not self.paths.frames.is_dir():
            self.paths.frames.mkdir(exist_ok=True)
            fsync_path(self.paths.frames.parent)
