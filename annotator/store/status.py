"""Statuses: the one vocabulary of a label's stored status and of what an ROI shows for one
labeler, with the groups the rest of the code decides by. The strings are the ones on disk
(docs/store.md); every module compares with and builds from these names.

| Status      | Stored? | Meaning                                                           |
|-------------|---------|-------------------------------------------------------------------|
| ``ok``      | yes     | a plane the labeler stands behind                                 |
| ``unsure``  | yes     | a plane (or none) the labeler doubts                              |
| ``skip``    | yes     | no plane: the ROI cannot be labelled (no ear, occluded)           |
| ``deleted`` | yes     | the label withdrawn (the history keeps the versions before it)    |
| ``unlabeled`` | no    | an ROI without a live label of this labeler (what the apps show)  |
"""

from __future__ import annotations

from typing import Literal, get_args

__all__ = [
    "DECIDED",
    "MARK_STATUSES",
    "PLANELESS_STATUSES",
    "PLANE_STATUSES",
    "STATUSES",
    "Status",
    "StoredStatus",
]


class Status:
    """The status names (plain strings, as stored): ``Status.OK == "ok"``."""

    OK = "ok"
    UNSURE = "unsure"
    SKIP = "skip"
    DELETED = "deleted"
    UNLABELED = "unlabeled"


#: What a label may be stored with, as a type (the CLI's ``--status`` choices); equal to STATUSES.
StoredStatus = Literal["ok", "skip", "unsure", "deleted"]
#: Allowed demonstration statuses. ``deleted`` hides the label (the history keeps it).
STATUSES: tuple[str, ...] = (Status.OK, Status.SKIP, Status.UNSURE, Status.DELETED)
#: Statuses that may be recorded without a plane.
PLANELESS_STATUSES: tuple[str, ...] = (Status.SKIP, Status.DELETED)
#: Statuses whose plane is a label: compared, written to the paper layout, the detector's ears.
PLANE_STATUSES: tuple[str, ...] = (Status.OK, Status.UNSURE)
#: Statuses that decide an ROI (a label someone meant: a plane, or skip): nothing more to do there.
DECIDED: tuple[str, ...] = (Status.OK, Status.UNSURE, Status.SKIP)
#: What a labeler may mark an ROI as (the session's ``mark``, the VR page's buttons): ``skip``
#: needs no plane, ``unsure`` one the labeler placed.
MARK_STATUSES: tuple[str, ...] = (Status.SKIP, Status.UNSURE)

if get_args(StoredStatus) != STATUSES:  # pragma: no cover - a typo here would change the CLI
    raise AssertionError(f"StoredStatus {get_args(StoredStatus)} != STATUSES {STATUSES}")
