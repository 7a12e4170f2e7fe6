"""Undo and redo of a labeling session, one action at a time per frame (:class:`UndoHistory`,
a part the session owns): an edit (a placement, or one drag from grab to release) restores
the working plane before it; a save is undone by appending the previous version to the store's
append-only history again (or a "deleted" version), and redone by writing it again; undoing it
shows the plane that was saved, unsaved again. Removing an empty ROI is undone by adding it back
(same id and centre) with the plane it showed."""

from __future__ import annotations

import collections
from dataclasses import dataclass, field, replace
from typing import Any, Protocol

import numpy as np

from annotator.store.status import Status

__all__ = ["Edit", "EditTarget", "LabelStoreSide", "UndoHistory", "Working"]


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


class LabelStoreSide(Protocol):
    """What undo / redo needs of the store side (a
    :class:`~annotator.labeling.workspace.LabelingWorkspace`)."""

    def label(self, fid: str, roi_id: str, annotator: str) -> Any | None: ...
    def write(self, fid: str, roi_id: str, p0: Any, nz: Any, status: str, comment: str, provenance: str,
              annotator: str) -> Any: ...
    def restore_roi(self, fid: str, roi_id: str, center: np.ndarray) -> None: ...
    def delete_empty_roi(self, fid: str, roi_id: str) -> bool: ...


class EditTarget(Protocol):
    """What undo / redo acts on (a :class:`~annotator.labeling.session.LabelingSession`): the
    open frame, its working planes, who labels, and the poses an ROI shows without an edit."""

    frame_id: str | None
    working: dict[str, Working]
    annotator: str
    provenance: str

    def start_pose(self, roi_id: str) -> Working:
        """The ROI's starting pose (nobody placed it): not placed, not dirty."""
        ...

    def stored_pose(self, roi_id: str) -> Working:
        """What the ROI shows from the store: the saved label, a suggestion, or the start."""
        ...


class UndoHistory:
    """The undo and redo stacks of one session, per frame, and the steps through them on
    ``target``'s open frame, writing through ``store``."""

    def __init__(self, target: EditTarget, store: LabelStoreSide) -> None:
        self._target = target
        self._store = store
        self._undo: dict[str, list[Edit]] = collections.defaultdict(list)
        self._redo: dict[str, list[Edit]] = collections.defaultdict(list)

    def record(self, edit: Edit) -> Edit:
        """``edit`` happened on the open frame: it is the next undo step; the redo stack is void."""
        fid = self._target.frame_id
        assert fid is not None
        self._undo[fid].append(edit)
        self._redo[fid].clear()
        return edit

    def last(self) -> Edit | None:
        """The open frame's latest undo step, or None."""
        stack = self._undo.get(self._target.frame_id) if self._target.frame_id is not None else None
        return stack[-1] if stack else None

    def can_undo(self) -> bool:
        return bool(self._undo.get(self._target.frame_id))

    def can_redo(self) -> bool:
        return bool(self._redo.get(self._target.frame_id))

    def clear(self) -> None:
        """Forget every frame's steps (the labeler changed names)."""
        self._undo.clear()
        self._redo.clear()

    def undo(self) -> Edit | None:
        """Step back one action on the open frame (an edit, a drag, a save, a removal); the step
        undone, or None when there is none."""
        t, ws, fid = self._target, self._store, self._target.frame_id
        assert fid is not None
        stack = self._undo[fid]
        if not stack:
            return None
        e = stack.pop()
        if e.kind == "edit":
            # A new ROI (no before): drop its placement, keep the ROI (others may see it).
            t.working[e.roi_id] = t.start_pose(e.roi_id) if e.before is None else e.before.copy()
        elif e.kind == "remove":  # an empty ROI removed: back, with the plane it showed
            ws.restore_roi(fid, e.roi_id, e.extra["center"])
            t.working[e.roi_id] = e.before.copy()
        else:
            self._restore_version(e.roi_id, e.previous)
            # The plane that was saved, as it was before the save (unsaved again where it was
            # then), not the starting pose: Z once more undoes the edit itself.
            placed = e.before is not None and e.before.placed
            t.working[e.roi_id] = e.before.copy() if placed else t.stored_pose(e.roi_id)
        self._redo[fid].append(e)
        return e

    def redo(self) -> tuple[Edit | None, bool]:
        """Do again what :meth:`undo` undid on the open frame: (the step, whether it was done);
        (None, False) when there is none. An empty ROI that can no longer be removed (someone
        labelled it meanwhile) is not, and its step is dropped."""
        t, ws, fid = self._target, self._store, self._target.frame_id
        assert fid is not None
        stack = self._redo[fid]
        if not stack:
            return None, False
        e = stack.pop()
        if e.kind == "edit":
            t.working[e.roi_id] = e.after.copy()
        elif e.kind == "remove":
            if not ws.delete_empty_roi(fid, e.roi_id):
                return e, False
            del t.working[e.roi_id]
        else:
            d = e.written
            p0 = d.p0 if d.has_plane else None
            nz = d.nz if d.has_plane else None
            e.previous = ws.label(fid, e.roi_id, t.annotator)
            e.written = ws.write(fid, e.roi_id, p0, nz, d.status, d.comment, f"{t.provenance}: redo", t.annotator)
            t.working[e.roi_id] = t.stored_pose(e.roi_id)
        self._undo[fid].append(e)
        return e, True

    def _restore_version(self, roi_id: str, previous: Any) -> None:
        """Make ``previous`` (a Demonstration or None) the latest version again."""
        t, ws, fid = self._target, self._store, self._target.frame_id
        current = ws.label(fid, roi_id, t.annotator)
        prov = f"{t.provenance}: undo"
        if previous is None or previous.status == Status.DELETED:
            if current is not None and current.status != Status.DELETED:
                ws.write(fid, roi_id, None, None, Status.DELETED, "", prov, t.annotator)
        else:
            p0 = previous.p0 if previous.has_plane else None
            nz = previous.nz if previous.has_plane else None
            ws.write(fid, roi_id, p0, nz, previous.status, previous.comment, prov, t.annotator)
