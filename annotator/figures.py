"""Figures and tables of comparisons: the paper's Fig. 12 histograms and its Table 2 summary.

- :func:`summary_table` is the one builder of "Table 2": mean (std) of the position error (m)
  and angle error (degrees) per split, in :func:`annotator.compare.split_order`, with an
  ``all`` row where a comparison spans several splits. It renders as Markdown, HTML or text
  lines; ``annotator report``, ``annotator agreement``, ``annotator evaluate`` and the review
  app all print it through here.
- :func:`histogram_figure` / :func:`save_histogram` / :func:`figure_to_rgb`: error histograms,
  one row per split or comparison (matplotlib's object API, no pyplot: thread safe).
- :func:`plane_views_figure`: crops with a demonstrated and a predicted plane side by side, one
  row per crop (the camera's view and an edge-on view of the demonstrated plane).
- :func:`loss_curve_figure`: a plane-regressor run's train / val loss per epoch (its loss.png);
  :func:`size_study_figure`: error against training-set size (paper Fig. 14).
- :func:`detector_loss_figure`: the ear detector's training loss per epoch (its run's loss.png).

Selection and pairing live in :mod:`annotator.compare`, which imports no matplotlib; this module
imports it only inside the figure functions.
"""

from __future__ import annotations

import html
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Union

import numpy as np

from annotator.compare import Comparison, split_name, split_order
from annotator.geometry import ErrorSummary

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

__all__ = [
    "SummaryRow",
    "SummaryTable",
    "detector_loss_figure",
    "figure_to_rgb",
    "histogram_figure",
    "loss_curve_figure",
    "plane_views_figure",
    "html_table",
    "markdown_table",
    "save_histogram",
    "size_study_figure",
    "summary_table",
]

#: Name of the row that summarises every split of a comparison.
ALL = "all"

