"""Merging stores that annotators filled on different machines.

Deterministic: frames, ROIs and references in the order the inputs first give them;
demonstration versions deduplicated by uid and ordered by what each input had seen: a version
comes after every version that precedes it in any input's history of that label (the version it
replaced), so the latest of each label is the last edit whatever the machines' clocks said.
Clocks (created_at, then uid) only order what no input orders: independent edits, which are
reported as conflicts, and the interleaving of different labels. Nothing is
dropped silently: every version of every input is kept in the merged history, and each
disagreement is listed in the report:

- ``demonstration``: two inputs' latest versions of one (frame, roi, annotator, round) differ and
  neither input has seen the other's (independent edits). Both stay in history; the newer by clock is latest.
- ``roi`` / ``reference`` / ``frame``: the same id with different content; the first input's is kept
  (a frame whose cloud differs refuses the merge: labels on it would point at the wrong cloud).
- ``prediction``: the same model, frame and ROI predicted differently; the newer is kept.

The merged store is built in a temporary directory beside ``out`` and moved into place only when
it is complete (frames directory first, the label file last, which cannot clobber anything): a
killed merge leaves no ``out`` behind, only a ``.OUT.merge-*`` directory the next merge removes.
"""

from __future__ import annotations

import errno
import heapq
import json
import os
import shutil
import uuid
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from annotator.atomic import fsync_path
from annotator.errors import StoreError
from annotator.store.label_store import LabelStore
from annotator.store.layout import StorePaths
from annotator.store.records import Demonstration

__all__ = ["Conflict", "MergeReport", "merge_stores"]


@dataclass(frozen=True)
class Conflict:
    """One disagreement between inputs: what, which key, who, and what the merge kept."""

    kind: str
    key: tuple
    detail: str
    inputs: tuple[str, ...]
    kept: str


@dataclass
class MergeReport:
    inputs: list[str]
    out: str
    frames: int = 0
    rois: int = 0
    references: int = 0
    demonstration_versions: int = 0
    duplicate_versions: int = 0
    labels: int = 0
    predictions: int = 0
    conflicts: list[Conflict] = field(default_factory=list)

    def as_dict(self) -> dict:
        d = asdict(self)
        d["conflicts"] = [{**asdict(c), "key": list(c.key)} for c in self.conflicts]
        return d

    def __str__(self) -> str:
        lines = [
            f"merged {len(self.inputs)} stores into {self.out}: {self.frames} frames, {self.rois} ROIs, "
            f"{self.labels} labels ({self.demonstration_versions} versions, {self.duplicate_versions} duplicates "
            f"merged), {self.references} references, {self.predictions} predictions",
            f"{len(self.conflicts)} conflicts" + (" (every version is kept in the history):" if self.conflicts else ""),
        ]
        for c in self.conflicts:
            lines.append(f"  {c.kind} {'/'.join(str(k) for k in c.key)}: {c.detail}; kept {c.kept}")
        return "\n".join(lines)


def _vec_text(v: np.ndarray) -> str:
    return "[" + ", ".join(f"{x:.4f}" for x in v) + "]"


def _demo_text(d: Demonstration) -> str:
    plane = f"p0 {_vec_text(d.p0)} nz {_vec_text(d.nz)}" if d.has_plane else "no plane"
    return f"{d.status} {plane} at {d.created_at:.3f} (uid {d.uid[:8]})"


