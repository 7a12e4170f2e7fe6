"""The labeling rules, free of any UI: one :class:`LabelingSession` per browser or headset, on
the server's one :class:`~annotator.labeling.workspace.LabelingWorkspace` (the store side).

A front end (the viser desktop app, the WebXR page) only draws :class:`SessionState` and turns
its events into session calls; every rule about what is saved lives here:

- A label is written only for an ROI the labeler **placed** (a click on the cloud) or **moved**
  (the tool dragged or grabbed) in this session, or explicitly marked skip / unsure. Saving an
  untouched ROI writes nothing and says so (``state.messages``).
- A click counts only when its ray passes within :data:`CLICK_SPACINGS` median point spacings
  of a cloud point (P0 goes on the ray at its depth); else nothing moves and a message says why.
- Unsaved edits (placed or moved, not yet saved) are autosaved as status ok when the labeler
  switches frames, when the session closes (browser gone, server stopped); untouched ROIs never.
- Undo / redo step through this session's edits of a frame one at a time: a placement, one drag
  (consecutive moves until :meth:`LabelingSession.end_move`), a save (undone by appending the
  previous version to the store's append-only history).
- Blindness: a session reads only its own annotator's labels of its own round; rounds >= 2 show
  the frames in a seeded shuffle (:func:`~annotator.labeling.workspace.frame_order`).
- A model's suggestion (round 1) is a starting pose, never a label: it is saved only when
  accepted (:meth:`accept_suggestion`) or moved, with provenance saying which.

Positions: metres in the frame's camera frame; nz a unit vector. Calls on one session are not
thread-safe (a front end serialises them); the workspace serialises store access.
"""

from __future__ import annotations

from typing import Any, Iterable

import numpy as np

from annotator.errors import AnnotatorError
from annotator.labeling.frames import PreparedFrame
from annotator.labeling.picking import as_pose, as_ray, pick_point, roi_center_near, under_pointer
from annotator.labeling.state import Message, RoiView, Say, SessionState
from annotator.labeling.suggestions import Suggestions
from annotator.labeling.undo import Edit, UndoHistory, Working
from annotator.labeling.validate import BadMessage, check_annotator, valid_comment
from annotator.labeling.workspace import LabelingWorkspace
from annotator.store.provenance import serve_provenance
from annotator.store.status import DECIDED, MARK_STATUSES, Status

__all__ = ["CLICK_SPACINGS", "LabelingSession"]

#: A click ray must pass within this many median point spacings of a cloud point to count.
CLICK_SPACINGS = 3.0
#: A drag that moves P0 by more than this (m) says so in the panel (a drag meant to tilt, say).
DRAG_NOTE_M = 0.03
#: Tool poses further than this (m) from the cloud's bounding box are refused as malformed.
MAX_TOOL_DISTANCE_M = 2.0


