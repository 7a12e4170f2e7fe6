"""The frame list panel of the labeling app: index, frame id and per-ROI status, filtered by
status, one page at a time; a row's button opens that frame. Each row shows its statuses as
marks (✓ ok, ? unsure, ⤼ skip, ○ unlabeled) and its button's colour (green: every ROI decided,
yellow: one unsure, grey: something left); the frame you are on is marked ▶ and blue."""

from __future__ import annotations

from typing import Any

from annotator.app.web.shell import on_event
from annotator.store.status import Status

__all__ = ["FrameList", "FILTERS", "MARKS", "row_label", "row_color"]

#: filter label -> the ROI statuses a frame must have one of (None: every frame).
FILTERS: dict[str, tuple[str, ...] | None] = {
    "all": None,
    Status.UNLABELED: (Status.UNLABELED,),
    Status.UNSURE: (Status.UNSURE,),
    Status.SKIP: (Status.SKIP,),
    Status.OK: (Status.OK,),
    "unsure or skip": (Status.UNSURE, Status.SKIP),
}
PAGE = 10
#: status -> the mark a row shows before the ROI's id.
MARKS = {Status.OK: "✓", Status.UNSURE: "?", Status.SKIP: "⤼", Status.UNLABELED: "○"}


def row_label(index: int, frame_id: str, statuses: dict[str, str], current: bool) -> str:
    """A frame-list row: ``▶`` on the current frame, the 1-based index, the id, each ROI's mark."""
    rois = " ".join(f"{MARKS.get(st, st)} {r}" for r, st in statuses.items()) or "no ROI"
    return f"{'▶ ' if current else ''}#{index + 1} {frame_id} · {rois}"[:120]


def row_color(statuses: dict[str, str], current: bool) -> str:
    """The row button's colour: blue on the current frame, else green when every ROI is decided
    (ok / skip), yellow with one unsure, grey while any is unlabeled (or there is none)."""
    if current:
        return "blue"
    values = set(statuses.values())
    if not values or Status.UNLABELED in values:
        return "gray"
    return "yellow" if Status.UNSURE in values else "green"


class FrameList:
    """Rows of ``desk``'s frames for its annotator (``desk``: a DesktopClient)."""

    def __init__(self, desk: Any, gui: Any) -> None:
        self.desk = desk
        self.gui = gui
        self.page = 0
        self.buttons: list[Any] = []
        self._shown: tuple | None = None
        with gui.add_folder("Frame list", expand_by_default=False) as folder:
            self.folder = folder
            self.filter = gui.add_dropdown("Show", options=tuple(FILTERS), initial_value="all",
                                           hint="which frames to list; U goes to the next frame of this filter (all: unlabeled)")
            self.filter.on_update(on_event(desk.worker, self._refilter))
            self.summary = gui.add_markdown("")
            self.b_prev = gui.add_button("◀ page")
            self.b_prev.on_click(on_event(desk.worker, self.turn, -1))
            self.b_next = gui.add_button("page ▶")
            self.b_next.on_click(on_event(desk.worker, self.turn, 1))

    def seek_statuses(self) -> tuple[str, ...]:
        """The statuses U looks for: the filter's, or unlabeled for "all"."""
        return FILTERS.get(str(self.filter.value)) or (Status.UNLABELED,)

    def matching(self) -> "range | list[int]":
        """Indices (into the session order) of the frames the filter lists (the workspace's
        cached index: nothing is scanned per page or switch)."""
        return self.desk.app.workspace.matching(self.desk.annotator, FILTERS.get(str(self.filter.value)))

    def rows(self) -> list[tuple[int, str, dict[str, str]]]:
        """Every listed row: (index, frame id, roi -> status)."""
        return self._rows(self.matching())

    def _rows(self, indices) -> list[tuple[int, str, dict[str, str]]]:
        ws = self.desk.app.workspace
        return [(i, ws.order[i], ws.statuses(ws.order[i], self.desk.annotator)) for i in indices]

    def _refilter(self) -> None:
        self.page = 0
        self.refresh(force=True)

    def turn(self, step: int) -> None:
        self.page += step
        self.refresh(force=True)

    def refresh(self, force: bool = False) -> None:
        listed = self.matching()
        pages = max(1, -(-len(listed) // PAGE))
        self.page = max(0, min(self.page, pages - 1))
        page_rows = self._rows(listed[self.page * PAGE : (self.page + 1) * PAGE])
        current = self.desk.state.index if self.desk.state is not None else -1
        self.summary.content = f"{len(listed)} frames · page {self.page + 1} / {pages} · you are on #{current + 1}"
        looks = [(row_label(i, fid, st, i == current), row_color(st, i == current)) for i, fid, st in page_rows]
        # Rebuild the rows only when which frames they open changes (the filter, the page, a
        # status that moves a frame in or out of the filter); a frame switch or a new status
        # only relabels them in place: re-adding ten buttons costs more than the rest of a switch.
        key = (tuple(i for i, _fid, _st in page_rows), self.page, pages)
        if key != self._shown or force:
            self._shown = key
            with self.folder:
                for b in self.buttons:
                    b.remove()
                self.buttons = []
                for (i, _fid, _st), (label, color) in zip(page_rows, looks):
                    b = self.gui.add_button(label, color=color, order=self.b_next.order + 1 + len(self.buttons))
                    b.on_click(on_event(self.desk.worker, self._open, i))
                    self.buttons.append(b)
        else:
            for b, (label, color) in zip(self.buttons, looks):
                if b.label != label:
                    b.label = label
                if b.color != color:
                    b.color = color
        self.b_prev.disabled = self.page == 0
        self.b_next.disabled = self.page >= pages - 1

    def _open(self, index: int) -> None:
        self.desk.do(self.desk.session.open, index)