def merge_stores(inputs: list[str | os.PathLike], out: str | os.PathLike) -> MergeReport:
    """Merge ``inputs`` (read-only) into a new store ``out`` (must not exist)."""
    if len(inputs) < 1:
        raise StoreError("merge needs at least one input store")
    out_path = Path(out)
    _remove_leftovers(out_path)
    if out_path.exists():
        raise StoreError(f"{out_path}: already exists; merge writes a new store")
    names = [str(p) for p in inputs]
    if len({Path(p).resolve() for p in inputs}) != len(inputs):
        raise StoreError("the same input store is given twice")
    stores = [LabelStore(p, readonly=True) for p in inputs]
    report = MergeReport(inputs=names, out=str(out_path))
    try:
        # ---- plan everything first (refusals happen before anything is written)
        frames: dict[str, tuple[int, dict]] = {}
        for i, s in enumerate(stores):
            for rec in s.frame_infos():
                fid = rec.frame_id
                if fid not in frames:
                    frames[fid] = (i, rec)
                    continue
                j, first = frames[fid]
                if (first.has_cloud, first.digest) != (rec.has_cloud, rec.digest):
                    raise StoreError(
                        f"frame {fid!r} has a different cloud in {names[j]} and {names[i]}; cannot merge "
                        "(rename the frame in one of them)"
                    )
                diff = [k for k in ("source", "group", "split", "camera_id", "metadata") if getattr(first, k) != getattr(rec, k)]
                if diff:
                    report.conflicts.append(Conflict("frame", (fid,), f"{', '.join(diff)} differ",
                                                     (names[j], names[i]), names[j]))
        rois: dict[tuple[str, str], tuple[int, object]] = {}
        refs: dict[tuple[str, str], tuple[int, object]] = {}
        for table, getter, kind in ((rois, lambda s: s.rois(), "roi"), (refs, lambda s: s.references(), "reference")):
            for i, s in enumerate(stores):
                for r in getter(s):
                    key = (r.frame_id, r.roi_id)
                    if key not in table:
                        table[key] = (i, r)
                    elif table[key][1] != r:
                        j = table[key][0]
                        report.conflicts.append(Conflict(kind, key, f"differs between {names[j]} and {names[i]}",
                                                         (names[j], names[i]), names[j]))
        versions: dict[str, tuple[int, Demonstration]] = {}
        for i, s in enumerate(stores):
            for d in s.demonstrations(latest=False, include_deleted=True):
                if d.uid in versions:
                    report.duplicate_versions += 1
                    if not versions[d.uid][1] == d:
                        report.conflicts.append(Conflict("demonstration", d.key, f"uid {d.uid} has different content",
                                                         (names[versions[d.uid][0]], names[i]), names[versions[d.uid][0]]))
                    continue
                versions[d.uid] = (i, d)
        # labels whose ROI was deleted (after its labels were) get the ROI back for the import,
        # then it is deleted again
        orphan_rois = sorted({d.key[:2] for _, d in versions.values()} - set(rois))
        ordered = _causal_order(stores, versions)
        # independent latest versions per label
        latest_of: dict[tuple, dict[int, Demonstration]] = {}
        for i, s in enumerate(stores):
            for d in s.demonstrations(latest=True, include_deleted=True):
                latest_of.setdefault(d.key, {})[i] = d

        def seen(i: int, key: tuple, uid: str) -> bool:  # whether input i's history of the label has that version
            return any(h.uid == uid for h in stores[i].history(*key))

        final_latest: dict[tuple, Demonstration] = {}
        for d in ordered:
            final_latest[d.key] = d
        for key, per in latest_of.items():
            heads = sorted(per.items())
            for a in range(len(heads)):
                for b in range(a + 1, len(heads)):
                    (ia, da), (ib, db) = heads[a], heads[b]
                    if da.uid == db.uid or da.same_content(db):
                        continue
                    if seen(ib, key, da.uid) or seen(ia, key, db.uid):
                        continue  # one input already saw the other's version: a later edit, not a conflict
                    won = final_latest[key]
                    report.conflicts.append(Conflict(
                        "demonstration", key,
                        f"{names[ia]}: {_demo_text(da)} vs {names[ib]}: {_demo_text(db)}",
                        (names[ia], names[ib]), f"both in history; latest = {_demo_text(won)}",
                    ))
        preds: dict[str, dict[tuple[str, str], tuple[int, object]]] = {}
        for i, s in enumerate(stores):
            for m in s.model_ids():
                table = preds.setdefault(m, {})
                for p in s.predictions(m):
                    key = (p.frame_id, p.roi_id)
                    if key in table and table[key][1] != p:
                        j, q = table[key]
                        newer = (i, p) if p.created_at >= q.created_at else (j, q)
                        report.conflicts.append(Conflict("prediction", (m, *key), f"differs between {names[j]} and {names[i]}",
                                                         (names[j], names[i]), names[newer[0]]))
                        table[key] = newer
                    elif key not in table:
                        table[key] = (i, p)

        # ---- write, into a temporary store beside out
        tmp_dir = out_path.absolute().parent / f".{out_path.name}.merge-{os.getpid()}-{uuid.uuid4().hex[:8]}"
        tmp_dir.mkdir()
        tmp_out = tmp_dir / out_path.name
        try:
            _write_merged(tmp_out, stores, frames, rois, refs, orphan_rois, ordered, preds, names, report)
            _publish(tmp_out, out_path)
        finally:
            shutil.rmtree(tmp_dir, ignore_errors=True)
    finally:
        for s in stores:
            s.close()
    return report


def _causal_order(stores: list[LabelStore], versions: dict[str, tuple[int, Demonstration]]) -> list[Demonstration]:
    """Every version once, in an order that keeps each input's own order of each label's versions
    (a store appends a version after the ones it had seen), so a later edit follows the version it
    replaced even when its machine's clock is behind. Clocks only order what no input orders:
    independent edits (reported as conflicts) and different labels, by (created_at, uid)."""
    succ: dict[str, set[str]] = {}  # only versions that another follows
    indeg = dict.fromkeys(versions, 0)
    for s in stores:
        last: dict[tuple, str] = {}
        for d in s.demonstrations(latest=False, include_deleted=True):
            p = last.get(d.key)
            if p is not None and p != d.uid and d.uid not in succ.get(p, ()):
                succ.setdefault(p, set()).add(d.uid)
                indeg[d.uid] += 1
            last[d.key] = d.uid

    def rank(u: str) -> tuple[float, str]:
        return (versions[u][1].created_at, u)

    heap = [rank(u) for u, n in indeg.items() if n == 0]
    heapq.heapify(heap)
    out: list[Demonstration] = []
    done: set[str] = set()
    while len(out) < len(versions):
        if not heap:  # the inputs order some versions differently (a cycle): break it at the oldest by clock
            heapq.heappush(heap, min(rank(u) for u in versions if u not in done))
        _, u = heapq.heappop(heap)
        if u in done:
            continue
        done.add(u)
        out.append(versions[u][1])
        for v in sorted(succ.get(u, ())):
            indeg[v] -= 1
            if indeg[v] == 0 and v not in done:
                heapq.heappush(heap, rank(v))
    return out


