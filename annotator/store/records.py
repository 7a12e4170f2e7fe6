"""The store's record types (frozen dataclasses) and the validation of what goes into them.

Units and frames: positions (``p0``, ``center``, ``crop_center``) in metres and normals
(``nz``, unit length) in the camera frame of the frame they belong to; times in Unix seconds;
``inference_ms`` in milliseconds.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from annotator.errors import StoreError
from annotator.geometry import CuttingPlane, as_vec3
from annotator.store.status import STATUSES, Status

__all__ = [
    "Demonstration",
    "FrameInfo",
    "Prediction",
    "PredictionIn",
    "Reference",
    "Roi",
]

_NAN3 = np.full(3, np.nan)
_NAN3.setflags(write=False)
_BAD_ID = re.compile(r"[\x00-\x1f\x7f]")


def _ro(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=np.float64).reshape(3)
    a.setflags(write=False)
    return a


def _arr_eq(a: np.ndarray | None, b: np.ndarray | None) -> bool:
    if a is None or b is None:
        return a is b
    return bool(np.array_equal(a, b, equal_nan=True))


@dataclass(frozen=True, eq=False)
class Roi:
    """A region of interest on a frame (e.g. one ear): ``center`` (3,) float64 metres, camera frame;
    ``provenance`` who placed it ("" = a person or an import; ``model:NAME`` = a detector run)."""

    frame_id: str
    roi_id: str
    center: np.ndarray
    provenance: str = ""

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Roi):
            return NotImplemented
        return (self.frame_id, self.roi_id) == (other.frame_id, other.roi_id) and _arr_eq(self.center, other.center)

    def __hash__(self) -> int:
        return hash((self.frame_id, self.roi_id))


@dataclass(frozen=True, eq=False)
class Reference:
    """A reference (ground-truth) plane, e.g. from the synthetic generator. p0 m, nz unit."""

    frame_id: str
    roi_id: str
    p0: np.ndarray
    nz: np.ndarray

    @property
    def plane(self) -> CuttingPlane:
        return CuttingPlane(self.p0, self.nz)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Reference):
            return NotImplemented
        return (self.frame_id, self.roi_id) == (other.frame_id, other.roi_id) and _arr_eq(
            self.p0, other.p0
        ) and _arr_eq(self.nz, other.nz)

    def __hash__(self) -> int:
        return hash((self.frame_id, self.roi_id))


@dataclass(frozen=True, eq=False)
class Demonstration:
    """One version of a demonstrated cutting plane.

    ``p0`` (3,) m and ``nz`` (3,) unit normal as float64, NaN when the version carries no plane
    (``skip`` or ``deleted`` recorded without one). ``created_at`` Unix seconds. ``uid`` is
    unique per version across stores (merge dedups on it).
    """

    frame_id: str
    roi_id: str
    annotator: str
    round: int
    p0: np.ndarray
    nz: np.ndarray
    status: str
    comment: str
    created_at: float
    tool_version: str
    provenance: str
    uid: str

    @property
    def key(self) -> tuple[str, str, str, int]:
        """(frame_id, roi_id, annotator, round): the versions of one label share it."""
        return (self.frame_id, self.roi_id, self.annotator, self.round)

    @property
    def has_plane(self) -> bool:
        return bool(np.all(np.isfinite(self.p0)) and np.all(np.isfinite(self.nz)))

    @property
    def plane(self) -> CuttingPlane | None:
        """The plane, or None for a ``deleted`` version or one recorded without a plane."""
        if self.status == Status.DELETED or not self.has_plane:
            return None
        return CuttingPlane(self.p0, self.nz)

    def same_content(self, other: "Demonstration") -> bool:
        """Equal plane, status and comment (what a merge compares; ignores uid and times)."""
        return (
            self.key == other.key
            and self.status == other.status
            and self.comment == other.comment
            and _arr_eq(self.p0, other.p0)
            and _arr_eq(self.nz, other.nz)
        )

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Demonstration):
            return NotImplemented
        return self.uid == other.uid and self.same_content(other) and self.created_at == other.created_at

    def __hash__(self) -> int:
        return hash(self.uid)


@dataclass(frozen=True)
class PredictionIn:
    """One model prediction to store: plane (p0 m, nz), ``inference_ms`` (ms, None = unknown),
    ``crop_center`` (3,) m the crop sphere was centred on (None = unknown)."""

    frame_id: str
    roi_id: str
    p0: Any
    nz: Any
    inference_ms: float | None = None
    crop_center: Any = None


@dataclass(frozen=True, eq=False)
class Prediction:
    """A stored prediction. ``inference_ms`` NaN and ``crop_center`` NaN where unknown."""

    model_id: str
    frame_id: str
    roi_id: str
    p0: np.ndarray
    nz: np.ndarray
    inference_ms: float
    crop_center: np.ndarray
    created_at: float

    @property
    def plane(self) -> CuttingPlane:
        return CuttingPlane(self.p0, self.nz)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Prediction):
            return NotImplemented
        return (
            (self.model_id, self.frame_id, self.roi_id) == (other.model_id, other.frame_id, other.roi_id)
            and _arr_eq(self.p0, other.p0)
            and _arr_eq(self.nz, other.nz)
            and _arr_eq(self.crop_center, other.crop_center)
            and (self.inference_ms == other.inference_ms or (math.isnan(self.inference_ms) and math.isnan(other.inference_ms)))
        )

    def __hash__(self) -> int:
        return hash((self.model_id, self.frame_id, self.roi_id))


@dataclass(frozen=True)
class FrameInfo:
    """What the store knows about a frame without loading its cloud."""

    frame_id: str
    has_cloud: bool
    n_points: int
    n_valid: int
    shape: tuple[int, int] | None
    camera_id: str
    source: str
    group: str
    split: str
    metadata: dict[str, str] = field(default_factory=dict)
    capture_time: float | None = None
    added_at: float = 0.0
    digest: str = ""


# ---------------------------------------------------------------- validation helpers


def check_id(value: object, name: str) -> str:
    """A non-empty identifier without control characters (frame_id, roi_id, annotator, model_id)."""
    if not isinstance(value, str):
        raise StoreError(f"{name} must be a string, got {type(value).__name__}")
    if not value.strip():
        raise StoreError(f"{name} must not be empty")
    if value != value.strip():
        raise StoreError(f"{name} must not start or end with whitespace, got {value!r}")
    if _BAD_ID.search(value):
        raise StoreError(f"{name} must not contain control characters, got {value!r}")
    _check_utf8(value, name)
    return value


def _check_utf8(value: str, name: str) -> None:
    """Refuse text that cannot be stored as UTF-8 (e.g. a non-UTF-8 file name's surrogate escapes)."""
    try:
        value.encode("utf-8")
    except UnicodeEncodeError:
        raise StoreError(f"{name} is not valid UTF-8 text (from a file name in another encoding?): "
                         f"{value.encode('utf-8', 'surrogateescape').decode('utf-8', 'backslashreplace')!r}") from None


def check_text(value: object, name: str) -> str:
    if not isinstance(value, str):
        raise StoreError(f"{name} must be a string, got {type(value).__name__}")
    if "\x00" in value:
        raise StoreError(f"{name} must not contain NUL characters")
    _check_utf8(value, name)
    return value


def check_plane(p0: object, nz: object) -> CuttingPlane:
    """Validate through CuttingPlane; StoreError names the field (p0 or nz)."""
    try:
        return CuttingPlane(p0, nz)
    except (ValueError, TypeError) as exc:
        raise StoreError(f"invalid plane: {exc}") from exc


def check_vec3(value: object, name: str) -> np.ndarray:
    try:
        return as_vec3(value, name)
    except ValueError as exc:
        raise StoreError(str(exc)) from exc


def check_round(value: object) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise StoreError(f"round must be an integer >= 1, got {value!r}")
    if int(value) < 1:
        raise StoreError(f"round must be an integer >= 1, got {int(value)}")
    return int(value)


def check_status(value: object) -> str:
    if value not in STATUSES:
        raise StoreError(f"status must be one of {', '.join(STATUSES)}; got {value!r}")
    return str(value)


# ---------------------------------------------------------------- record <-> dict (journal)


def vec_or_none(a: np.ndarray) -> list[float] | None:
    return None if not np.all(np.isfinite(a)) else [float(x) for x in a]


def vec_from(v: object) -> np.ndarray:
    return _NAN3 if v is None else _ro(v)


def demo_from_dict(d: dict) -> Demonstration:
    return Demonstration(
        frame_id=d["frame_id"], roi_id=d["roi_id"], annotator=d["annotator"], round=int(d["round"]),
        p0=vec_from(d.get("p0")), nz=vec_from(d.get("nz")), status=d["status"], comment=d.get("comment", ""),
        created_at=float(d["created_at"]), tool_version=d.get("tool_version", ""),
        provenance=d.get("provenance", ""), uid=d["uid"],
    )


def demo_to_dict(x: Demonstration) -> dict:
    return {
        "k": "demo", "frame_id": x.frame_id, "roi_id": x.roi_id, "annotator": x.annotator, "round": x.round,
        "p0": vec_or_none(x.p0), "nz": vec_or_none(x.nz), "status": x.status, "comment": x.comment,
        "created_at": x.created_at, "tool_version": x.tool_version, "provenance": x.provenance, "uid": x.uid,
    }


def pred_from_dict(d: dict) -> Prediction:
    ms = d.get("inference_ms")
    return Prediction(
        model_id=d["model_id"], frame_id=d["frame_id"], roi_id=d["roi_id"], p0=_ro(d["p0"]), nz=_ro(d["nz"]),
        inference_ms=math.nan if ms is None else float(ms), crop_center=vec_from(d.get("crop_center")),
        created_at=float(d["created_at"]),
    )


def pred_to_dict(x: Prediction) -> dict:
    return {
        "k": "pred", "model_id": x.model_id, "frame_id": x.frame_id, "roi_id": x.roi_id,
        "p0": vec_or_none(x.p0), "nz": vec_or_none(x.nz),
        "inference_ms": None if math.isnan(x.inference_ms) else x.inference_ms,
        "crop_center": vec_or_none(x.crop_center), "created_at": x.created_at,
    }


def cloudless_frame_record(frame_id: str, source: str, added_at: float, group: str = "", split: str = "") -> dict:
    """The journal record of a frame without a cloud (planes-only samples); ``added_at`` Unix s."""
    return {
        "k": "frame", "frame_id": frame_id, "has_cloud": False, "cloud_file": "", "encoding": "",
        "n_points": 0, "n_valid": 0, "shape": None, "camera_id": "", "source": source, "group": group,
        "split": split, "metadata": {}, "capture_time": None, "added_at": added_at, "digest": "",
    }


def roi_from_dict(d: dict) -> Roi:
    return Roi(frame_id=d["frame_id"], roi_id=d["roi_id"], center=_ro(d["center"]), provenance=d.get("provenance") or "")


def ref_from_dict(d: dict) -> Reference:
    return Reference(frame_id=d["frame_id"], roi_id=d["roi_id"], p0=_ro(d["p0"]), nz=_ro(d["nz"]))


def info_from_dict(d: dict) -> FrameInfo:
    shape = d.get("shape")
    ct = d.get("capture_time")
    return FrameInfo(
        frame_id=d["frame_id"], has_cloud=bool(d["has_cloud"]), n_points=int(d["n_points"]),
        n_valid=int(d["n_valid"]), shape=None if not shape else (int(shape[0]), int(shape[1])),
        camera_id=d.get("camera_id", ""), source=d.get("source", ""), group=d.get("group", ""),
        split=d.get("split", ""), metadata=dict(d.get("metadata") or {}),
        capture_time=None if ct is None else float(ct), added_at=float(d.get("added_at", 0.0)),
        digest=d.get("digest", ""),
    )
