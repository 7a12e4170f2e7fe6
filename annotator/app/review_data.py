"""What the review app shows and saves, free of viser.

- :class:`ReviewData`: the samples of one comparison (:func:`annotator.compare.compare_model`:
  demonstrations = ``a``, model = ``b``), the extra comparisons shown beside it (a second round,
  other models), the Table-2 summary and Fig. 12 histograms, and accept / correct, which save a
  new demonstration by the reviewer with provenance ``model:ID`` / ``model:ID corrected``.
- :class:`ReviewView`: one reviewer's filters, sort order and current sample; best / median /
  worst (paper Fig. 13); the table page and the info panel as markup.
- :data:`HOTKEYS`: the review's keys, which :mod:`annotator.app.review` binds and lists.

Geometry is in the camera frame of each sample's cloud (metres), the apps' one display frame.
Every store-derived string (ids, names, comments) reaches markup through
:mod:`annotator.app.web.security` (``md_text`` / ``md_code`` / ``html_text``).
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from annotator.app.web.security import html_text, md_code, md_text
from annotator.compare import (
    NO_SPLIT,
    SORT_KEYS,
    Comparison,
    Label,
    Selector,
    SelectorError,
    compare,
    compare_model,
    default_against,
    parse_selector,
    split_name,
    split_order,
)
from annotator.errors import AnnotatorError
from annotator.figures import figure_to_rgb, histogram_figure, markdown_table, summary_table
from annotator.geometry import CuttingPlane
from annotator.store.provenance import model_provenance
from annotator.store.status import Status

__all__ = [
    "DISC_RADIUS_M", "HOTKEYS", "NO_SPLIT", "ReviewData", "ReviewSample", "ReviewView", "SORTS", "key_text", "sample_sphere",
]

#: Table sort keys: combined score, position error, angle error, frame id.
SORTS = (*SORT_KEYS, "frame")
#: Radius (m) of the discs drawn for the planes.
DISC_RADIUS_M = 0.06
#: Radius (m) of the sphere a sample's view fits at least: the crop sphere the model sees
#: (0.15 m, as the labeling app's view of an ROI), so the planes show with the ear around them.
VIEW_RADIUS_M = 0.15


@dataclass
class ReviewSample:
    """One reviewed (frame, ROI): the demonstrated and predicted planes and their errors.
    ``split`` is the frame's split in the store, "" where it has none (shown as "(no split)")."""

    index: int
    frame_id: str
    roi_id: str
    split: str
    annotator: str
    demonstrated: Label
    predicted: Label
    position_m: float
    angle_deg: float
    score: float
    has_cloud: bool = False
    #: errors of the same (frame, ROI) in the extra comparisons, by name: (position m, angle deg) or None
    extra: dict[str, tuple[float, float] | None] = field(default_factory=dict)
    #: "" | "accepted" | "corrected": the reviewer's latest label of this sample (store or session)
    reviewed: str = ""
    #: who accepted or corrected it
    reviewed_by: str = ""
    #: the corrected plane (p0 m, unit nz) where ``reviewed == "corrected"``
    corrected: tuple[np.ndarray, np.ndarray] | None = None
    #: the demonstration's comment and status in the store ("" / "ok" where none)
    comment: str = ""
    status: str = Status.OK


#: (label, hotkey, modifier, description) of every command; listed in the panel and the docs.
HOTKEYS: list[tuple[str, str, str | None, str]] = [
    ("Next sample", "N", None, "next row of the table"),
    ("Previous sample", "B", None, "previous row of the table"),
    ("Worst", "X", None, "the next of the four worst samples (Fig. 13; repeat to cycle)"),
    ("Median", "M", None, "the next of the four median samples"),
    ("Best", "G", None, "the next of the four best samples"),
    ("Worst first", "X", "shift", "sort by combined score, worst first, and go to row 1"),
    ("Accept prediction", "P", None, "save the prediction as your label (provenance model:ID)"),
    ("Correct", "T", None, "put the tool at the prediction: drag it, then Enter"),
    ("Save correction", "enter", None, "save the dragged tool's plane (provenance model:ID corrected)"),
    ("Cancel correction", "Z", None, "put the tool away without saving"),
    ("Toggle scissors", "H", None, "hide / show the correction tool's scissor mesh (disc, dot and arrow stay)"),
    ("Colour by depth", "C", None, "toggle RGB / depth colouring of the cloud"),
    ("Sensor view", "1", None, "fit the sample from the sensor's side"),
    ("Left view", "2", None, "the sample from its left (-x) side"),
    ("Right view", "3", None, "the sample from its right (+x) side"),
]


