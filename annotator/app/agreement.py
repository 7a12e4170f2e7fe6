"""The agreement panel of the labeling app (round 1 only: a blind round must not see it):
inter-rater error of two label sets by :mod:`annotator.compare`, as ``annotator agreement``."""

from __future__ import annotations

from typing import Any

from annotator.app.web.security import md_text
from annotator.app.web.shell import on_event

__all__ = ["AgreementPanel"]


class AgreementPanel:
    def __init__(self, desk: Any, gui: Any) -> None:
        self.desk = desk
        with gui.add_folder("Agreement", expand_by_default=False):
            self.a = gui.add_text("Set A", initial_value="round=1", hint="round=K, annotator=NAME[,round=K], model=ID or reference")
            self.b = gui.add_text("Set B", initial_value="round=2")
            button = gui.add_button("Compare A and B")
            button.on_click(on_event(desk.worker, self.show))
            self.md = gui.add_markdown("")
            self.img: Any = None

    def show(self) -> None:
        from annotator.compare import compare
        from annotator.figures import figure_to_rgb, histogram_figure

        ws = self.desk.app.workspace
        a, b = str(self.a.value).strip(), str(self.b.value).strip()
        with ws.lock:
            comp = compare(ws.store, a, b)
        s = comp.summary
        lines = [
            f"**{md_text(a)}** vs **{md_text(b)}**: {comp.n} pairs"
            + (f" ({comp.only_a} only in A, {comp.only_b} only in B)" if comp.only_a or comp.only_b else ""),
            "",
            "| n | position MAE (std) m | angle MAE (std) ° |",
            "|---|---|---|",
            f"| {s.n} | {s.position_text()} | {s.angle_text()} |" if comp.n else "| 0 | - | - |",
        ]
        if comp.n:
            lines += ["", "Worst pairs:", "", "| frame | ROI | position mm | angle ° |", "|---|---|---|---|"]
            for i in comp.worst(5):
                r = comp.row(i)
                lines.append(f"| {md_text(r['frame_id'])} | {md_text(r['roi_id'])} | {r['position_m'] * 1000:.1f} | {r['angle_deg']:.2f} |")
        self.md.content = "\n".join(lines)
        if comp.n:
            image = figure_to_rgb(histogram_figure(comp, width_in=5.0, row_height_in=2.0))
            if self.img is None:
                self.img = self.desk.client.gui.add_image(image, label="errors", format="png", order=self.md.order + 0.1)
            else:
                self.img.image = image