#: What a table can be built from: one comparison, (name, comparison) pairs, or per-split
#: summaries (e.g. :func:`annotator.model.evaluate.evaluate`'s result: split -> as_dict()).
TableSource = Union[Comparison, Sequence[tuple[str, Comparison]], Mapping[str, Union[ErrorSummary, Mapping[str, Any]]]]


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A Markdown (GitHub) table of string cells."""
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def html_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """An HTML ``<table>`` of string cells (escaped)."""
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


@dataclass(frozen=True)
class SummaryRow:
    """One row of Table 2: ``comparison`` name ("" in a one-comparison table), ``split`` as
    printed (a split name, ``all``, or ``(no split)``) and its :class:`ErrorSummary`."""

    comparison: str
    split: str
    summary: ErrorSummary


@dataclass(frozen=True)
class SummaryTable:
    """Table 2 rows and their renderings. Position in metres, angle in degrees, mean (std)."""

    rows: tuple[SummaryRow, ...]

    @property
    def named(self) -> bool:
        """Whether the table has a comparison column (built from several named comparisons)."""
        return any(r.comparison for r in self.rows)

    def header(self) -> list[str]:
        cols = ["Split", "n", "Position error (m)", "Angle error (°)"]
        return (["Comparison"] + cols) if self.named else cols

    def cells(self, position_digits: int = 3, angle_digits: int = 3) -> list[list[str]]:
        """Rows as strings, in :meth:`header` order."""
        out = []
        for r in self.rows:
            cells = [r.split, str(r.summary.n), r.summary.position_text(position_digits),
                     r.summary.angle_text(angle_digits)]
            out.append(([r.comparison] + cells) if self.named else cells)
        return out

    def markdown(self, position_digits: int = 3) -> str:
        """A Markdown (GitHub) table."""
        return markdown_table(self.header(), self.cells(position_digits))

    def html(self, position_digits: int = 3) -> str:
        """An HTML ``<table>`` (cells escaped)."""
        return html_table(self.header(), self.cells(position_digits))

    def text(self, position_digits: int = 3, indent: str = "  ") -> str:
        """Plain lines for a terminal, e.g. ``       val: n = 64    0.013 (0.007) m, 4.566 (2.460)°``."""
        lines = []
        for r in self.rows:
            s = r.summary
            name = f"{r.comparison}  " if r.comparison else ""
            lines.append(f"{indent}{name}{r.split:>10}: n = {s.n:<5} "
                         f"{s.position_text(position_digits)} m, {s.angle_text()}°")
        return "\n".join(lines)


def _comparison_rows(name: str, comp: Comparison, total: bool | None) -> list[SummaryRow]:
    parts = comp.by_split()
    rows = [SummaryRow(name, split_name(s), c.summary) for s, c in parts.items()]
    if total or (total is None and len(parts) > 1):
        rows.append(SummaryRow(name, ALL, comp.summary))
    return rows


def _as_summary(value: "ErrorSummary | Mapping[str, Any]") -> ErrorSummary:
    if isinstance(value, ErrorSummary):
        return value
    return ErrorSummary(int(value["n"]), float(value["position_mae_m"]), float(value["position_std_m"]),
                        float(value["angle_mae_deg"]), float(value["angle_std_deg"]))


def summary_table(source: TableSource, *, total: bool | None = None) -> SummaryTable:
    """Build Table 2 (the one builder; see the module docstring).

    ``source``: a :class:`Comparison` (one row per split), a sequence of ``(name, Comparison)``
    (rows per comparison and split, with a comparison column), or a mapping split ->
    :class:`ErrorSummary` or its ``as_dict()`` (rows per split; no ``all`` row, the per-split
    summaries cannot be pooled). ``total``: add the ``all`` row of each comparison (default:
    where it spans more than one split).
    """
    if isinstance(source, Comparison):
        return SummaryTable(tuple(_comparison_rows("", source, total)))
    if isinstance(source, Mapping):
        return SummaryTable(tuple(SummaryRow("", split_name(s), _as_summary(source[s]))
                                  for s in split_order(source)))
    rows: list[SummaryRow] = []
    for name, comp in source:
        rows += _comparison_rows(str(name), comp, total)
    return SummaryTable(tuple(rows))


# --- histograms (paper Fig. 12) ------------------------------------------------------------


def _hist_bins(values: np.ndarray, bins: int) -> np.ndarray:
    hi = float(np.max(values)) if values.size else 1.0
    hi = hi if hi > 0 and math.isfinite(hi) else 1.0
    return np.linspace(0.0, hi * 1.0001, bins + 1)


def histogram_figure(
    comparisons: "Comparison | Mapping[str, Comparison]",
    *,
    bins: int = 30,
    title: str | None = None,
    width_in: float = 9.0,
    row_height_in: float = 2.4,
    dpi: int = 100,
) -> "Figure":
    """Histograms of position error (mm) and angle error (degrees), one row per comparison.

    Pass one :class:`Comparison` (one row), or a mapping label -> Comparison, e.g.
    ``comp.by_split()`` for the paper's Fig. 12 (train / val / test). Each panel marks the mean
    (solid) and prints ``mean (std)``. Returns a matplotlib Figure (no pyplot, thread safe).
    """
    from matplotlib.figure import Figure

    if isinstance(comparisons, Comparison):
        name = comparisons.split if comparisons.split else "all"
        comparisons = {name: comparisons}
    items = [(split_name(k), c) for k, c in comparisons.items()]
    if not items:
        raise ValueError("histogram_figure needs at least one comparison")
    colors = {"train": "#4c72b0", "val": "#dd8452", "test": "#55a868"}
    fig = Figure(figsize=(width_in, row_height_in * len(items) + (0.4 if title else 0.0)), dpi=dpi)
    axes = fig.subplots(len(items), 2, squeeze=False)
    for r, (name, comp) in enumerate(items):
        color = colors.get(name, "#8172b3")
        pos_mm = np.asarray(comp.position_m) * 1000.0
        ang = np.asarray(comp.angle_deg)
        s = comp.summary
        for c, (vals, unit, mean, std) in enumerate(
            [(pos_mm, "mm", s.position_mae_m * 1000, s.position_std_m * 1000),
             (ang, "°", s.angle_mae_deg, s.angle_std_deg)]
        ):
            ax = axes[r][c]
            if vals.size:
                ax.hist(vals, bins=_hist_bins(vals, bins), color=color, alpha=0.8, edgecolor="white", linewidth=0.4)
                ax.axvline(mean, color="black", linewidth=1.0)
                ax.text(0.98, 0.92, f"{mean:.2f} ({std:.2f}) {unit}\nn = {comp.n}", transform=ax.transAxes,
                        ha="right", va="top", fontsize=8,
                        bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "none"})
            else:
                ax.text(0.5, 0.5, "no pairs", transform=ax.transAxes, ha="center", va="center")
            kind = "Position error (mm)" if c == 0 else "Angle error (°)"
            ax.set_title(f"{name}: {kind}", fontsize=9)
            ax.set_ylabel("count", fontsize=8)
            ax.tick_params(labelsize=7)
            ax.set_xlim(left=0.0)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


def figure_to_rgb(fig: "Figure") -> np.ndarray:
    """Render a matplotlib Figure to an (H, W, 3) uint8 image (for ``gui.add_image``)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].copy()


