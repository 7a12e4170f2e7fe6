"""What a labeling session returns for a front end to draw: :class:`SessionState` (the frame,
its ROIs and their statuses, the tool, unsaved changes, messages), free of any UI."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from annotator.app.frames import PreparedFrame
from annotator.app.workspace import DECIDED

__all__ = ["Message", "RoiView", "SessionState"]


@dataclass(frozen=True)
class Message:
    """What a call has to say: ``level`` "info", "warning" or "error"."""

    level: str
    text: str


@dataclass(frozen=True)
class RoiView:
    """One ROI as drawn: ``center`` (3,) m; ``status`` the saved one (None = unlabeled);
    ``p0`` / ``nz`` the working plane (None where nobody placed one)."""

    roi_id: str
    center: np.ndarray
    status: str | None
    dirty: bool
    comment: str
    p0: np.ndarray | None
    nz: np.ndarray | None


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
