"""Review mode: a model's predicted planes against demonstrated ones, in the browser.

Two layers:

- :class:`ReviewData` and :class:`ReviewView` are plain Python (no viser): the samples of one
  comparison (:func:`annotator.compare.compare`, demonstrations = ``a``, model = ``b``), extra
  comparisons shown beside it (a second round, other models), filtering, sorting,
  best/median/worst (paper Fig. 13), stepping worst first, and accept/correct, which save a new
  demonstration by the reviewer with provenance ``model:ID`` / ``model:ID corrected``.
- :class:`ReviewApp` is a thin viser layer over them, one :class:`ReviewView` per browser.

Geometry is in the camera frame of each sample (metres). The 3D view draws the sample relative
to its demonstrated P0, rotated so the camera's "up" (-y) is viser's +z.
"""

from __future__ import annotations

import html
import threading
import time
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from annotator.compare import (
    Comparison,
    Label,
    Selector,
    SelectorError,
    compare,
    figure_to_rgb,
    histogram_figure,
    parse_selector,
    split_order,
)
from annotator.app.frames import FrameCache
from annotator.app.shell import browser_url, warn_if_exposed
from annotator.app.scene import draw_cloud, draw_plane, draw_tool, scissor_glb_bytes
from annotator.errors import AnnotatorError
from annotator.geometry import DEFAULT_ROB, CuttingPlane, matrix_to_quaternion, quaternion_to_matrix, tool_rotation

__all__ = ["ReviewApp", "ReviewData", "ReviewSample", "ReviewView", "serve_review", "SORTS"]

#: Table sort keys: combined score, position error, angle error, frame id.
SORTS = ("score", "position", "angle", "frame")

DEMO_COLOR = (40, 100, 230)   # demonstrated plane: blue
PRED_COLOR = (230, 40, 40)    # predicted plane: red
DISC_RADIUS_M = 0.06
ARROW_LENGTH_M = 0.08

# camera frame (x right, y down, z forward) -> viser world (z up): rotation of -90 deg about x.
_CAM_TO_WORLD = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
_CAM_TO_WORLD_WXYZ = tuple(float(v) for v in matrix_to_quaternion(_CAM_TO_WORLD))


@dataclass
class ReviewSample:
    """One reviewed (frame, ROI): the demonstrated and predicted planes and their errors."""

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
    #: "" | "accepted" | "corrected" (this session)
    reviewed: str = ""


def _z_rotation(nz: np.ndarray) -> np.ndarray:
    """A rotation whose z column is ``nz`` (roll from ``DEFAULT_ROB``, or x where parallel)."""
    try:
        return tool_rotation(nz, DEFAULT_ROB)
    except ValueError:
        return tool_rotation(nz, (1.0, 0.0, 0.0))