#: Records per journal line while the merged store is written (one line of every record would
#: hold the whole store as JSON in memory at once).
MERGE_BATCH = 1000


class _Batches:
    """Commit the merged store in batches of :data:`MERGE_BATCH` records: it is private until
    :func:`_publish`, so it needs no all-or-nothing commit of everything; :meth:`tick` after each
    record."""

    def __init__(self, store: LabelStore) -> None:
        self.store, self.n, self.cm = store, 0, None

    def __enter__(self) -> "_Batches":
        self.cm = self.store.batch()
        self.cm.__enter__()
        return self

    def tick(self) -> None:
        self.n += 1
        if self.n % MERGE_BATCH == 0:
            self.cm.__exit__(None, None, None)
            self.__enter__()

    def __exit__(self, *exc: object) -> bool | None:
        return self.cm.__exit__(*exc)


def _write_merged(tmp_out: Path, stores, frames, rois, refs, orphan_rois, ordered, preds, names, report) -> None:
    # No checkpoint before the one at the end: the journal is never read back.
    with LabelStore(tmp_out, checkpoint_every=1 << 62) as dst:
        with _Batches(dst) as b:
            for fid, (i, _) in frames.items():
                dst.copy_frame_from(stores[i], fid)
                b.tick()
            for (fid, rid), (_, r) in rois.items():
                dst.add_roi(fid, rid, r.center, provenance=r.provenance)
                b.tick()
            for (fid, rid), (_, r) in refs.items():
                dst.add_reference(fid, rid, r.plane)
                b.tick()
            for fid, rid in orphan_rois:
                dst.add_roi(fid, rid)
                b.tick()
            for d in ordered:
                dst.import_demonstration(d)
                b.tick()
            for fid, rid in orphan_rois:
                try:
                    dst.delete_roi(fid, rid)
                except StoreError as exc:
                    report.conflicts.append(Conflict("roi", (fid, rid), f"deleted in its input but labelled: {exc}",
                                                     tuple(names), "the ROI (centre unknown: origin)"))
                b.tick()
            for m, table in preds.items():
                for (_, p) in table.values():
                    dst.import_prediction(p)
                    b.tick()
        dst.checkpoint()
        report.frames = len(dst.frame_ids())
        report.rois = len(dst.rois())
        report.references = len(dst.references())
        report.demonstration_versions = len(dst.demonstrations(latest=False, include_deleted=True))
        report.labels = len(dst.demonstrations())
        report.predictions = sum(len(dst.predictions(m)) for m in dst.model_ids())


def _remove_leftovers(out: Path) -> None:
    """Temporary directories of merges into ``out`` that were killed (their PID is gone), and a
    frames directory that such a merge moved into place without its label file."""
    parent = out.absolute().parent
    for d in parent.glob(f".{out.name}.merge-*"):
        try:
            pid = int(d.name.rsplit("-", 2)[-2])
            os.kill(pid, 0)
            continue  # that merge is still running
        except (ValueError, IndexError):
            continue
        except ProcessLookupError:
            pass
        except PermissionError:
            continue
        shutil.rmtree(d, ignore_errors=True)
    frames = StorePaths(out).frames
    if not out.exists() and (frames / _INCOMPLETE).exists():
        shutil.rmtree(frames, ignore_errors=True)


_INCOMPLETE = ".merge-incomplete"


def _publish(tmp_out: Path, out: Path) -> None:
    """Move the finished store at ``tmp_out`` to ``out``: frames first (marked incomplete until
    the label file is in place), then the label file by a link that fails rather than clobber."""
    src, dst = StorePaths(tmp_out), StorePaths(out)
    if src.frames.is_dir():
        (src.frames / _INCOMPLETE).touch()
        if dst.frames.exists():
            raise StoreError(f"{dst.frames}: already exists; merge writes a new store")
        os.rename(src.frames, dst.frames)
    try:
        os.link(src.label, dst.label)  # never replaces an existing file
    except FileExistsError:
        raise StoreError(f"{out}: appeared while merging; merge writes a new store") from None
    except OSError as exc:
        if exc.errno not in (errno.EPERM, errno.EXDEV, errno.ENOTSUP, errno.EOPNOTSUPP):
            raise
        os.rename(src.label, dst.label)
    fsync_path(dst.label.parent)
    (dst.frames / _INCOMPLETE).unlink(missing_ok=True)


def write_report(report: MergeReport, path: str | os.PathLike) -> None:
    Path(path).write_text(json.dumps(report.as_dict(), indent=2))
