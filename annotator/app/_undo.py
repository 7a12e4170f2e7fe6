"""Undo and redo of a labeling session, one action at a time per frame (private to
:mod:`annotator.app.session`): an edit (a placement, or one drag from grab to release) restores
the working plane before it; a save is undone by appending the previous version to the store's
append-only history again (or a "deleted" version), and redone by writing it again; undoing it
shows the plane that was saved, unsaved again. Removing an empty ROI is undone by adding it back
(same id and centre) with the plane it showed."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from annotator.app.state import Say

if TYPE_CHECKING:  # pragma: no cover
    from annotator.app.state import SessionState

__all__ = ["Edit", "UndoRedo", "Working"]


@dataclass
class Working:
    """The labeler's current plane for one ROI. ``placed``: it holds a plane a person gave
    (saved with one, or placed / moved in this session); ``dirty``: not saved yet."""

    p0: np.ndarray
    nz: np.ndarray
    placed: bool = False
    dirty: bool = False
    status: str | None = None
    comment: str = ""
    suggested: str | None = None  # the model whose suggestion the plane started from

    def copy(self) -> "Working":
        return replace(self, p0=self.p0.copy(), nz=self.nz.copy())


@dataclass
class Edit:
    """One undo step on a frame: an unsaved edit (``before``/``after`` working planes) or a
    save (``previous``: the store's version before it, ``written``: the version it wrote)."""

    kind: str  # "edit", "save" or "remove" (an empty ROI taken off the frame)
    roi_id: str
    before: Working | None = None
    after: Working | None = None
    previous: Any = None
    written: Any = None
    extra: dict = field(default_factory=dict)


class UndoRedo:
    """Undo / redo for :class:`~annotator.app.session.LabelingSession` (which it is mixed into:
    it uses the session's frame, working planes, stacks and store helpers)."""

    def undo(self) -> SessionState:
        """Step back one action on this frame (an edit, a drag, or a save)."""
        self._require_frame()
        self.end_move()
        stack = self._undo[self.frame_id]
        if not stack:
            self._say(Say.NOTHING_TO_UNDO)
            return self._publish()
        e = stack.pop()
        if e.kind == "edit":
            if e.before is None:  # a new ROI: drop its placement, keep the ROI (others may see it)
                center = self.ws.rois(self.frame_id)[e.roi_id]
                self.working[e.roi_id] = self._start(center)
            else:
                self.working[e.roi_id] = e.before.copy()
        elif e.kind == "remove":  # an empty ROI removed: back, with the plane it showed
            self.ws.restore_roi(self.frame_id, e.roi_id, e.extra["center"])
            self.working[e.roi_id] = e.before.copy()
        else:
            self._restore_version(e.roi_id, e.previous)
            # The plane that was saved, as it was before the save (unsaved again where it was
            # then), not the starting pose: Z once more undoes the edit itself.
            placed = e.before is not None and e.before.placed
            self.working[e.roi_id] = e.before.copy() if placed else self._from_store(e.roi_id, self.ws.rois(self.frame_id)[e.roi_id])
        self._redo[self.frame_id].append(e)
        self.selected = e.roi_id if e.roi_id in self.working else self.selected
        self._say(Say.UNDID, what="removal" if e.kind == "remove" else e.kind, roi=e.roi_id)
        return self._publish()

    def redo(self) -> SessionState:
        self._require_frame()
        self.end_move()
        stack = self._redo[self.frame_id]
        if not stack:
            self._say(Say.NOTHING_TO_REDO)
            return self._publish()
        e = stack.pop()
        if e.kind == "edit":
            self.working[e.roi_id] = e.after.copy()
        elif e.kind == "remove":
            if not self.ws.delete_empty_roi(self.frame_id, e.roi_id):
                self._say(Say.NOT_DELETED, "warning", roi=e.roi_id)
                return self._publish()
            del self.working[e.roi_id]
        else:
            d = e.written
            p0 = d.p0 if d.has_plane else None
            nz = d.nz if d.has_plane else None
            e.previous = self.ws.label(self.frame_id, e.roi_id, self.annotator)
            e.written = self.ws.write(self.frame_id, e.roi_id, p0, nz, d.status, d.comment, f"{self.provenance}: redo", self.annotator)
            self.working[e.roi_id] = self._from_store(e.roi_id, self.ws.rois(self.frame_id)[e.roi_id])
        self._undo[self.frame_id].append(e)
        self.selected = e.roi_id if e.roi_id in self.working else next(iter(self.working), None)
        self._say(Say.REDID, what="removal" if e.kind == "remove" else e.kind, roi=e.roi_id)
        return self._publish()

    def _restore_version(self, roi_id: str, previous: Any) -> None:
        """Make ``previous`` (a Demonstration or None) the latest version again."""
        fid = self.frame_id
        current = self.ws.label(fid, roi_id, self.annotator)
        prov = f"{self.provenance}: undo"
        if previous is None or previous.status == "deleted":
            if current is not None and current.status != "deleted":
                self.ws.write(fid, roi_id, None, None, "deleted", "", prov, self.annotator)
        else:
            p0 = previous.p0 if previous.has_plane else None
            nz = previous.nz if previous.has_plane else None
            self.ws.write(fid, roi_id, p0, nz, previous.status, previous.comment, prov, self.annotator)
