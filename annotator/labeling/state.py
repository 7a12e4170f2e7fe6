"""What a labeling session returns for a front end to draw: :class:`SessionState` (the frame,
its ROIs and their statuses, the tool, unsaved changes, messages), free of any UI.

A :class:`Message` says *what* happened (a :class:`Say` kind and its parameters), not how to put
it: each front end words it for its own controls (the desktop app:
:func:`annotator.app.wording.desktop_text`, clicks and keys; the VR page:
:mod:`annotator.app.vr.wording`, trigger, grip and buttons)."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any, Mapping

import numpy as np

from annotator.labeling.frames import PreparedFrame
from annotator.store.status import DECIDED

__all__ = ["Message", "RoiView", "Say", "SessionState"]


class Say(str, enum.Enum):
    """What a session call has to say, one kind per situation; the parameters each kind carries
    are named in its comment (lengths in mm, radii in m)."""

    OUTSIDE_CROP = "outside_crop"  # mm, radius_m: P0 left the crop sphere
    NONE_LEFT = "none_left"  # what ("unlabeled", "skip or unsure" ...), annotator, round
    BAD_RAY = "bad_ray"  # why: a malformed click / controller ray
    ROI_ADDED = "roi_added"  # roi: a pick on a frame without ROIs (or armed) added one
    NO_SELECTION = "no_selection"  # a pick with no ROI selected
    PICK_NOTHING_AHEAD = "pick_nothing_ahead"  # no cloud point in front of the ray's origin
    PICK_MISSED = "pick_missed"  # miss_mm, spacings, tol_mm: the ray passed no point closely enough
    NO_ROI_TO_MOVE = "no_roi_to_move"  # the tool moved on a frame without ROIs
    BAD_POSE = "bad_pose"  # why: a malformed tool pose
    DRAG_MOVED_P0 = "drag_moved_p0"  # roi, mm: one drag / grab moved P0 by more than a few cm
    POSE_TOO_FAR = "pose_too_far"  # max_m: a tool pose far from the cloud
    COMMENT_REFUSED = "comment_refused"  # reason
    SAVED = "saved"  # rois (comma-separated ids)
    NOTHING_TO_SAVE_NO_ROI = "nothing_to_save_no_roi"
    NOTHING_TO_SAVE_UNCHANGED = "nothing_to_save_unchanged"  # roi, status
    SUGGESTION_NOT_ACCEPTED = "suggestion_not_accepted"  # roi, model: save on an untouched suggestion
    NOT_PLACED = "not_placed"  # roi: save on an ROI nobody placed
    NO_ROI_SELECTED = "no_roi_selected"  # a mark with no ROI selected
    MARK_REFUSED = "mark_refused"  # status, reason
    UNSURE_NEEDS_PLANE = "unsure_needs_plane"  # roi
    MARKED = "marked"  # roi, status
    LABEL_DELETED = "label_deleted"  # roi
    ROI_REMOVED = "roi_removed"  # roi
    NOT_DELETED = "not_deleted"  # roi
    ADD_ROI_ARMED = "add_roi_armed"
    NO_SUCH_ROI = "no_such_roi"  # roi
    LABELING_AS = "labeling_as"  # annotator, round
    NOTHING_TO_UNDO = "nothing_to_undo"
    UNDID = "undid"  # what ("edit" or "save"), roi
    NOTHING_TO_REDO = "nothing_to_redo"
    REDID = "redid"  # what, roi
    NO_SUGGESTION = "no_suggestion"  # accept with no suggestion shown
    SUGGESTION_MOVED = "suggestion_moved"  # roi: accept after the labeler moved the suggested tool
    SUGGESTION_ACCEPTED = "suggestion_accepted"  # model, roi
    NOT_SAVED_OUTSIDE_CROP = "not_saved_outside_crop"  # roi, mm, radius_m: a label's P0 outside its crop sphere
    FRAME_SKIPPED = "frame_skipped"  # frame, reason: its cloud cannot be read (a damaged frame file)
    PROPOSAL_KEPT = "proposal_kept"  # roi: a detector's proposed ROI made a real one (accepted or saved)


@dataclass(frozen=True)
class Message:
    """What a call has to say: ``level`` "info", "warning" or "error"; ``kind`` and ``params``
    (JSON-ready numbers and text) for a front end to word."""

    level: str
    kind: Say
    params: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class RoiView:
    """One ROI as drawn: ``center`` (3,) m; ``status`` the saved one (None = unlabeled);
    ``p0`` / ``nz`` the working plane (None where nobody placed one); ``proposal`` a detector's
    proposal (``.model``, ``.score``) while the ROI is one, not yet in the store."""

    roi_id: str
    center: np.ndarray
    status: str | None
    dirty: bool
    comment: str
    p0: np.ndarray | None
    nz: np.ndarray | None
    proposal: Any = None


@dataclass(frozen=True)
class SessionState:
    """Everything a front end draws. ``tool_p0`` / ``tool_nz``: where the tool is (None when the
    frame has no ROI); ``tool_placed`` False while it shows a starting pose nobody placed."""

    annotator: str
    round: int
    index: int
    n_frames: int
    frame_id: str
    frame: PreparedFrame
    rois: tuple[RoiView, ...]
    selected: str | None
    tool_p0: np.ndarray | None
    tool_nz: np.ndarray | None
    tool_placed: bool
    #: The selected ROI's starting plane is a model's suggestion: (model, spread m, spread deg)
    #: (spreads NaN where unknown); ``tool_placed`` stays False until the labeler acts on it.
    suggestion: tuple[str, float, float] | None
    dirty: bool
    adding_roi: bool
    outside_crop: bool
    crop_radius_m: float
    crop_center: np.ndarray | None
    done: int
    total: int
    can_undo: bool
    can_redo: bool
    messages: tuple[Message, ...]
    version: int

    def roi(self, roi_id: str) -> RoiView | None:
        return next((r for r in self.rois if r.roi_id == roi_id), None)

    @property
    def labeled(self) -> bool:
        """Every ROI of the frame has a saved decision."""
        return bool(self.rois) and all(r.status in DECIDED for r in self.rois)