def key_text(key: str, modifier: str | None) -> str:
    """A hotkey as the panel and the docs print it, e.g. ``Shift+X``."""
    k = key.capitalize() if len(key) > 1 else key
    return f"{modifier.capitalize()}+{k}" if modifier else k


def sample_sphere(s: ReviewSample) -> tuple[np.ndarray, float]:
    """The sphere (centre, radius m; camera frame) a sample's view fits: both P0s and their discs."""
    a, b = np.asarray(s.demonstrated.p0, np.float64), np.asarray(s.predicted.p0, np.float64)
    return (a + b) / 2.0, max(VIEW_RADIUS_M, float(np.linalg.norm(a - b)) / 2.0 + DISC_RADIUS_M)


class ReviewData:
    """The shared, read-mostly state of a review: the samples and the comparisons.

    ``store`` is an open :class:`annotator.store.LabelStore` (writable to accept/correct).
    ``against``: one or two selectors (default :func:`annotator.compare.default_against`). The
    primary comparison is ``against[0]`` vs ``model=model_id``; extras: ``against[1]`` vs the
    model, ``against[0]`` vs ``against[1]`` (human disagreement), and ``against[0]`` vs each of
    ``compare_models``. Samples the reviewer (``reviewer``, ``round``) already accepted or
    corrected in an earlier session start marked so.
    """

    def __init__(
        self,
        store: Any,
        model_id: str,
        against: "Sequence[str | Selector] | str | Selector | None" = None,
        compare_models: Sequence[str] = (),
        *,
        reviewer: str = "reviewer",
        round: int = 1,
    ) -> None:
        self.store = store
        self.model_id = model_id
        self.reviewer = reviewer
        self.round = int(round)
        if against is None or (not isinstance(against, (str, Selector)) and len(against) == 0):
            sels = [default_against(store)]
        elif isinstance(against, (str, Selector)):
            sels = [parse_selector(against)]
        else:
            sels = [parse_selector(x) for x in against]
        if len(sels) > 2:
            raise SelectorError(f"review compares with one or two label sets, got {len(sels)}")
        self.against = sels
        self.primary = compare_model(store, model_id, sels[0])
        self.model = self.primary.b
        extras: list[tuple[str, Comparison]] = []
        if len(sels) == 2:
            extras.append((f"{sels[1]} vs {self.model}", compare(store, sels[1], self.model)))
            extras.append((f"{sels[0]} vs {sels[1]}", compare(store, sels[0], sels[1])))
        for m in compare_models:
            extras.append((f"{sels[0]} vs model={m}", compare(store, sels[0], f"model={m}")))
        self.extras = extras
        self.lock = threading.Lock()
        self._build_samples()

    def _build_samples(self) -> None:
        comp = self.primary
        score = comp.score
        lookups = []
        for name, c in self.extras:
            lookups.append((name, {(la.frame_id, la.roi_id): i for i, la in enumerate(c.a_labels)}, c))
        has_cloud = {fid: bool(self.store.frame_info(fid).has_cloud) for fid in dict.fromkeys(comp.frame_ids)}
        mine = {(d.frame_id, d.roi_id): d for d in self.store.demonstrations(annotator=self.reviewer, round=self.round)}
        comments = {}
        if comp.a.kind == "demonstrations":
            for d in self.store.demonstrations(annotator=comp.a.annotator, round=comp.a.round):
                comments[(d.frame_id, d.roi_id, d.annotator, int(d.round))] = d.comment
        samples = []
        for i in range(comp.n):
            a, b = comp.a_labels[i], comp.b_labels[i]
            extra: dict[str, tuple[float, float] | None] = {}
            for name, lookup, c in lookups:
                j = lookup.get(a.key)  # paired rows share their (frame, ROI) key
                extra[name] = None if j is None else (float(c.position_m[j]), float(c.angle_deg[j]))
            s = ReviewSample(
                i, a.frame_id, a.roi_id, comp.splits[i], a.annotator or a.source, a, b,
                float(comp.position_m[i]), float(comp.angle_deg[i]), float(score[i]),
                has_cloud=has_cloud[a.frame_id], extra=extra, status=a.status,
                comment=comments.get((a.frame_id, a.roi_id, a.annotator, a.round), ""),
            )
            prior = mine.get(a.key)
            if prior is not None and prior.provenance == model_provenance(self.model_id):
                s.reviewed, s.reviewed_by = "accepted", self.reviewer
            elif prior is not None and prior.provenance == model_provenance(self.model_id, corrected=True):
                s.reviewed, s.reviewed_by = "corrected", self.reviewer
                s.corrected = (np.asarray(prior.p0, np.float64), np.asarray(prior.nz, np.float64))
            samples.append(s)
        self.samples: list[ReviewSample] = samples
        self.splits = split_order(comp.splits)
        self.annotators = sorted({s.annotator for s in samples})

    # --- summaries -----------------------------------------------------------------------

    def comparisons(self) -> list[tuple[str, Comparison]]:
        """(name, comparison) of the primary and every extra comparison."""
        return [(f"{self.against[0]} vs {self.model}", self.primary), *self.extras]

    def unsplit(self) -> int:
        """How many samples are on frames without a split in the store."""
        return sum(1 for s in self.samples if not s.split)

    def summary_markdown(self) -> str:
        """Table 2 per split of every comparison (:func:`annotator.figures.summary_table`), as
        Markdown with the names escaped, and a note where frames have no split."""
        table = summary_table(self.comparisons())
        cells = [[md_text(c) if k < 2 else c for k, c in enumerate(row)] for row in table.cells()]
        text = markdown_table(table.header(), cells)
        n_un = self.unsplit()
        if n_un:
            text += (
                f"\n\n{n_un} of {len(self.samples)} samples are on frames without a split in the store, shown as "
                f"**{md_text(NO_SPLIT)}** (e.g. imported data: an export assigns their splits in the training-set "
                "file only), so their errors may mix frames the model was trained on with held-out ones. They stay "
                "out of the train / val / test rows and histograms"
                + ("; the **all** rows include them." if len(self.splits) > 1 else ".")
            )
        return text

    def histogram_image(self, dpi: int = 70) -> np.ndarray:
        """(H, W, 3) uint8: the primary comparison's error histograms per split (Fig. 12);
        frames without a split get their own panel."""
        fig = histogram_figure(self.primary.by_split(), width_in=6.0, row_height_in=1.8, dpi=dpi)
        return figure_to_rgb(fig)

    # --- accept / correct --------------------------------------------------------------

    def accept(self, index: int, reviewer: str | None = None) -> Any:
        """Save sample ``index``'s prediction as the reviewer's demonstration (``model:ID``).
        ``reviewer``: a browser's own name (its token's), default :attr:`reviewer`."""
        s = self.samples[index]
        demo = self._save(s, s.predicted.p0, s.predicted.nz, model_provenance(self.model_id), "accepted in review", reviewer)
        s.reviewed, s.reviewed_by, s.corrected = "accepted", demo.annotator, None
        return demo

    def correct(self, index: int, p0: Any, nz: Any, reviewer: str | None = None) -> Any:
        """Save a corrected plane (p0 m, nz, camera frame) for sample ``index`` (``model:ID corrected``)."""
        s = self.samples[index]
        demo = self._save(s, p0, nz, model_provenance(self.model_id, corrected=True), "corrected in review", reviewer)
        s.reviewed, s.reviewed_by = "corrected", demo.annotator
        s.corrected = (np.asarray(demo.p0, np.float64), np.asarray(demo.nz, np.float64))
        return demo

    def _save(self, s: ReviewSample, p0: Any, nz: Any, provenance: str, comment: str, reviewer: str | None) -> Any:
        try:
            plane = CuttingPlane(p0, nz)
        except ValueError as exc:
            raise AnnotatorError(f"frame {s.frame_id} ROI {s.roi_id}: cannot save this plane: {exc}") from None
        with self.lock:
            return self.store.add_demonstration(
                s.frame_id, s.roi_id, plane.p0, plane.nz, annotator=reviewer or self.reviewer, round=self.round,
                status=Status.OK, comment=comment, provenance=provenance,
            )