class LabelingSession:
    """One labeler's state on a workspace: the open frame, its ROIs' working planes, the
    selection; the parts it owns: :attr:`history` (undo / redo, an :class:`UndoHistory`) and
    :attr:`suggestions` (the model's). Every public call returns the new :class:`SessionState`.

    ``source`` names the front end (``desktop``, ``vr``) in the labels' provenance; ``bound``:
    the browser's token binds the session to ``annotator`` (it may not switch names)."""

    def __init__(self, workspace: LabelingWorkspace, annotator: str, *, source: str = "desktop", bound: bool = False) -> None:
        self.ws = workspace
        self.annotator = check_annotator(annotator)
        self.source = source
        self.provenance = serve_provenance(source)
        self.index = -1
        self.frame_id: str | None = None
        self.frame: PreparedFrame | None = None
        self.working: dict[str, Working] = {}
        self.selected: str | None = None
        self.adding_roi = False
        self.history = UndoHistory(self, workspace)
        self.suggestions = Suggestions(workspace.suggestions)
        self._moving = self._was_outside = False
        self._messages: list[Message] = []
        self._version = 0
        self._state: SessionState | None = None
        self.closed = False
        self.bound = bool(bound)

    # ---- state ------------------------------------------------------------------------------
    @property
    def state(self) -> SessionState:
        if self._state is None:
            raise AnnotatorError("no frame open: call open() first")
        return self._state

    def _say(self, kind: Say, level: str = "info", **params: Any) -> None:
        self._messages.append(Message(level, kind, params))

    def _publish(self) -> SessionState:
        assert self.frame is not None and self.frame_id is not None
        self._version += 1
        rois = tuple(
            RoiView(
                rid, self.ws.rois(self.frame_id).get(rid, np.zeros(3)), w.status, w.dirty, w.comment,
                w.p0.copy() if w.placed else None, w.nz.copy() if w.placed else None, self.ws.proposal(self.frame_id, rid),
            )
            for rid, w in self.working.items()
        )
        w = self.working.get(self.selected) if self.selected else None
        center = self.ws.rois(self.frame_id).get(self.selected) if self.selected else None
        outside = bool(
            w is not None and center is not None and w.placed
            and float(np.linalg.norm(w.p0 - center)) > self.ws.crop_radius_m
        )
        if outside and not self._was_outside:  # once per crossing, not on every drag update
            self._say(Say.OUTSIDE_CROP, "warning", mm=float(np.linalg.norm(w.p0 - center)) * 1000,
                      radius_m=float(self.ws.crop_radius_m))
        self._was_outside = outside
        done, total = self.ws.progress(self.annotator)
        self._state = SessionState(
            annotator=self.annotator, round=self.ws.round, index=self.index, n_frames=len(self.ws.order),
            frame_id=self.frame_id, frame=self.frame, rois=rois, selected=self.selected,
            tool_p0=None if w is None else w.p0.copy(), tool_nz=None if w is None else w.nz.copy(),
            tool_placed=bool(w is not None and w.placed), suggestion=self.suggestions.shown(self.frame_id, self.selected, w), dirty=any(x.dirty for x in self.working.values()),
            adding_roi=self.adding_roi, outside_crop=outside, crop_radius_m=self.ws.crop_radius_m,
            crop_center=None if center is None else np.asarray(center).copy(), done=done, total=total,
            can_undo=self.history.can_undo(), can_redo=self.history.can_redo(),
            messages=tuple(self._messages), version=self._version,
        )
        self._messages = []
        return self._state

    def _require_frame(self) -> None:
        if self.frame is None:
            raise AnnotatorError("no frame open: call open() first")

    # ---- frames -------------------------------------------------------------------------------
    def first_index(self) -> int:
        """The first frame not fully labeled by this annotator (0 if all are)."""
        todo = self.ws.matching(self.annotator, (Status.UNLABELED,))
        return todo[0] if len(todo) else 0

    def open(self, index: int, step: int = 1) -> SessionState:
        """Open frame ``index`` of the order, autosaving the current one first. A frame whose
        cloud cannot be read (a damaged frame file) is skipped towards ``step``, with a notice."""
        if self.frame_id is not None:
            self._autosave()
        self.ws.refresh()
        n = len(self.ws.order)
        index, self.frame, skipped = self.ws.readable(max(0, min(int(index), n - 1)), step)
        fid = self.ws.order[index]
        for frame_id, reason in skipped:
            self._say(Say.FRAME_SKIPPED, "warning", frame=frame_id, reason=reason)
        self.index, self.frame_id = index, fid
        self.working = {rid: self.stored_pose(rid) for rid in self.ws.rois(fid)}
        self.selected = next((r for r, w in self.working.items() if w.status not in DECIDED), next(iter(self.working), None))
        self.adding_roi = False
        self._moving = False
        if n > 1:  # the frame a labeler likely opens next (after the last: the first, as U wraps)
            self.ws.frames.prefetch(self.ws.order[(index + 1) % n])
        return self._publish()

    def next_frame(self) -> SessionState:
        return self.open(min(self.index + 1, len(self.ws.order) - 1))

    def prev_frame(self) -> SessionState:
        return self.open(max(self.index - 1, 0), step=-1)

    def next_unlabeled(self, statuses: Iterable[str] = (Status.UNLABELED,)) -> SessionState:
        """The next frame (after this one, wrapping) with an ROI whose status is in
        ``statuses`` ("unlabeled", "unsure", "skip", "ok"); a frame without ROIs counts as
        unlabeled. Autosaves first."""
        want = tuple(sorted(set(statuses)))
        self._autosave()
        i = self.ws.next_matching(self.annotator, want, self.index)  # the workspace's index: no scan
        if i is not None:
            return self.open(i)
        what = " or ".join(want)
        self._say(Say.NONE_LEFT, what=what, annotator=self.annotator, round=int(self.ws.round))
        return self._publish()

    def stored_pose(self, roi_id: str) -> Working:
        """What ROI ``roi_id`` of the open frame shows from the store: this annotator's label
        (its plane, or its status on the starting pose), else the model's suggestion, else the
        starting pose."""
        d = self.ws.label(self.frame_id, roi_id, self.annotator)
        if d is not None and d.status != Status.DELETED:
            if d.has_plane:
                return Working(np.array(d.p0, dtype=np.float64), np.array(d.nz, dtype=np.float64), True, False, d.status, d.comment)
            return self.start_pose(roi_id, d.status, d.comment)
        return self.suggestions.opening(self.frame_id, roi_id, self.start_pose(roi_id))

    def start_pose(self, roi_id: str, status: str | None = None, comment: str = "") -> Working:
        """The starting pose of ROI ``roi_id`` of the open frame, nobody having placed it (the
        workspace's mean demonstrated plane, else the ROI centre and
        :func:`~annotator.labeling.workspace.default_normal`): not placed, not dirty."""
        assert self.frame is not None
        p0, nz = self.ws.start_plane(self.ws.rois(self.frame_id)[roi_id], self.frame.centroid, self.annotator)
        return Working(p0, nz, False, False, status, comment)

    # ---- placing and moving -------------------------------------------------------------------
    def click(self, origin: Any, direction: Any) -> SessionState:
        """A click ray (camera position, direction; metres, camera frame). On the cloud: adds an
        ROI there when "add ROI" is armed or the frame has none, else puts the selected ROI's P0
        under the pointer at the clicked point's depth (:func:`under_pointer`), nz kept. Off the
        cloud: nothing moves."""
        self._require_frame()
        assert self.frame is not None
        self.end_move()
        ray = as_ray(origin, direction)
        if isinstance(ray, str):
            self._say(Say.BAD_RAY, "error", why=ray)
            return self._publish()
        point = self._pick(*ray)
        if point is None:
            return self._publish()
        if self.adding_roi or not self.working:
            self.adding_roi = False
            center = roi_center_near(self.frame.points, point)
            roi_id = self.ws.add_roi(self.frame_id, center)
            self.working[roi_id] = Working(point.copy(), self.start_pose(roi_id).nz, True, True)
            self.history.record(Edit("edit", roi_id, None, self.working[roi_id].copy(), extra={"new_roi": True}))
            self.selected = roi_id
            self._say(Say.ROI_ADDED, roi=roi_id)
            return self._publish()
        if self.selected is None:
            self._say(Say.NO_SELECTION)
            return self._publish()
        self._edit(self.selected, point, self.working[self.selected].nz)
        return self._publish()

    def _pick(self, o: np.ndarray, d: np.ndarray) -> np.ndarray | None:
        """Where the click puts P0 (under the pointer at the picked point's depth), or None (with a
        message) when the ray passes no point within CLICK_SPACINGS median spacings (metres)."""
        assert self.frame is not None
        tol = CLICK_SPACINGS * self.frame.spacing
        i, miss = pick_point(self.frame.points, o, d, tol)
        if i is None and not np.isfinite(miss):
            self._say(Say.PICK_NOTHING_AHEAD, "warning")
        elif i is None:
            self._say(Say.PICK_MISSED, "warning", miss_mm=miss * 1000, spacings=CLICK_SPACINGS, tol_mm=tol * 1000)
        return None if i is None else under_pointer(self.frame.points[i], o, d)

    def move_tool(self, p0: Any, nz: Any, *, end: bool = False) -> SessionState:
        """The labeler moved the tool (a handle drag, a VR grab) to (p0, nz). Consecutive moves
        are one undo step until :meth:`end_move` (``end``: this move ends it)."""
        self._require_frame()
        if self.selected is None:
            self._say(Say.NO_ROI_TO_MOVE, "warning")
            return self._publish()
        pose = as_pose(p0, nz)
        if isinstance(pose, str):
            self._say(Say.BAD_POSE, "error", why=pose)
            return self._publish()
        p, n = pose
        assert self.frame is not None
        lo, hi = self.frame.bounds
        if np.any(p < lo - MAX_TOOL_DISTANCE_M) or np.any(p > hi + MAX_TOOL_DISTANCE_M):
            self._say(Say.POSE_TOO_FAR, "error", max_m=MAX_TOOL_DISTANCE_M)
            return self._publish()
        w = self.working[self.selected]
        if np.allclose(p, w.p0, atol=1e-9) and np.allclose(n, w.nz, atol=1e-9):
            if end:
                self.end_move()
            return self._publish()  # an echo of where the tool already is
        self._edit(self.selected, p, n, coalesce=self._moving)
        self._moving = True
        if end:
            self.end_move()
        return self._publish()

    def end_move(self) -> None:
        """A drag or grab ended: the next move starts a new undo step. One that moved P0 by more
        than :data:`DRAG_NOTE_M` says so (with the next state)."""
        e = self.history.last() if self._moving else None
        if e is not None and e.kind == "edit" and e.before is not None and e.after is not None:
            moved = float(np.linalg.norm(e.after.p0 - e.before.p0))
            if moved > DRAG_NOTE_M:
                self._say(Say.DRAG_MOVED_P0, roi=e.roi_id, mm=moved * 1000)
        self._moving = False

    def _edit(self, roi_id: str, p0: np.ndarray, nz: np.ndarray, coalesce: bool = False) -> None:
        assert self.frame_id is not None
        self.ws.make_real(self.frame_id, roi_id)  # the tool placed on a proposal: a real ROI
        w = self.working[roi_id]
        last = self.history.last()
        if coalesce and last is not None and last.kind == "edit" and last.roi_id == roi_id:
            entry = last
        else:
            entry = self.history.record(Edit("edit", roi_id, w.copy()))
        w.p0, w.nz, w.placed, w.dirty = np.array(p0, dtype=np.float64), np.array(nz, dtype=np.float64), True, True
        entry.after = w.copy()

    def set_comment(self, text: str) -> SessionState:
        """The comment of the selected ROI (saved with its next save or mark). On an ROI that
        is saved, a changed comment is an unsaved change."""
        self._require_frame()
        try:
            text = valid_comment(text)
        except BadMessage as exc:
            self._say(Say.COMMENT_REFUSED, "error", reason=str(exc))
            return self._publish()
        if self.selected is not None:
            w = self.working[self.selected]
            if text != w.comment:
                w.comment = text
                saved = self.ws.label(self.frame_id, self.selected, self.annotator)
                if w.placed and saved is not None and saved.status in DECIDED and text != saved.comment:
                    w.dirty = True
        return self._publish()

    # ---- saving -------------------------------------------------------------------------------
    def _write(self, roi_id: str, status: str, *, planeless: bool = False, accepted: bool = False) -> Any:
        assert self.frame_id is not None
        w = self.working[roi_id]
        if not planeless and (far := self.ws.outside_crop(self.frame_id, roi_id, w.p0)) is not None:
            self._say(Say.NOT_SAVED_OUTSIDE_CROP, "error", roi=roi_id, mm=far * 1000, radius_m=self.ws.crop_radius_m)
            return None
        previous = self.ws.label(self.frame_id, roi_id, self.annotator)
        p0, nz = (None, None) if planeless else (w.p0, w.nz)
        prov = (None if planeless else self.suggestions.provenance(w, accepted)) or self.provenance
        demo = self.ws.write(self.frame_id, roi_id, p0, nz, status, w.comment, prov, self.annotator)
        self.history.record(Edit("save", roi_id, w.copy(), None, previous, demo))
        w.dirty, w.status = False, status
        return demo

    def _autosave(self) -> list[str]:
        """Save every unsaved edit of the frame as ok; returns the ROIs saved."""
        self.end_move()
        dirty = [r for r, w in self.working.items() if w.dirty and w.placed]
        return [r for r in dirty if self._write(r, Status.OK) is not None]

    def save(self) -> SessionState:
        """Save the frame's unsaved edits (status ok). An ROI nobody placed or moved is never
        saved; the message says so."""
        self._require_frame()
        saved = self._autosave()
        w = self.working.get(self.selected) if self.selected else None
        if saved:
            self._say(Say.SAVED, rois=", ".join(saved))
        elif not self.working:
            self._say(Say.NOTHING_TO_SAVE_NO_ROI, "warning")
        elif w is not None and self.ws.make_real(self.frame_id, self.selected):
            self._say(Say.PROPOSAL_KEPT, roi=self.selected)
        elif w is not None and w.status in DECIDED:
            self._say(Say.NOTHING_TO_SAVE_UNCHANGED, roi=self.selected, status=w.status)
        elif w is not None and w.suggested:
            self._say(Say.SUGGESTION_NOT_ACCEPTED, "warning", roi=self.selected, model=w.suggested)
        else:
            self._say(Say.NOT_PLACED, "warning", roi=self.selected)
        return self._publish()

    def save_and_next(self) -> SessionState:
        """Save; then select the frame's next ROI without a decision, or, with none left, open
        the next frame not fully labeled. Stays put when nothing could be saved."""
        st = self.save()
        w = self.working.get(self.selected) if self.selected else None
        if w is None or w.status not in DECIDED:
            return st
        ids = list(self.working)
        i = ids.index(self.selected)
        todo = [r for r in ids[i + 1 :] + ids[:i] if self.working[r].status not in DECIDED]
        if todo:
            self.selected = todo[0]
            return self._publish()
        return self.next_unlabeled()

    def mark(self, status: str, comment: str | None = None) -> SessionState:
        """Save the selected ROI as ``skip`` (needs no plane) or ``unsure`` (needs a plane the
        labeler placed), with ``comment`` (default: the ROI's comment)."""
        self._require_frame()
        if status not in MARK_STATUSES:
            raise AnnotatorError(f"mark: status must be 'skip' or 'unsure', got {status!r}")
        self.end_move()
        if self.selected is None:
            self._say(Say.NO_ROI_SELECTED, "warning")
            return self._publish()
        w = self.working[self.selected]
        if comment is not None:
            try:
                w.comment = valid_comment(comment)
            except BadMessage as exc:
                self._say(Say.MARK_REFUSED, "error", status=status, reason=str(exc))
                return self._publish()
        if status == Status.UNSURE and not w.placed:
            self._say(Say.UNSURE_NEEDS_PLANE, "warning", roi=self.selected)
            return self._publish()
        if self._write(self.selected, status, planeless=not w.placed) is not None:
            self._say(Say.MARKED, roi=self.selected, status=status)
        return self._publish()

    def delete_label(self) -> SessionState:
        """Delete this annotator's label of the selected ROI; an ROI nobody has labelled is
        removed from the frame. Both are undoable."""
        self._require_frame()
        self.end_move()
        if self.selected is None:
            return self._publish()
        rid = self.selected
        current = self.ws.label(self.frame_id, rid, self.annotator)
        center = self.ws.rois(self.frame_id)[rid]
        if current is not None and current.status != Status.DELETED:
            self._write(rid, Status.DELETED, planeless=True)
            self.working[rid] = self.start_pose(rid)
            self._say(Say.LABEL_DELETED, roi=rid)
        elif self.ws.delete_empty_roi(self.frame_id, rid):
            self.history.record(Edit("remove", rid, self.working.pop(rid).copy(), extra={"center": center}))
            self.selected = next(iter(self.working), None)
            self._say(Say.ROI_REMOVED, roi=rid)
        else:
            self._say(Say.NOT_DELETED, "warning", roi=rid)
        return self._publish()

    # ---- undo, redo, suggestions -------------------------------------------------------------
    def undo(self) -> SessionState:
        """Step back one action on this frame (an edit, a drag, or a save)."""
        self._require_frame()
        self.end_move()
        e = self.history.undo()
        if e is None:
            self._say(Say.NOTHING_TO_UNDO)
        else:
            self.selected = e.roi_id if e.roi_id in self.working else self.selected
            self._say(Say.UNDID, what="removal" if e.kind == "remove" else e.kind, roi=e.roi_id)
        return self._publish()

    def redo(self) -> SessionState:
        """Do again what :meth:`undo` undid on this frame."""
        self._require_frame()
        self.end_move()
        e, done = self.history.redo()
        if e is None:
            self._say(Say.NOTHING_TO_REDO)
        elif not done:
            self._say(Say.NOT_DELETED, "warning", roi=e.roi_id)
        else:
            self.selected = e.roi_id if e.roi_id in self.working else next(iter(self.working), None)
            self._say(Say.REDID, what="removal" if e.kind == "remove" else e.kind, roi=e.roi_id)
        return self._publish()

    def accept_suggestion(self) -> SessionState:
        """Save the selected ROI's model suggestion as it is (status ok, provenance
        ``suggest:NAME accepted``): the explicit act that a suggestion needs to become a label.
        On a detector's proposed ROI without a suggestion: make it a real ROI (no label)."""
        self._require_frame()
        self.end_move()
        w = self.working.get(self.selected) if self.selected else None
        proposed = w is not None and self.ws.proposal(self.frame_id, self.selected) is not None
        if w is not None and not w.suggested and proposed:  # a detector's ROI: accepting makes it real
            self.ws.make_real(self.frame_id, self.selected)
            self._say(Say.PROPOSAL_KEPT, roi=self.selected)
        elif w is None or not w.suggested:
            self._say(Say.NO_SUGGESTION, "warning")
        elif w.placed:
            self._say(Say.SUGGESTION_MOVED, "warning", roi=self.selected)
        elif self._write(self.selected, Status.OK, accepted=True) is not None:  # else refused (outside the crop sphere)
            w.placed = True
            self._say(Say.SUGGESTION_ACCEPTED, model=w.suggested, roi=self.selected)
        return self._publish()

    # ---- ROIs ---------------------------------------------------------------------------------
    def arm_add_roi(self) -> SessionState:
        """The next click on the cloud adds an ROI (an ear) there."""
        self._require_frame()
        self.adding_roi = True
        self._say(Say.ADD_ROI_ARMED)
        return self._publish()

    def select_roi(self, roi_id: str) -> SessionState:
        self._require_frame()
        self.end_move()
        if roi_id in self.working:
            self.selected = roi_id
        else:
            self._say(Say.NO_SUCH_ROI, "warning", roi=str(roi_id))
        return self._publish()

    def next_roi(self) -> SessionState:
        ids = list(self.working)
        if ids:
            i = (ids.index(self.selected) + 1) % len(ids) if self.selected in ids else 0
            return self.select_roi(ids[i])
        return self._publish()

    def set_annotator(self, name: str) -> SessionState:
        """Label as ``name`` from now on (autosaving under the previous name); only ``name``'s
        labels of this round are shown from then on."""
        name = check_annotator(name)
        if name != self.annotator:
            if self.bound:
                raise AnnotatorError(f"your token binds the name {self.annotator!r}: you cannot label as {name!r}")
            if name in getattr(self.ws, "reserved_names", ()):
                raise AnnotatorError(f"the name {name!r} is bound to another person's token: choose another name")
            self._autosave()
            self.annotator = name
            self.history.clear()
            self.frame_id = None  # nothing left to autosave
            self.open(max(self.index, 0))
            self._say(Say.LABELING_AS, annotator=name, round=int(self.ws.round))
        return self._publish()

    def close(self) -> None:
        """The labeler left (browser closed, server stopping): autosave, then release."""
        if self.closed:
            return
        self.closed = True
        if self.frame_id is not None:
            self._autosave()
