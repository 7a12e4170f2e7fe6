"""Comparisons of label sets: the one place where labels are selected, paired and compared.

A *selector* names a set of cutting planes in a store:

- ``round=K``: every annotator's latest demonstrations of round K,
- ``annotator=NAME`` or ``annotator=NAME,round=K`` (shorthand ``NAME/K``),
- ``model=ID``: the model's predictions (the latest one per frame and ROI),
- ``reference``: the generator's ground truth (synthetic stores).

Demonstrations count where their latest version has status ``ok`` or ``unsure``; ``skip`` and
``deleted`` carry no plane. Two sets are paired by (frame_id, roi_id). Where one side has several
labels of the same (frame, ROI) (several annotators in a round), labels of the same annotator
are paired (the intra-rater case of ``--rounds 1 2``); if that does not resolve it the
comparison is ambiguous and raises :class:`SelectorError`, asking to name the annotators.

Errors come from :func:`annotator.geometry.compare_planes` only (position in metres, angle in
degrees); summaries are :class:`annotator.geometry.ErrorSummary`. Split order
(:data:`SPLIT_ORDER`) and sort keys (:data:`SORT_KEYS`) are defined here once. This module is
pure selection and pairing (numpy only): histograms and the Table-2 summary are drawn by
:mod:`annotator.figures`. The review app, ``annotator report`` and ``annotator agreement`` all
use :func:`compare` / :func:`compare_model`.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from annotator.errors import AnnotatorError
from annotator.geometry import ErrorSummary, compare_planes, summarize_errors
from annotator.store.provenance import model_provenance, suggestion_provenance
from annotator.store.status import PLANE_STATUSES, Status

__all__ = [
    "Comparison",
    "Label",
    "NO_SPLIT",
    "SORT_KEYS",
    "SPLIT_ORDER",
    "Selector",
    "SelectorError",
    "UNSEEN",
    "compare",
    "compare_labels",
    "compare_model",
    "own_suggestions",
    "default_against",
    "frame_splits",
    "parse_selector",
    "select",
    "split_name",
    "split_order",
]

#: Keys to rank pairs by, default first: ``score`` (see :attr:`Comparison.score`), position
#: error, angle error.
SORT_KEYS = ("score", "position", "angle")
SortKey = Literal["score", "position", "angle"]

#: Conventional split order in tables and figures; other splits follow alphabetically.
SPLIT_ORDER = ("train", "val", "test")

#: How tables and figures name the frames that have no split ("" in :attr:`Comparison.splits`).
NO_SPLIT = "(no split)"
#: The split of a frame the training set named for the splits (``split_of``) does not hold.
UNSEEN = "unseen"


class SelectorError(AnnotatorError, ValueError):
    """A selector is malformed, names something the store lacks, or pairs ambiguously."""


@dataclass(frozen=True)
class Selector:
    """A parsed label-set selector (see the module docstring). Build with :func:`parse_selector`."""

    kind: Literal["demonstrations", "model", "reference"]
    annotator: str | None = None
    round: int | None = None
    model_id: str | None = None

    def __str__(self) -> str:
        if self.kind == "model":
            return f"model={self.model_id}"
        if self.kind == "reference":
            return "reference"
        parts = []
        if self.annotator is not None:
            parts.append(f"annotator={self.annotator}")
        if self.round is not None:
            parts.append(f"round={self.round}")
        return ",".join(parts)

    @property
    def slug(self) -> str:
        """File-name friendly form, e.g. ``annotator-alice_round-1``."""
        return re.sub(r"[^A-Za-z0-9._-]+", "_", str(self).replace("=", "-").replace(",", "_"))


def parse_selector(text: "str | Selector") -> Selector:
    """Parse ``round=K``, ``annotator=NAME[,round=K]``, ``NAME/K``, ``model=ID`` or ``reference``."""
    if isinstance(text, Selector):
        return text
    raw = str(text).strip()
    if raw in ("reference", "references", "ref"):
        return Selector("reference")
    if "=" not in raw and "/" in raw:  # NAME/K shorthand, as in `review --against alice/1`
        name, _, rnd = raw.rpartition("/")
        raw = f"annotator={name},round={rnd}"
    fields: dict[str, str] = {}
    for part in raw.split(","):
        key, eq, value = part.partition("=")
        key, value = key.strip().lower(), value.strip()
        if not eq or not value:
            raise SelectorError(
                f"bad label-set selector {text!r}: use round=K, annotator=NAME[,round=K], "
                "NAME/K, model=ID or reference"
            )
        if key in fields:
            raise SelectorError(f"bad label-set selector {text!r}: {key} given twice")
        fields[key] = value
    unknown = set(fields) - {"round", "annotator", "model"}
    if unknown:
        raise SelectorError(
            f"bad label-set selector {text!r}: unknown field(s) {sorted(unknown)} "
            "(known: round, annotator, model, reference)"
        )
    if "model" in fields:
        if len(fields) > 1:
            raise SelectorError(f"bad label-set selector {text!r}: model=ID takes no other field")
        return Selector("model", model_id=fields["model"])
    rnd = None
    if "round" in fields:
        try:
            rnd = int(fields["round"])
        except ValueError:
            raise SelectorError(f"bad label-set selector {text!r}: round must be an integer") from None
    return Selector("demonstrations", annotator=fields.get("annotator"), round=rnd)


@dataclass(frozen=True)
class Label:
    """One cutting plane of a label set: ``p0`` (3,) metres and unit ``nz`` (3,), camera frame."""

    frame_id: str
    roi_id: str
    p0: np.ndarray
    nz: np.ndarray
    annotator: str = ""
    round: int = 0
    source: str = ""  # e.g. "annotator=alice,round=1", "model=m1", "reference"
    provenance: str = ""
    status: str = Status.OK

    @property
    def key(self) -> tuple[str, str]:
        return (self.frame_id, self.roi_id)

    def as_array(self) -> np.ndarray:
        """(6,) float64 ``[P0, nz]``."""
        return np.concatenate([np.asarray(self.p0, np.float64), np.asarray(self.nz, np.float64)])


def select(store: Any, sel: "str | Selector") -> list[Label]:
    """The labels a selector names in a :class:`annotator.store.LabelStore`, in store order.

    Raises :class:`SelectorError` for a model the store does not hold or an annotator/round
    with no demonstrations at all, naming what the store does hold.
    """
    sel = parse_selector(sel)
    if sel.kind == "model":
        ids = list(store.model_ids())
        if sel.model_id not in ids:
            raise SelectorError(
                f"{getattr(store, 'path', 'store')}: no predictions of model {sel.model_id!r} "
                f"(models in the store: {', '.join(ids) or 'none'})"
            )
        latest: dict[tuple[str, str], Label] = {}
        for p in store.predictions(sel.model_id):  # later rows replace earlier ones
            latest[(p.frame_id, p.roi_id)] = Label(
                p.frame_id, p.roi_id, np.asarray(p.p0, np.float64), np.asarray(p.nz, np.float64),
                source=str(sel), provenance=model_provenance(sel.model_id),
            )
        return list(latest.values())
    if sel.kind == "reference":
        return [
            Label(r.frame_id, r.roi_id, np.asarray(r.p0, np.float64), np.asarray(r.nz, np.float64),
                  source="reference")
            for r in store.references()
        ]
    demos = store.demonstrations(annotator=sel.annotator, round=sel.round, latest=True)
    if not demos:
        everything = store.demonstrations(latest=True)
        have = sorted({f"annotator={d.annotator},round={d.round}" for d in everything})
        raise SelectorError(
            f"{getattr(store, 'path', 'store')}: no demonstrations match {sel} "
            f"(the store has: {', '.join(have) or 'no demonstrations'})"
        )
    return [
        Label(d.frame_id, d.roi_id, np.asarray(d.p0, np.float64), np.asarray(d.nz, np.float64),
              annotator=d.annotator, round=int(d.round), source=f"annotator={d.annotator},round={d.round}",
              provenance=getattr(d, "provenance", ""), status=d.status)
        for d in demos
        if d.status in PLANE_STATUSES
    ]


def split_order(splits: Iterable[str]) -> list[str]:
    """Distinct split names in table order: train, val, test, then the rest alphabetically."""
    uniq = set(splits)
    known = [s for s in SPLIT_ORDER if s in uniq]
    return known + sorted(uniq - set(known))


def split_name(split: str) -> str:
    """A split as tables and figures print it: ``""`` (no split) becomes :data:`NO_SPLIT`."""
    return split or NO_SPLIT


@dataclass(frozen=True, eq=False)
class Comparison:
    """Paired labels of two sets and their per-pair errors.

    Row ``i`` pairs ``a_labels[i]`` with ``b_labels[i]`` on (``frame_ids[i]``, ``roi_ids[i]``);
    ``position_m[i]`` (m) and ``angle_deg[i]`` (degrees) are their errors, ``splits[i]`` the
    frame's split ("" where none). ``only_a``/``only_b`` count labels that found no partner.
    """

    a: Selector
    b: Selector
    a_labels: tuple[Label, ...]
    b_labels: tuple[Label, ...]
    splits: tuple[str, ...]
    position_m: np.ndarray
    angle_deg: np.ndarray
    split: str | None = None
    only_a: int = 0
    only_b: int = 0
    _summary: list = field(default_factory=list, repr=False)

    def __len__(self) -> int:
        return len(self.a_labels)

    @property
    def n(self) -> int:
        return len(self.a_labels)

    @property
    def frame_ids(self) -> tuple[str, ...]:
        return tuple(lab.frame_id for lab in self.a_labels)

    @property
    def roi_ids(self) -> tuple[str, ...]:
        return tuple(lab.roi_id for lab in self.a_labels)

    @property
    def summary(self) -> ErrorSummary:
        """Mean (population std) of the errors, as the paper's tables print them."""
        if not self._summary:
            self._summary.append(summarize_errors(self.position_m, self.angle_deg))
        return self._summary[0]

    @property
    def score(self) -> np.ndarray:
        """Combined error per pair: position / mean position + angle / mean angle (unitless).

        Each error counts relative to this comparison's mean, so neither unit dominates; a pair
        with score 2 is about average. Used for best/median/worst (paper Fig. 13).
        """
        if self.n == 0:
            return np.zeros(0)
        pm = max(float(self.position_m.mean()), 1e-12)
        am = max(float(self.angle_deg.mean()), 1e-12)
        return self.position_m / pm + self.angle_deg / am

    def errors(self, key: SortKey) -> np.ndarray:
        if key == "position":
            return self.position_m
        if key == "angle":
            return self.angle_deg
        if key == "score":
            return self.score
        raise SelectorError(f"unknown sort key {key!r} (use one of {', '.join(SORT_KEYS)})")

    def order(self, key: SortKey = "score", descending: bool = False) -> np.ndarray:
        """Row indices sorted by ``key`` (stable; ties keep store order)."""
        err = self.errors(key)
        return np.argsort(-err if descending else err, kind="stable")

    def worst(self, k: int = 10, key: SortKey = "score") -> list[int]:
        """Indices of the ``k`` largest errors, worst first."""
        return [int(i) for i in self.order(key, descending=True)[:k]]

    def best_median_worst(self, k: int = 4, key: SortKey = "score") -> dict[str, list[int]]:
        """Paper Fig. 13: ``k`` best (lowest first), ``k`` around the median, ``k`` worst (worst first)."""
        idx = self.order(key)
        n = len(idx)
        k = min(k, n)
        start = max(0, min(n - k, (n - k) // 2))
        return {
            "best": [int(i) for i in idx[:k]],
            "median": [int(i) for i in idx[start:start + k]],
            "worst": [int(i) for i in idx[::-1][:k]],
        }

    def subset(self, rows: "Sequence[int] | np.ndarray", split: str | None = None) -> "Comparison":
        rows = np.asarray(rows, dtype=np.int64).reshape(-1)
        return Comparison(
            self.a, self.b,
            tuple(self.a_labels[i] for i in rows), tuple(self.b_labels[i] for i in rows),
            tuple(self.splits[i] for i in rows), self.position_m[rows], self.angle_deg[rows],
            split=split if split is not None else self.split,
        )

    def by_split(self) -> dict[str, "Comparison"]:
        """One comparison per split, in :func:`split_order` ("" = frames without a split)."""
        out: dict[str, Comparison] = {}
        arr = np.asarray(self.splits, dtype=object)
        for s in split_order(self.splits):
            out[s] = self.subset(np.flatnonzero(arr == s), split=s)
        return out

    def row(self, i: int) -> dict[str, Any]:
        """Row ``i`` as plain values: ids, split, annotators, position error (m), angle (deg)."""
        a, b = self.a_labels[i], self.b_labels[i]
        return {
            "frame_id": a.frame_id,
            "roi_id": a.roi_id,
            "split": self.splits[i],
            "a_source": a.source,
            "b_source": b.source,
            "position_m": float(self.position_m[i]),
            "angle_deg": float(self.angle_deg[i]),
        }


def _pair(
    a_labels: Sequence[Label], b_labels: Sequence[Label], a: Selector, b: Selector
) -> tuple[list[Label], list[Label], int, int]:
    groups_a: dict[tuple[str, str], list[Label]] = {}
    groups_b: dict[tuple[str, str], list[Label]] = {}
    for lab in a_labels:
        groups_a.setdefault(lab.key, []).append(lab)
    for lab in b_labels:
        groups_b.setdefault(lab.key, []).append(lab)
    out_a: list[Label] = []
    out_b: list[Label] = []
    used_a = used_b = 0
    for key, la in groups_a.items():
        lb = groups_b.get(key)
        if not lb:
            continue
        if len(la) == 1 and len(lb) == 1:
            out_a.append(la[0])
            out_b.append(lb[0])
            used_a += 1
            used_b += 1
            continue
        by_b = {lab.annotator: lab for lab in lb}
        matched = [(x, by_b[x.annotator]) for x in la if x.annotator in by_b]
        if not matched or len({x.annotator for x in la}) != len(la) or len(by_b) != len(lb):
            raise SelectorError(
                f"{a} vs {b}: frame {key[0]} ROI {key[1]} has {len(la)} label(s) on one side "
                f"({', '.join(x.source for x in la)}) and {len(lb)} on the other "
                f"({', '.join(x.source for x in lb)}); name the annotators "
                "(annotator=NAME,round=K or --annotators A B) to pair them"
            )
        for x, y in matched:
            out_a.append(x)
            out_b.append(y)
        used_a += len(matched)
        used_b += len(matched)
    return out_a, out_b, len(a_labels) - used_a, len(b_labels) - used_b


def compare_labels(
    a_labels: Sequence[Label],
    b_labels: Sequence[Label],
    *,
    a: "str | Selector" = "round=1",
    b: "str | Selector" = "round=2",
    split_of: "Mapping[str, str] | None" = None,
    split: str | None = None,
) -> Comparison:
    """Pair two label lists by (frame_id, roi_id) and compute their errors (pure; no store).

    ``split_of`` maps frame_id -> split name; with ``split`` only frames of that split count.
    """
    a_sel, b_sel = parse_selector(a), parse_selector(b)
    split_of = split_of or {}
    if split is not None:
        a_labels = [x for x in a_labels if split_of.get(x.frame_id, "") == split]
        b_labels = [x for x in b_labels if split_of.get(x.frame_id, "") == split]
    pa, pb, only_a, only_b = _pair(a_labels, b_labels, a_sel, b_sel)
    if pa:
        pos, ang = compare_planes(np.stack([x.as_array() for x in pa]), np.stack([x.as_array() for x in pb]))
    else:
        pos, ang = np.zeros(0), np.zeros(0)
    pos.setflags(write=False)
    ang.setflags(write=False)
    return Comparison(
        a_sel, b_sel, tuple(pa), tuple(pb), tuple(split_of.get(x.frame_id, "") for x in pa),
        pos, ang, split=split, only_a=only_a, only_b=only_b,
    )


def frame_splits(store: Any, frame_ids: Iterable[str] | None = None) -> dict[str, str]:
    """frame_id -> split ("" where none) from ``store.frame_info``."""
    ids = store.frame_ids() if frame_ids is None else frame_ids
    return {fid: (store.frame_info(fid).split or "") for fid in dict.fromkeys(ids)}


def compare(store: Any, a: "str | Selector", b: "str | Selector", split: str | None = None) -> Comparison:
    """Select two label sets from ``store``, pair them by (frame, ROI) and compute the errors.

    ``split`` keeps only frames whose ``frame_info(fid).split`` equals it; a split no frame has
    raises :class:`SelectorError` naming the splits the store has.
    """
    a_sel, b_sel = parse_selector(a), parse_selector(b)
    la, lb = select(store, a_sel), select(store, b_sel)
    splits = frame_splits(store, [x.frame_id for x in la] + [x.frame_id for x in lb])
    if split is not None and split not in set(splits.values()):
        have = split_order(splits.values())
        raise SelectorError(
            f"{getattr(store, 'path', 'store')}: no labelled frame has split {split!r} "
            f"(splits: {', '.join(repr(s) for s in have) or 'none'})"
        )
    return compare_labels(la, lb, a=a_sel, b=b_sel, split_of=splits, split=split)


def default_against(store: Any) -> Selector:
    """The label set a model is compared with when none is named.

    The single (annotator, round) of the store's demonstrations if there is only one, else the
    references if there are any; otherwise :class:`SelectorError` listing the choices.
    """
    demos = store.demonstrations(latest=True)
    sets = sorted({(d.annotator, int(d.round)) for d in demos})
    if len(sets) == 1:
        return Selector("demonstrations", annotator=sets[0][0], round=sets[0][1])
    if store.references():
        return Selector("reference")
    choices = ", ".join(f"annotator={a},round={r}" for a, r in sets) or "none"
    raise SelectorError(f"name the labels to compare with (--against); demonstration sets: {choices}")


def own_suggestions(labels: list[Label], model_id: str) -> list[Label]:
    """The labels a person saved by accepting ``model_id``'s own suggestion unchanged
    (provenance ``suggest:MODEL_ID accepted``): scoring the model against them measures nothing."""
    mark = suggestion_provenance(model_id, accepted=True)
    return [x for x in labels if x.provenance == mark]


def compare_model(
    store: Any, model_id: str, against: "str | Selector | None" = None, *, include_own_suggestions: bool = False,
    split_of: "Mapping[str, str] | None" = None,
) -> Comparison:
    """``against`` (default :func:`default_against`) as ``a``, the demonstrations ("truth"), vs
    ``model=model_id`` as ``b``, as the paper compares them; :class:`SelectorError` if no
    (frame, ROI) has both. Labels accepted unchanged from this model's own suggestions are left
    out (with a warning) unless ``include_own_suggestions``. ``split_of``: frame_id -> split to
    report by instead of the store's (a training set's, :func:`annotator.model.trainset.read_splits`;
    frames it lacks are :data:`UNSEEN`)."""
    import warnings

    against_sel = parse_selector(against) if against is not None else default_against(store)
    model_sel = parse_selector(f"model={model_id}")
    la, lb = select(store, against_sel), select(store, model_sel)
    own = own_suggestions(la, model_id)
    if own:
        keep = "kept (include_own_suggestions)" if include_own_suggestions else "left out of the error figures"
        warnings.warn(
            f"{len(own)} of the {len(la)} labels of {against_sel} were accepted unchanged from {model_id!r}'s own "
            f"suggestions: {keep}", stacklevel=2,
        )
        if not include_own_suggestions:
            drop = {(x.frame_id, x.roi_id) for x in own}
            la = [x for x in la if (x.frame_id, x.roi_id) not in drop]
    if split_of is None:
        splits = frame_splits(store, [x.frame_id for x in la] + [x.frame_id for x in lb])
    else:
        splits = {x.frame_id: split_of.get(x.frame_id, UNSEEN) for x in [*la, *lb]}
    comp = compare_labels(la, lb, a=against_sel, b=model_sel, split_of=splits)
    if comp.n == 0:
        raise SelectorError(
            f"{getattr(store, 'path', 'store')}: no (frame, ROI) has both a prediction of "
            f"{model_id!r} and a label of {against_sel}"
        )
    return comp