def save_histogram(
    comparisons: "Comparison | Mapping[str, Comparison]", path: "str | Path", **kwargs: Any
) -> Path:
    """Write :func:`histogram_figure` as a PNG; returns the path."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = histogram_figure(comparisons, **kwargs)
    FigureCanvasAgg(fig).print_png(str(path))
    return path


# --- crops with planes -----------------------------------------------------------------------


def _edge_basis(nz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(across, up): unit vectors of a view that sees the plane of normal ``nz`` edge-on, ``up``
    = nz and ``across`` the in-plane direction nearest the camera's x axis."""
    up = np.asarray(nz, dtype=np.float64) / np.linalg.norm(nz)
    across = np.array([1.0, 0.0, 0.0]) - up[0] * up
    if np.linalg.norm(across) < 1e-6:
        across = np.array([0.0, 1.0, 0.0]) - up[1] * up
    return across / np.linalg.norm(across), up


def plane_views_figure(
    crops: Sequence[tuple[str, np.ndarray, np.ndarray, np.ndarray]],
    *,
    width_in: float = 9.0,
    row_height_in: float = 3.2,
    dpi: int = 100,
) -> "Figure":
    """One row per ``(title, points (n,3) m, demonstrated (6,), predicted (6,))``, planes ``[P0, nz]``
    in the points' frame (camera axes: x right, y down, z forward).

    Left: the camera's view (x, y), points coloured by the side of the demonstrated plane they
    lie on, P0 demonstrated (black x) and predicted (magenta +). Right: the demonstrated plane
    edge-on (its normal up, the in-plane axis nearest camera x across, depth dropped), where
    it is the black line and the predicted plane's slice through the predicted P0 the magenta
    one. Returns a matplotlib Figure (no pyplot).
    """
    from matplotlib.figure import Figure

    if not crops:
        raise ValueError("plane_views_figure needs at least one crop")
    fig = Figure(figsize=(width_in, row_height_in * len(crops)), dpi=dpi)
    axes = fig.subplots(len(crops), 2, squeeze=False)
    for r, (title, pts, demo, pred) in enumerate(crops):
        pts = np.asarray(pts, dtype=np.float64)
        demo, pred = np.asarray(demo, dtype=np.float64), np.asarray(pred, dtype=np.float64)
        side = (pts - demo[:3]) @ demo[3:] > 0
        colors = np.where(side, "#dd8452", "#4c72b0")
        ax = axes[r][0]
        ax.scatter(pts[:, 0] * 1000, pts[:, 1] * 1000, s=2, c=colors, linewidths=0)
        ax.plot(*(demo[:2] * 1000), "kx", ms=9, mew=2)
        ax.plot(*(pred[:2] * 1000), "m+", ms=11, mew=2)
        ax.set_title(f"{title}: camera view", fontsize=9)
        ax.invert_yaxis()
        across, up = _edge_basis(demo[3:])
        a, u = (pts - demo[:3]) @ across, (pts - demo[:3]) @ up
        ax2 = axes[r][1]
        ax2.scatter(a * 1000, u * 1000, s=2, c=colors, linewidths=0)
        span = np.array([a.min(), a.max()])
        ax2.plot(span * 1000, [0, 0], "k-", lw=1.5, label="demonstrated")
        # the predicted plane where it meets the view's plane through the predicted P0
        pa, pu = (pred[:3] - demo[:3]) @ across, (pred[:3] - demo[:3]) @ up
        na, nu = pred[3:] @ across, pred[3:] @ up
        if abs(nu) > 1e-6:
            ax2.plot(span * 1000, (pu - na / nu * (span - pa)) * 1000, "m-", lw=1.5, label="predicted")
        ax2.plot(0, 0, "kx", ms=9, mew=2)
        ax2.plot(pa * 1000, pu * 1000, "m+", ms=11, mew=2)
        ax2.set_title(f"{title}: demonstrated plane edge-on", fontsize=9)
        ax2.set_aspect("equal", adjustable="datalim")
        if r == 0:
            ax2.legend(fontsize=7, loc="lower right")
        for x in (ax, ax2):
            x.tick_params(labelsize=7)
            x.set_xlabel("mm", fontsize=7)
        ax.set_aspect("equal", adjustable="datalim")
    fig.tight_layout()
    return fig