class ReviewData:
    """The shared, read-mostly state of a review: the samples and the comparisons.

    ``store`` is an open :class:`annotator.store.LabelStore` (writable to accept/correct).
    ``against``: one or two selectors (default: the report's default). The primary comparison is
    ``against[0]`` vs ``model=model_id``; extras: ``against[1]`` vs the model, ``against[0]``
    vs ``against[1]`` (human disagreement), and ``against[0]`` vs each of ``compare_models``.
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
        from annotator.report import compare_model, default_against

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
        has_cloud = {}
        for fid in dict.fromkeys(comp.frame_ids):
            has_cloud[fid] = bool(self.store.frame_info(fid).has_cloud)
        samples = []
        for i in range(comp.n):
            a, b = comp.a_labels[i], comp.b_labels[i]
            extra: dict[str, tuple[float, float] | None] = {}
            for name, lookup, c in lookups:
                j = lookup.get(a.key)  # paired rows share their (frame, ROI) key
                extra[name] = None if j is None else (float(c.position_m[j]), float(c.angle_deg[j]))
            samples.append(ReviewSample(
                i, a.frame_id, a.roi_id, comp.splits[i], a.annotator or a.source, a, b,
                float(comp.position_m[i]), float(comp.angle_deg[i]), float(score[i]),
                has_cloud=has_cloud[a.frame_id], extra=extra,
            ))
        self.samples: list[ReviewSample] = samples
        self.splits = split_order(comp.splits)
        self.annotators = sorted({s.annotator for s in samples})

    # --- summaries -----------------------------------------------------------------------

    def comparisons(self) -> list[tuple[str, Comparison]]:
        """(name, comparison) of the primary and every extra comparison."""
        return [(f"{self.against[0]} vs {self.model}", self.primary), *self.extras]

    def summary_markdown(self) -> str:
        """Table-2 style summary per split of every comparison (Markdown)."""
        lines = ["| comparison | split | n | position (m) | angle (°) |", "|---|---|---|---|---|"]
        for name, comp in self.comparisons():
            parts = comp.by_split()
            if len(parts) > 1:
                parts = {**parts, "all": comp}
            for split, c in parts.items():
                s = c.summary
                lines.append(f"| {name} | {split or '-'} | {s.n} | {s.position_text()} | {s.angle_text()} |")
        return "\n".join(lines)

    def histogram_image(self, dpi: int = 70) -> np.ndarray:
        """(H, W, 3) uint8: the primary comparison's error histograms per split (Fig. 12)."""
        fig = histogram_figure(self.primary.by_split(), width_in=6.0, row_height_in=1.8, dpi=dpi)
        return figure_to_rgb(fig)

    # --- accept / correct --------------------------------------------------------------

    def accept(self, index: int) -> Any:
        """Save sample ``index``'s prediction as the reviewer's demonstration ("model:ID")."""
        s = self.samples[index]
        demo = self._save(s, s.predicted.p0, s.predicted.nz, f"model:{self.model_id}", "accepted in review")
        s.reviewed = "accepted"
        return demo

    def correct(self, index: int, p0: Any, nz: Any) -> Any:
        """Save a corrected plane (p0 m, nz, camera frame) for sample ``index`` ("model:ID corrected")."""
        s = self.samples[index]
        demo = self._save(s, p0, nz, f"model:{self.model_id} corrected", "corrected in review")
        s.reviewed = "corrected"
        return demo

    def _save(self, s: ReviewSample, p0: Any, nz: Any, provenance: str, comment: str) -> Any:
        try:
            plane = CuttingPlane(p0, nz)
        except ValueError as exc:
            raise AnnotatorError(f"frame {s.frame_id} ROI {s.roi_id}: cannot save this plane: {exc}") from None
        with self.lock:
            return self.store.add_demonstration(
                s.frame_id, s.roi_id, plane.p0, plane.nz, annotator=self.reviewer, round=self.round,
                status="ok", comment=comment, provenance=provenance,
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
        """Change filters (None/"" for split/annotator = all); keeps the current sample if visible."""
        if split is not ...:
            self.split = split or None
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
        """0-based position of the current sample in ``rows``."""
        return None if self.current is None else self.rows.index(self.current)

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
        pos = self.position if self.current in self.rows else -1
        return self.select_row((pos if pos is not None else 0) + delta)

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

    # --- table -----------------------------------------------------------------------------

    def page_rows(self, page_size: int = 15) -> tuple[int, list[int]]:
        """(first row position, sample indices) of the table page holding the current sample."""
        pos = self.position if self.current in self.rows else 0
        pos = pos or 0
        start = (pos // page_size) * page_size
        return start, self.rows[start:start + page_size]

    def table_html(self, page_size: int = 15) -> str:
        """The sample table page around the current sample (HTML), current row highlighted."""
        start, rows = self.page_rows(page_size)
        samples = self.data.samples
        extra_names = [n for n, _ in self.data.extras]
        short = [n.replace(" vs ", "/") for n in extra_names]
        head = ["#", "frame", "ROI", "split", "annotator", "pos mm", "ang °"]
        head += [f"{s} mm" for s in short] + [f"{s} °" for s in short] + ["review"]
        out = ['<div style="font-size:0.72em;overflow-x:auto"><table style="border-collapse:collapse;width:100%">',
               "<tr>" + "".join(f'<th style="text-align:left;padding:1px 3px">{html.escape(h)}</th>' for h in head) + "</tr>"]
        for r, i in enumerate(rows):
            s = samples[i]
            bg = "background:#ffe9a8;" if i == self.current else ""
            cells = [str(start + r + 1), s.frame_id, s.roi_id, s.split or "-", s.annotator,
                     f"{s.position_m * 1000:.1f}", f"{s.angle_deg:.2f}"]
            ex = [s.extra.get(n) for n in extra_names]
            cells += [("-" if e is None else f"{e[0] * 1000:.1f}") for e in ex]
            cells += [("-" if e is None else f"{e[1]:.2f}") for e in ex]
            cells.append(s.reviewed)
            out.append(f'<tr style="{bg}">' + "".join(
                f'<td style="padding:1px 3px">{html.escape(c)}</td>' for c in cells) + "</tr>")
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
        lines = [
            f"**{s.frame_id}** ROI `{s.roi_id}` · split {s.split or '-'} · {s.annotator}  ",
            f"row {pos + 1 if pos is not None else '-'} of {len(self.rows)}"
            + (f" · {self.jump_label()}" if self.jump_label() else ""),
            "",
            f"<span style='color:#2864e6'>■ demonstrated</span> {self.data.against[0]} · "
            f"<span style='color:#e62828'>■ predicted</span> {self.data.model}",
            "",
            f"**position error {s.position_m * 1000:.1f} mm · angle error {s.angle_deg:.2f}°**",
        ]
        for name, e in s.extra.items():
            if e is not None:
                lines.append(f"- {name}: {e[0] * 1000:.1f} mm, {e[1]:.2f}°")
        if not s.has_cloud:
            lines.append("\n_No cloud for this frame: planes and numbers only._")
        if s.reviewed:
            lines.append(f"\n_{s.reviewed} by {self.data.reviewer}_")
        return "\n".join(lines)


# --- the viser layer -------------------------------------------------------------------------


class _ClientUI:
    """The GUI and scene of one browser tab."""

    def __init__(self, app: "ReviewApp", client: Any) -> None:
        self.app = app
        self.client = client
        self.view = ReviewView(app.data)
        self.lock = threading.RLock()
        self.gizmo_pose: tuple[np.ndarray, np.ndarray] | None = None  # (position, wxyz) in camera frame
        self._cloud_frame: str | None = None
        self.last_switch_ms = 0.0
        self.closed = False
        self._correcting: int | None = None  # sample index whose correction gizmo is out
        self.executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix=f"review-client{client.client_id}")
        data = app.data
        gui, scene = client.gui, client.scene

        gui.configure_theme(control_width="large")
        self.info = gui.add_markdown("")
        with gui.add_folder("Navigate"):
            self.b_prev_next = gui.add_button_group("Step", ["◀ prev", "next ▶"])
            self.b_jump = gui.add_button_group("Jump (Fig. 13)", ["best", "median", "worst"])
            self.b_worst_first = gui.add_button("Step through worst first")
            self.row_number = gui.add_number("Row", initial_value=1, min=1, step=1)
        with gui.add_folder("Table"):
            self.sort = gui.add_dropdown("Sort by", SORTS, initial_value="score")
            self.descending = gui.add_checkbox("Largest error first", initial_value=True)
            self.f_split = gui.add_dropdown("Split", ["all", *[s or "(none)" for s in data.splits]], initial_value="all")
            self.f_annotator = gui.add_dropdown("Annotator", ["all", *data.annotators], initial_value="all")
            self.f_frame = gui.add_text("Frame contains", initial_value="")
            self.f_pos = gui.add_number("Min position (mm)", initial_value=0.0, min=0.0, step=0.5)
            self.f_ang = gui.add_number("Min angle (°)", initial_value=0.0, min=0.0, step=0.5)
            self.table = gui.add_html("")
        with gui.add_folder("Accept / correct"):
            self.b_accept = gui.add_button("Accept prediction", hint=f"save it as {data.reviewer}'s demonstration")
            self.b_correct = gui.add_button("Correct: drag the tool", hint="gizmo at the prediction")
            self.b_save = gui.add_button("Save correction", disabled=True)
            self.review_status = gui.add_markdown("")
        with gui.add_folder("Display"):
            self.show_demo = gui.add_checkbox("Demonstrated (blue)", initial_value=True)
            self.show_pred = gui.add_checkbox("Predicted (red)", initial_value=True)
            self.tool_at = gui.add_dropdown("Scissor mesh at", ["none", "demonstrated", "predicted"], initial_value="none",
                                            disabled=not app.has_scissor_mesh)
            self.show_cloud = gui.add_checkbox("Cloud", initial_value=True)
        with gui.add_folder("Statistics", expand_by_default=False):
            gui.add_markdown(data.summary_markdown())
            gui.add_image(app.histogram, label="errors per split (Fig. 12)", format="png")

        # scene: a parent frame holding the sample in its camera frame, centred on demo P0.
        self.root = scene.add_frame("/sample", show_axes=False, wxyz=_CAM_TO_WORLD_WXYZ)
        self.planes: dict[str, Any] = {}
        self.tool = None
        if app.has_scissor_mesh:
            self.tool = draw_tool(scene, "/sample/tool")
            self.tool.visible = False
        self.gizmo = None
        self.cloud = None

        # Ordering: viser runs synchronous callbacks on a thread pool, where two quick clicks may
        # run in either order. These callbacks are coroutines (run on viser's event loop in
        # websocket-message order) that only queue the work on this tab's single worker thread.
        def queued(fn: Any, browser_only: bool = False) -> Any:
            async def cb(event: Any) -> None:
                # viser also runs input callbacks, with client_id None, when the server sets a
                # value (render sets the Row box): those would render a second time.
                if not (browser_only and event.client_id is None):
                    # the value now, in message order: the handle may hold a later one by the
                    # time the worker runs this
                    self._queue(fn, event.target.value)
            return cb

        self.b_prev_next.on_click(queued(lambda v: self._do(lambda: self.view.step(-1 if "prev" in v else 1))))
        self.b_jump.on_click(queued(lambda v: self._do(lambda: self.view.jump(v))))
        self.b_worst_first.on_click(queued(lambda _: self._do(self._worst_first)))
        self.row_number.on_update(queued(lambda v: self._do(lambda: self.view.select_row(int(v) - 1)), browser_only=True))
        for h in (self.sort, self.descending, self.f_split, self.f_annotator, self.f_frame, self.f_pos, self.f_ang):
            h.on_update(queued(lambda _: self._do(self._apply_filters), browser_only=True))
        for h in (self.show_demo, self.show_pred, self.tool_at, self.show_cloud):
            h.on_update(queued(lambda _: self._do(lambda: None), browser_only=True))
        self.b_accept.on_click(queued(lambda _: self._action(self.accept)))
        self.b_correct.on_click(queued(lambda _: self._do(self.start_correction)))
        self.b_save.on_click(queued(lambda _: self._action(self.save_correction)))
        self.render()

    # --- actions --------------------------------------------------------------------------

    def _queue(self, fn: Any, *args: Any) -> None:
        """Run ``fn(*args)`` on this tab's worker thread, after everything queued before it."""
        if not self.closed:
            try:
                self.executor.submit(self._guarded, fn, *args)
            except RuntimeError:  # shut down by a disconnect racing this event
                pass

    @staticmethod
    def _guarded(fn: Any, *args: Any) -> None:
        try:
            fn(*args)
        except Exception:  # keep the tab's worker alive; show it on the console
            import traceback

            traceback.print_exc()

    def wait_idle(self, timeout: float = 10.0) -> None:
        """Block until every queued action of this tab has run (tests, benchmarks)."""
        self.executor.submit(lambda: None).result(timeout=timeout)

    def close(self) -> None:
        with self.lock:
            self.closed = True
        self.executor.shutdown(wait=False, cancel_futures=True)

    def _do(self, fn: Any) -> None:
        with self.lock:
            if self.closed:  # a callback that raced the browser closing
                return
            fn()
            self.render()

    def _action(self, fn: Any) -> None:
        with self.lock:
            if self.closed:
                return
            try:
                fn()
            except AnnotatorError as exc:
                self.review_status.content = f"**Not saved:** {html.escape(str(exc))}"
            self.render()

    def _worst_first(self) -> None:
        self.sort.value = "score"
        self.descending.value = True
        self.view.worst_first()

    def _apply_filters(self) -> None:
        split = self.f_split.value
        self.view.set_filter(
            split=None if split == "all" else ("" if split == "(none)" else split),
            frame=self.f_frame.value,
            annotator=None if self.f_annotator.value == "all" else self.f_annotator.value,
            min_position_mm=float(self.f_pos.value or 0.0),
            min_angle_deg=float(self.f_ang.value or 0.0),
        )
        self.view.set_sort(self.sort.value, self.descending.value)

    def accept(self) -> Any:
        s = self.view.sample
        if s is None:
            return None
        demo = self.app.data.accept(s.index)
        self.review_status.content = f"Saved the prediction as {demo.annotator}'s round-{demo.round} label ({demo.provenance})."
        self._end_correction()
        return demo

    def start_correction(self) -> None:
        s = self.view.sample
        if s is None:
            return
        rot = _z_rotation(s.predicted.nz)
        wxyz = matrix_to_quaternion(rot)
        if self.gizmo is None:
            self.gizmo = self.client.scene.add_transform_controls(
                "/sample/gizmo", scale=0.1, position=tuple(s.predicted.p0), wxyz=tuple(wxyz))

            @self.gizmo.on_update
            def _(event: Any) -> None:
                with self.lock:
                    self.gizmo_pose = (np.asarray(self.gizmo.position, np.float64), np.asarray(self.gizmo.wxyz, np.float64))
        else:
            self.gizmo.position = tuple(s.predicted.p0)
            self.gizmo.wxyz = tuple(wxyz)
            self.gizmo.visible = True
        self.gizmo_pose = (np.asarray(s.predicted.p0, np.float64), np.asarray(wxyz, np.float64))
        self._correcting = s.index
        self.b_save.disabled = False
        self.review_status.content = "Drag the gizmo to the right cut, then **Save correction**."

    def save_correction(self) -> Any:
        if self.gizmo_pose is None or self._correcting is None:
            raise AnnotatorError("press 'Correct: drag the tool' first")
        # The handle holds the last pose received (viser applies updates in message order on its
        # event loop; only the callbacks run out of order on the thread pool).
        pos = np.asarray(self.gizmo.position, np.float64)
        nz = quaternion_to_matrix(np.asarray(self.gizmo.wxyz, np.float64))[:, 2]
        demo = self.app.data.correct(self._correcting, pos, nz)
        self.review_status.content = (f"Saved the corrected plane as {demo.annotator}'s round-{demo.round} label "
                                      f"({demo.provenance}).")
        self._end_correction()
        return demo

    def _end_correction(self) -> None:
        self._correcting = None
        self.gizmo_pose = None
        self.b_save.disabled = True
        if self.gizmo is not None:
            self.gizmo.visible = False

    # --- drawing ----------------------------------------------------------------------------

    def render(self) -> None:
        """Push the current sample to this client: scene nodes, info, table."""
        t0 = time.perf_counter()
        view = self.view
        s = view.sample
        if self._correcting is not None and (s is None or s.index != self._correcting):
            self._end_correction()
            self.review_status.content = "Correction dropped (another sample was selected)."
        self.info.content = view.info_markdown()
        self.table.content = view.table_html()
        if view.position is not None and int(self.row_number.value) != view.position + 1:
            self.row_number.value = view.position + 1
        self.b_accept.disabled = s is None
        self.b_correct.disabled = s is None
        if s is None:
            self.root.visible = False
            self.last_switch_ms = (time.perf_counter() - t0) * 1000
            return
        self.root.visible = True
        # world = R_cw (cam - demo_p0); the rotation R_cw was set with the node
        self.root.position = tuple(-_CAM_TO_WORLD @ np.asarray(s.demonstrated.p0, np.float64))
        for kind, lab, shown, color in (("demo", s.demonstrated, self.show_demo.value, DEMO_COLOR),
                                        ("pred", s.predicted, self.show_pred.value, PRED_COLOR)):
            old = self.planes.pop(kind, None)
            if shown:  # same node names: viser replaces the old nodes
                self.planes[kind] = draw_plane(self.client.scene, f"/sample/{kind}", lab.p0, lab.nz, color=color,
                                               point_color=color, radius=DISC_RADIUS_M, arrow_length=ARROW_LENGTH_M)
            elif old is not None:
                old.remove()
        if self.tool is not None:
            at = self.tool_at.value
            if at == "none":
                self.tool.visible = False
            else:
                lab = s.demonstrated if at == "demonstrated" else s.predicted
                self.tool.position = tuple(float(v) for v in lab.p0)
                self.tool.wxyz = tuple(float(v) for v in matrix_to_quaternion(_z_rotation(lab.nz)))
                self.tool.visible = True
        self._render_cloud(s)
        self.last_switch_ms = (time.perf_counter() - t0) * 1000
        if self.show_cloud.value:
            self.prefetch_neighbours()

    def _render_cloud(self, s: ReviewSample) -> None:
        want = s.frame_id if (s.has_cloud and self.show_cloud.value) else None
        if want == self._cloud_frame:
            return
        if self.cloud is not None:
            self.cloud.remove()
            self.cloud = None
        self._cloud_frame = want
        if want is None:
            return
        frame = self.app.prepared(want)
        self.cloud = draw_cloud(self.client.scene, "/sample/cloud", frame.points, frame.colors("rgb"), point_size=0.002,
                                assume_finite=True)

    def prefetch_neighbours(self) -> None:
        """Read the clouds of the rows before and after the current one in the background."""
        pos = self.view.position
        if pos is None:
            return
        samples = self.app.data.samples
        for p in (pos + 1, pos - 1):
            if 0 <= p < len(self.view.rows) and samples[self.view.rows[p]].has_cloud:
                self.app.prefetch(samples[self.view.rows[p]].frame_id)


class ReviewApp(FrameCache):
    """The review web app over an open store. ``clients`` maps client id -> its UI state.

    Start with :meth:`start` (or construct with ``start=True``); the server binds ``host``
    (127.0.0.1 unless told otherwise) on ``port`` (0 = a free port; see :attr:`port`).
    """

    def __init__(
        self, data: ReviewData, host: str = "127.0.0.1", port: int = 8080, *, verbose: bool = True, cache_frames: int = 6
    ) -> None:
        import viser

        self.data = data
        self.histogram = data.histogram_image()
        try:
            scissor_glb_bytes()
            self.has_scissor_mesh = True
        except AnnotatorError:
            self.has_scissor_mesh = False
        self.clients: dict[int, _ClientUI] = {}
        FrameCache.__init__(self, cache_frames, thread_name="review-prefetch")
        self.server = viser.ViserServer(host=host, port=port, label="annotator review", verbose=verbose)
        # Look at the sample (drawn around the origin) from the sensor's side, slightly above.
        self.server.initial_camera.up = (0.0, 0.0, 1.0)
        self.server.initial_camera.position = (0.16, -0.24, 0.2)
        self.server.initial_camera.look_at = (0.0, 0.0, 0.0)
        self.server.initial_camera.near = 0.005
        self.server.on_client_connect(self._on_connect)
        self.server.on_client_disconnect(self._on_disconnect)

    @property
    def port(self) -> int:
        return int(self.server.get_port())

    def _on_connect(self, client: Any) -> None:
        self.clients[client.client_id] = _ClientUI(self, client)

    def _on_disconnect(self, client: Any) -> None:
        ui = self.clients.pop(client.client_id, None)
        if ui is not None:
            ui.close()

    def _read_frame(self, frame_id: str) -> Any:
        return self.data.store.load_frame(frame_id)

    def stop(self) -> None:
        self._stop_prefetch()
        self.server.stop()


def serve_review(
    store_path: "str | Path",
    model_id: str,
    against: "Sequence[str] | None" = None,
    compare_models: Sequence[str] = (),
    *,
    reviewer: str = "reviewer",
    round: int = 1,
    host: str = "127.0.0.1",
    port: int = 8080,
) -> None:
    """Open the store, start the review app and serve until Ctrl-C."""
    from annotator.store import LabelStore

    if not Path(store_path).is_file():
        raise AnnotatorError(f"{store_path}: no such store file")
    warn_if_exposed(host)
    with LabelStore(store_path) as store:
        data = ReviewData(store, model_id, against or None, compare_models, reviewer=reviewer, round=round)
        app = ReviewApp(data, host=host, port=port)
        print(f"review: {data.primary.n} samples of model {model_id} against {data.against[0]}; "
              f"open {browser_url(host, app.port)}", flush=True)
        try:
            while True:
                time.sleep(1.0)
        except KeyboardInterrupt:
            pass
        finally:
            app.stop()
