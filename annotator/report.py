"""Error reports that can be shared without the app: PNG histograms + Markdown/HTML tables.

``build_report(store, model_id, against, out_dir)`` compares a model's predictions with a label
set (:mod:`annotator.compare`), per split, and writes into ``out_dir``:

- ``histograms.png``: position (mm) and angle (degrees) error histograms, one row per split
  (paper Fig. 12),
- ``report.md`` and ``report.html``: the Table-2 summary per split, mean (std), position in
  metres and angle in degrees, and the best / median / worst samples (paper Fig. 13).
"""

from __future__ import annotations

import html
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from annotator.compare import Comparison, Selector, compare_model, split_name
from annotator.figures import SummaryTable, html_table, markdown_table, save_histogram, summary_table

__all__ = ["Report", "build_report"]


@dataclass(frozen=True)
class Report:
    """What :func:`build_report` wrote and measured."""

    out_dir: Path
    markdown: Path
    html: Path
    histograms: Path
    comparison: Comparison
    by_split: dict[str, Comparison]

    @property
    def table(self) -> SummaryTable:
        """The Table-2 summary the report prints (:func:`annotator.figures.summary_table`)."""
        return summary_table(self.comparison)


def _sample_rows(comp: Comparison, k: int) -> list[list[str]]:
    rows = []
    for kind, idx in comp.best_median_worst(k).items():
        for i in idx:
            rows.append([kind, comp.a_labels[i].frame_id, comp.a_labels[i].roi_id,
                         f"{comp.position_m[i] * 1000:.1f}", f"{comp.angle_deg[i]:.2f}"])
    return rows


SAMPLE_HEADER = ["", "frame", "ROI", "position error (mm)", "angle error (°)"]


def build_report(
    store: Any,
    model_id: str,
    out_dir: "str | Path",
    against: "str | Selector | None" = None,
    *,
    samples: int = 4,
    title: str | None = None,
    histogram_path: "str | Path | None" = None,
    split_of: "dict[str, str] | None" = None,
) -> Report:
    """Compare ``model=model_id`` with ``against`` (default
    :func:`annotator.compare.default_against`) and write
    the report into ``out_dir`` (created). ``histogram_path`` overrides where the PNG goes;
    ``split_of`` (frame_id -> split) reports by a training set's splits, not the store's."""
    comp = compare_model(store, model_id, against, split_of=split_of)
    by_split = comp.by_split()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    title = title or f"Model {model_id} against {comp.a}"
    hist = save_histogram(by_split, histogram_path or out / "histograms.png", title=title)

    store_name = Path(str(getattr(store, "path", "store"))).name
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    table = summary_table(comp)
    unpaired = f"{comp.only_a} label(s) without a prediction, {comp.only_b} prediction(s) without a label"
    try:
        rel_hist = hist.resolve().relative_to(out.resolve()).as_posix()
    except ValueError:
        rel_hist = hist.resolve().as_posix()

    md = [f"# {title}", "",
          f"Store `{store_name}`, {comp.n} paired samples ({unpaired}); generated {stamp}.", "",
          "Mean (standard deviation) of the per-sample errors: position = distance between the P0s, "
          "angle = angle between the normals nz.", "",
          table.markdown(), "",
          f"![Error histograms per split]({rel_hist})", ""]
    page = [f"<h1>{html.escape(title)}</h1>",
            f"<p>Store <code>{html.escape(store_name)}</code>, {comp.n} paired samples "
            f"({html.escape(unpaired)}); generated {stamp}.</p>",
            "<p>Mean (standard deviation) of the per-sample errors: position = distance between the "
            "P0s, angle = angle between the normals nz.</p>",
            table.html(),
            f'<p><img src="{html.escape(rel_hist)}" alt="Error histograms per split" style="max-width:100%"></p>']
    for split, c in by_split.items():
        rows = _sample_rows(c, samples)
        name = split_name(split)
        md += [f"## {name}: best, median and worst samples", "", markdown_table(SAMPLE_HEADER, rows), ""]
        page += [f"<h2>{html.escape(name)}: best, median and worst samples</h2>", html_table(SAMPLE_HEADER, rows)]
    md_path = out / "report.md"
    md_path.write_text("\n".join(md), encoding="utf-8")
    html_path = out / "report.html"
    style = ("body{font-family:sans-serif;max-width:60em;margin:2em auto}"
             "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:.25em .6em;"
             "text-align:right}th{background:#eee}")
    html_path.write_text(
        f"<!doctype html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
        f"<style>{style}</style></head><body>" + "\n".join(page) + "</body></html>",
        encoding="utf-8",
    )
    return Report(out, md_path, html_path, hist, comp, by_split)
