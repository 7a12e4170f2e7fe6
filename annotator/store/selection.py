"""Which labels a training set or a paper export uses: :func:`select_labels`.

One label per (frame, ROI), refusing to mix annotators or rounds silently
(:class:`LabelConflictError`, with the table of who labelled what) and leaving a model's
accepted predictions out by default (:func:`annotator.store.provenance.is_model_provenance`).

Units: P0 in metres, nz unit normals, in the camera frame of their frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Optional, Sequence

import numpy as np

from annotator.errors import StoreError
from annotator.store.provenance import is_model_provenance, provenance_kind
from annotator.store.status import Status

__all__ = ["LabelConflictError", "Selection", "select_labels"]


class LabelConflictError(StoreError):
    """Several annotators or rounds labelled the same ROIs and nothing chose between them.
    ``table``: the per-(annotator, round, provenance kind) counts of the candidate labels."""

    def __init__(self, message: str, table: list[dict]) -> None:
        self.table = table
        super().__init__(message)


_Key = tuple[str, str]


@dataclass
class Selection:
    """The label chosen per (frame, ROI) and where each came from.

    ``planes``: (frame_id, roi_id) -> (p0 (3,) m, nz (3,) unit); ``sources``: the same keys ->
    the demonstrations behind it (several with ``mean_rounds``); ``excluded``: the model
    predictions left out (``include_models`` False).
    """

    planes: dict[_Key, tuple[np.ndarray, np.ndarray]]
    sources: dict[_Key, tuple]
    excluded: list = field(default_factory=list)
    mean_rounds: bool = False

    def __len__(self) -> int:
        return len(self.planes)

    def counts(self, keys: Optional[Iterable[_Key]] = None) -> list[dict]:
        """Rows ``{annotator, round, kind, samples}``: how many of the samples (all, or those of
        ``keys``) use a label of that annotator, round and provenance kind."""
        want = set(self.sources) if keys is None else set(keys)
        return _count([d for k, ds in self.sources.items() if k in want for d in ds])

    def table(self, keys: Optional[Iterable[_Key]] = None) -> str:
        """:meth:`counts` as an aligned text table (plus the excluded model labels)."""
        text = _format_table(self.counts(keys), "samples")
        if self.excluded:
            text += (f"\n(left out: {len(self.excluded)} accepted model predictions (provenance model:*); "
                     f"--include-models uses them)")
        return text


def _count(demos: Iterable) -> list[dict]:
    n: dict[tuple[str, int, str], int] = {}
    for d in demos:
        k = (d.annotator, int(d.round), provenance_kind(d.provenance))
        n[k] = n.get(k, 0) + 1
    return [{"annotator": a, "round": r, "kind": kind, "samples": c} for (a, r, kind), c in sorted(n.items())]


def _format_table(rows: list[dict], count: str = "samples") -> str:
    head = ("annotator", "round", "provenance kind", count)
    body = [(str(r["annotator"]), str(r["round"]), str(r["kind"]), str(r[count])) for r in rows]
    w = [max(len(x[i]) for x in [head, *body]) for i in range(4)]
    return "\n".join(f"  {a:<{w[0]}}  {b:>{w[1]}}  {c:<{w[2]}}  {d:>{w[3]}}" for a, b, c, d in [head, *body])


def _mean_plane(ds: Sequence) -> tuple[np.ndarray, np.ndarray]:
    p = np.mean(np.stack([np.asarray(d.p0, float) for d in ds]), axis=0)
    n = np.stack([np.asarray(d.nz, float) for d in ds])
    m = (n / np.linalg.norm(n, axis=1, keepdims=True)).sum(axis=0)
    return p, m / np.linalg.norm(m)


def select_labels(
    store,
    *,
    annotator: Optional[str] = None,
    round: Optional[int] = None,
    mean_rounds: bool = False,
    include_models: bool = False,
    statuses: Sequence[str] = (Status.OK,),
) -> Selection:
    """Choose one label per (frame, ROI) from an open LabelStore's latest demonstrations.

    Candidates: the latest version per (frame, ROI, annotator, round) with a plane and a status
    in ``statuses``, of ``annotator`` / ``round`` where given. A model's accepted prediction
    (provenance ``model:ID``) is left out unless ``include_models``; a person's correction of
    one counts as human. Where several candidates remain for one ROI, ``mean_rounds`` averages
    them (mean P0, normalised mean nz); otherwise it raises :class:`LabelConflictError` with the
    table of who labelled what. Never picks one silently.
    """
    grouped: dict[_Key, list] = {}
    excluded = []
    for d in store.demonstrations(annotator=annotator, round=round, latest=True):
        if d.status not in statuses or not d.has_plane:
            continue
        if not include_models and is_model_provenance(d.provenance):
            excluded.append(d)
            continue
        grouped.setdefault((d.frame_id, d.roi_id), []).append(d)
    clash = sorted(k for k, ds in grouped.items() if len(ds) > 1)
    if clash and not mean_rounds:
        rows = _count(d for ds in grouped.values() for d in ds)
        in_clash: dict[tuple, int] = {}
        for k in clash:
            for d in grouped[k]:
                t = (d.annotator, int(d.round), provenance_kind(d.provenance))
                in_clash[t] = in_clash.get(t, 0) + 1
        for r in rows:
            r["labels"] = r.pop("samples")
            r["shared ROIs"] = in_clash.get((r["annotator"], r["round"], r["kind"]), 0)
        fid, rid = clash[0]
        who = ", ".join(f"{d.annotator} round {d.round}" for d in grouped[clash[0]])
        raise LabelConflictError(
            f"{getattr(store, 'path', 'store')}: {len(clash)} of {len(grouped)} ROIs were labelled by several "
            f"annotators/rounds (e.g. {fid}/{rid}: {who}) and nothing says which to use: choose with "
            f"--annotator NAME and/or --round K, or average them with --mean-rounds. Who labelled what:\n"
            + _conflict_table(rows)
            + (f"\n(left out: {len(excluded)} accepted model predictions (provenance model:*))" if excluded else ""),
            rows,
        )
    planes = {}
    for k, ds in grouped.items():
        if len(ds) > 1:
            planes[k] = _mean_plane(ds)
        else:
            planes[k] = (np.asarray(ds[0].p0, float), np.asarray(ds[0].nz, float))
    return Selection(planes, {k: tuple(ds) for k, ds in grouped.items()}, excluded, mean_rounds)


def _conflict_table(rows: list[dict]) -> str:
    head = ("annotator", "round", "provenance kind", "labels", "shared ROIs")
    body = [(str(r["annotator"]), str(r["round"]), str(r["kind"]), str(r["labels"]), str(r["shared ROIs"])) for r in rows]
    w = [max(len(x[i]) for x in [head, *body]) for i in range(5)]
    return "\n".join(f"  {a:<{w[0]}}  {b:>{w[1]}}  {c:<{w[2]}}  {d:>{w[3]}}  {e:>{w[4]}}"
                     for a, b, c, d, e in [head, *body])