class ReviewView:
    """One reviewer's view over :class:`ReviewData`: filters, sort order, current sample.

    ``rows`` is the visible sample indices in display order; ``current`` a sample index (or
    None when the filter hides everything).
    """

    def __init__(self, data: ReviewData) -> None:
        self.data = data
        self.split: str | None = None
        self.frame: str = ""
        self.annotator: str | None = None
        self.min_position_mm: float = 0.0
        self.min_angle_deg: float = 0.0
        self.sort: str = "score"
        self.descending: bool = True
        self.rows: list[int] = []
        self.current: int | None = None
        self._jump: dict[str, int] = {}
        self.refresh()

    # --- filtering and sorting -----------------------------------------------------------

    def set_filter(
        self,
        split: str | None = ...,  # type: ignore[assignment]
        frame: str | None = None,
        annotator: str | None = ...,  # type: ignore[assignment]
        min_position_mm: float | None = None,
        min_angle_deg: float | None = None,
    ) -> None:
        """Change filters (None for split/annotator = all; split "" or "(no split)" = frames
        without a split); keeps the current sample if visible."""
        if split is not ...:
            self.split = None if split is None else ("" if split == NO_SPLIT else split)
        if frame is not None:
            self.frame = frame.strip()
        if annotator is not ...:
            self.annotator = annotator or None
        if min_position_mm is not None:
            self.min_position_mm = float(min_position_mm)
        if min_angle_deg is not None:
            self.min_angle_deg = float(min_angle_deg)
        self.refresh()

    def set_sort(self, key: str, descending: bool | None = None) -> None:
        if key not in SORTS:
            raise SelectorError(f"unknown sort {key!r} (use one of {', '.join(SORTS)})")
        self.sort = key
        if descending is not None:
            self.descending = bool(descending)
        self.refresh()

    def refresh(self) -> None:
        samples = self.data.samples
        keep = [
            s.index for s in samples
            if (self.split is None or s.split == self.split)
            and (not self.frame or self.frame in s.frame_id)
            and (self.annotator is None or s.annotator == self.annotator)
            and s.position_m * 1000.0 >= self.min_position_mm
            and s.angle_deg >= self.min_angle_deg
        ]
        if self.sort == "frame":
            keep.sort(key=lambda i: (samples[i].frame_id, samples[i].roi_id), reverse=self.descending)
        else:
            attr = {"score": "score", "position": "position_m", "angle": "angle_deg"}[self.sort]
            keep.sort(key=lambda i: getattr(samples[i], attr), reverse=self.descending)
        self.rows = keep
        self._jump = {}
        if self.current not in set(keep):
            self.current = keep[0] if keep else None

    # --- selection -----------------------------------------------------------------------

    @property
    def sample(self) -> ReviewSample | None:
        return None if self.current is None else self.data.samples[self.current]

    @property
    def position(self) -> int | None:
        """0-based position of the current sample in ``rows`` (None where hidden or none)."""
        if self.current is None or self.current not in self.rows:
            return None
        return self.rows.index(self.current)

    def select(self, index: int) -> ReviewSample:
        """Select sample ``index`` (it need not be visible under the filters)."""
        if not 0 <= index < len(self.data.samples):
            raise AnnotatorError(f"no sample {index} (0..{len(self.data.samples) - 1})")
        self.current = int(index)
        return self.data.samples[self.current]

    def select_row(self, position: int) -> ReviewSample | None:
        if not self.rows:
            return None
        return self.select(self.rows[max(0, min(len(self.rows) - 1, int(position)))])

    def step(self, delta: int) -> ReviewSample | None:
        """Move ``delta`` rows in display order (clamped)."""
        if not self.rows:
            return None
        pos = self.position  # None: the current sample is hidden by the filters, step from the top
        return self.select_row((pos if pos is not None else -1) + delta)

    def worst_first(self) -> ReviewSample | None:
        """Sort by combined score, worst first, and select the worst; step with ``step(1)``."""
        self.set_sort("score", descending=True)
        return self.select_row(0)

    def best_median_worst(self, k: int = 4) -> dict[str, list[int]]:
        """Sample indices of the ``k`` best, median and worst *visible* samples (combined score)."""
        if not self.rows:
            return {"best": [], "median": [], "worst": []}
        picks = self.data.primary.subset(self.rows).best_median_worst(k, key="score")
        return {kind: [self.rows[j] for j in idx] for kind, idx in picks.items()}

    def jump(self, kind: str, k: int = 4) -> ReviewSample | None:
        """Select the next of the ``k`` best/median/worst (cycles through the four on repeats)."""
        picks = self.best_median_worst(k).get(kind)
        if picks is None:
            raise AnnotatorError(f"unknown jump {kind!r} (best, median or worst)")
        if not picks:
            return None
        j = self._jump.get(kind, -1) + 1
        j %= len(picks)
        self._jump = {kind: j}
        return self.select(picks[j])

    def jump_label(self) -> str:
        if not self._jump:
            return ""
        kind, j = next(iter(self._jump.items()))
        return f"{kind} {j + 1}"

    # --- table and info --------------------------------------------------------------------

    def page_rows(self, page_size: int = 15) -> tuple[int, list[int]]:
        """(first row position, sample indices) of the table page holding the current sample."""
        pos = self.position or 0
        start = (pos // page_size) * page_size
        return start, self.rows[start:start + page_size]

    def table_html(self, page_size: int = 15) -> str:
        """The sample table page around the current sample (HTML, every cell escaped), current
        row highlighted."""
        start, rows = self.page_rows(page_size)
        samples = self.data.samples
        extra_names = [n for n, _ in self.data.extras]
        short = [n.replace(" vs ", "/") for n in extra_names]
        head = ["#", "frame", "ROI", "split", "annotator", "pos mm", "ang °"]
        head += [f"{s} mm" for s in short] + [f"{s} °" for s in short] + ["review"]
        out = ['<div style="font-size:0.72em;overflow-x:auto"><table style="border-collapse:collapse;width:100%">',
               "<tr>" + "".join(f'<th style="text-align:left;padding:1px 3px">{html_text(h)}</th>' for h in head) + "</tr>"]
        for r, i in enumerate(rows):
            s = samples[i]
            bg = "background:#ffe9a8;" if i == self.current else ""
            cells = [str(start + r + 1), s.frame_id, s.roi_id, split_name(s.split), s.annotator,
                     f"{s.position_m * 1000:.1f}", f"{s.angle_deg:.2f}"]
            ex = [s.extra.get(n) for n in extra_names]
            cells += [("-" if e is None else f"{e[0] * 1000:.1f}") for e in ex]
            cells += [("-" if e is None else f"{e[1]:.2f}") for e in ex]
            cells.append(s.reviewed)
            out.append(f'<tr style="{bg}">' + "".join(
                f'<td style="padding:1px 3px">{html_text(c)}</td>' for c in cells) + "</tr>")
        out.append("</table>")
        total = len(samples)
        shown = len(self.rows)
        out.append(f"<div>rows {start + 1 if rows else 0}–{start + len(rows)} of {shown}"
                   + (f" (filtered from {total})" if shown != total else "") + "</div></div>")
        return "".join(out)

    def info_markdown(self) -> str:
        """The current sample's ids and errors (mm, degrees), primary and extra comparisons."""
        s = self.sample
        if s is None:
            return "**No sample matches the filters.**"
        pos = self.position
        jump = self.jump_label()
        lines = [
            f"**{md_text(s.frame_id)}** ROI {md_code(s.roi_id)} · split {md_text(split_name(s.split))} · "
            f"{md_text(s.annotator)}  ",
            f"row {pos + 1 if pos is not None else '-'} of {len(self.rows)}" + (f" · {jump}" if jump else ""),
            "",
            f"<span style='color:#2864e6'>■ demonstrated</span> {md_text(self.data.against[0])} · "
            f"<span style='color:#e62828'>■ predicted</span> {md_text(self.data.model)}",
            "",
            f"**position error {s.position_m * 1000:.1f} mm · angle error {s.angle_deg:.2f}°**",
        ]
        for name, e in s.extra.items():
            if e is not None:
                lines.append(f"- {md_text(name)}: {e[0] * 1000:.1f} mm, {e[1]:.2f}°")
        if s.status != Status.OK or s.comment:
            lines.append(f"\nDemonstration: {md_text(s.status)}" + (f" · comment: {md_text(s.comment)}" if s.comment else ""))
        if not s.split:
            lines.append(f"\n_{md_text(NO_SPLIT)}: this frame has no split in the store (train or held-out is unknown)._")
        if not s.has_cloud:
            lines.append("\n_No cloud for this frame: planes and numbers only._")
        if s.reviewed:
            extra = " (green plane)" if s.reviewed == "corrected" else ""
            lines.append(f"\n_{s.reviewed} by {md_text(s.reviewed_by or self.data.reviewer)}{extra}_")
        return "\n".join(lines)