# --- training runs ---------------------------------------------------------------------------


def _write_loss_png(fig: "Figure", ax: Any, ylabel: str, path: Path) -> Path:
    """Finish a loss-per-epoch plot (log scale, legend) and write it to ``path`` as a PNG."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    ax.set_yscale("log")
    ax.set_xlabel("epoch")
    ax.set_ylabel(ylabel)
    ax.legend()
    fig.tight_layout()
    FigureCanvasAgg(fig).print_png(str(path))
    return path


def loss_curve_figure(history: Sequence[Mapping[str, float]], path: "str | Path") -> Path:
    """Write a plane-regressor run's loss per epoch (``history`` rows with ``epoch``,
    ``train_loss`` and ``val_loss``, NaN without a val split) as a PNG (log scale); returns the path."""
    from matplotlib.figure import Figure

    path = Path(path)
    fig = Figure(figsize=(6, 4), dpi=100)
    ax = fig.subplots()
    ep = [h["epoch"] for h in history]
    ax.plot(ep, [h["train_loss"] for h in history], label="train")
    if any(not math.isnan(h["val_loss"]) for h in history):
        ax.plot(ep, [h["val_loss"] for h in history], label="val")
    return _write_loss_png(fig, ax, "loss (MSE, P0 / scale + nz)", path)


def size_study_figure(rows: Sequence[Mapping[str, float]], path: "str | Path") -> Path:
    """Write the training-set size study (paper Fig. 14) as a PNG: position error (m) and angle
    error (degrees), mean with std bars, against the number of training samples (log axis);
    ``rows`` with ``n_train``, ``position_mae_m``, ``position_std_m``, ``angle_mae_deg``,
    ``angle_std_deg``. Returns the path."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    path = Path(path)
    fig = Figure(figsize=(9, 3.5), dpi=100)
    a, b = fig.subplots(1, 2)
    n = [r["n_train"] for r in rows]
    a.errorbar(n, [r["position_mae_m"] for r in rows], [r["position_std_m"] for r in rows], marker="o")
    a.set_xlabel("training samples")
    a.set_ylabel("position error (m)")
    b.errorbar(n, [r["angle_mae_deg"] for r in rows], [r["angle_std_deg"] for r in rows], marker="o")
    b.set_xlabel("training samples")
    b.set_ylabel("angle error (°)")
    for ax in (a, b):
        ax.set_xscale("log")
    fig.tight_layout()
    FigureCanvasAgg(fig).print_png(str(path))
    return path


# --- the ear detector ------------------------------------------------------------------------


def detector_loss_figure(history: Sequence[Mapping[str, float]], path: "str | Path") -> Path:
    """Write the detector's training loss per epoch (``history`` rows with ``epoch``, ``loss``,
    ``heat_loss``, ``offset_loss``) as a PNG (log scale); returns the path."""
    from matplotlib.figure import Figure

    path = Path(path)
    fig = Figure(figsize=(6, 4), dpi=100)
    ax = fig.subplots()
    ep = [h["epoch"] + 1 for h in history]
    for key, label in (("loss", "total"), ("heat_loss", "heat-map (focal)"), ("offset_loss", "offsets (L1)")):
        ax.plot(ep, [max(h[key], 1e-6) for h in history], label=label)
    return _write_loss_png(fig, ax, "training loss", path)
