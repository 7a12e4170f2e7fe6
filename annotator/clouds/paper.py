"""The paper's dataset layout: a directory of ``NAME.ply`` + ``NAME.json`` pairs.

``NAME.json`` is ``[{"pos": {"x", "y", "z"}, "orn": {"x", "y", "z", "w"}}, ...]`` (the layout
github.com/markpp/PoseFromPointClouds reads): ``pos`` = P0 in metres, ``orn`` (x, y, z) = the
cutting normal nz (normalised on reading; ``w`` is 0 and ignored), in the PLY's frame. One
entry per plane; several entries (several cuts in one cloud) and an empty list are allowed.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

import numpy as np

from annotator.atomic import atomic_write
from annotator.clouds._common import read_bytes
from annotator.clouds.frame import Frame
from annotator.clouds.ply import read_ply, write_ply
from annotator.errors import CloudReadError
from annotator.geometry import CuttingPlane

__all__ = ["LabeledFrame", "paper_plys", "read_paper_dir", "read_paper_json", "write_paper_json", "write_paper_sample"]

_NAME_RE = re.compile(r"^[^/\\\x00]+$")


@dataclass(frozen=True, eq=False)
class LabeledFrame:
    """A named cloud with its demonstrated cutting planes (empty for plain clouds).

    ``name``: the file stem, ``bagstem/topic/index`` for bag messages. Compared by identity, like
    Frame (compare ``frame.points`` and ``plane.as_array()`` to compare contents).
    """

    name: str
    frame: Frame
    planes: tuple[CuttingPlane, ...] = ()

    def __repr__(self) -> str:
        shape = f"{self.frame.shape[0]}x{self.frame.shape[1]}" if self.frame.shape else "unorganized"
        return (
            f"LabeledFrame(name={self.name!r}, points={self.frame.n_points} ({self.frame.n_valid} valid, "
            f"{shape}), planes={len(self.planes)})"
        )


def _vec(path: Path, entry: dict, key: str, i: int) -> list[float]:
    obj = entry.get(key)
    if not isinstance(obj, dict):
        raise CloudReadError(path, f"entry {i}: {key!r} must be an object with x, y, z, got {obj!r}"[:300])
    out = []
    for axis in "xyz":
        v = obj.get(axis)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise CloudReadError(path, f"entry {i}: {key}.{axis} must be a number, got {v!r}"[:300])
        if not math.isfinite(v):
            raise CloudReadError(path, f"entry {i}: {key}.{axis} is not finite ({v!r})")
        out.append(float(v))
    return out


#: Largest paper-layout label file read (a few planes take a few hundred bytes).
_MAX_LABEL_BYTES = 16 << 20


def read_paper_json(path: str | Path) -> tuple[CuttingPlane, ...]:
    """The planes of one ``NAME.json`` label file (CloudReadError for anything malformed)."""
    path = Path(path)
    try:
        text = read_bytes(path, _MAX_LABEL_BYTES)  # never a FIFO or a device
    except CloudReadError as exc:
        if exc.problem == "empty file":
            text = b""
        else:
            raise CloudReadError(path, f"cannot read label file: {exc.problem}") from exc
    if not text.strip():
        raise CloudReadError(path, "empty label file")
    try:
        doc = json.loads(text)
    except (ValueError, UnicodeDecodeError, RecursionError) as exc:
        raise CloudReadError(path, f"label file is not JSON: {str(exc)[:200]}") from exc
    if not isinstance(doc, list):
        raise CloudReadError(
            path, f'label file must be a list [{{"pos": {{x,y,z}}, "orn": {{x,y,z,w}}}}, ...], got {type(doc).__name__}'
        )
    planes = []
    for i, entry in enumerate(doc):
        if not isinstance(entry, dict):
            raise CloudReadError(path, f"entry {i} must be an object with 'pos' and 'orn', got {type(entry).__name__}")
        p0 = _vec(path, entry, "pos", i)
        nz = _vec(path, entry, "orn", i)
        try:
            planes.append(CuttingPlane(p0, nz))
        except ValueError as exc:
            raise CloudReadError(path, f"entry {i}: {exc}") from exc
    return tuple(planes)


def paper_plys(root: Path) -> list[Path]:
    """The ``NAME.ply`` files directly in ``root``, in sample-name order (plain string order of NAME)."""
    return sorted((p for p in root.iterdir() if p.suffix.lower() == ".ply" and p.is_file()), key=lambda p: p.stem)


def read_paper_dir(path: str | Path) -> list[LabeledFrame]:
    """Every ``NAME.ply`` + ``NAME.json`` pair in ``path`` (not recursive), sorted by name
    (plain string order). A PLY without its JSON is an error naming the PLY; JSON files without a
    PLY (e.g. an ``intrinsics.json``) are ignored."""
    root = Path(path)
    if not root.is_dir():
        raise CloudReadError(root, "not a directory" if root.exists() else "no such directory")
    plys = paper_plys(root)
    if not plys:
        raise CloudReadError(root, "no NAME.ply + NAME.json pairs in the directory")
    out = []
    for ply in plys:
        label = ply.with_suffix(".json")
        if not (label.exists() or label.is_symlink()):
            raise CloudReadError(ply, f"no label file {label.name} beside it (the paper layout pairs NAME.ply with NAME.json)")
        planes = read_paper_json(label)
        out.append(LabeledFrame(ply.stem, read_ply(ply), planes))
    return out


def _planes_list(planes: Iterable[CuttingPlane] | np.ndarray) -> list[CuttingPlane]:
    if isinstance(planes, np.ndarray):
        arr = np.asarray(planes, dtype=np.float64).reshape(-1, 6) if planes.size else np.zeros((0, 6))
        return [CuttingPlane.from_array(r) for r in arr]
    out = []
    for p in planes:
        out.append(p if isinstance(p, CuttingPlane) else CuttingPlane.from_array(p))
    return out


def write_paper_json(path: str | Path, planes: Iterable[CuttingPlane] | np.ndarray) -> Path:
    """Write planes as a paper-layout label file (float64 written exactly), atomically."""
    path = Path(path)
    doc = [
        {
            "pos": {"x": float(p.p0[0]), "y": float(p.p0[1]), "z": float(p.p0[2])},
            "orn": {"x": float(p.nz[0]), "y": float(p.nz[1]), "z": float(p.nz[2]), "w": 0},
        }
        for p in _planes_list(planes)
    ]
    with atomic_write(path, "w", encoding="utf-8") as fh:
        json.dump(doc, fh)
    return path


def write_paper_sample(
    directory: str | Path, name: str, frame: Frame, planes: Iterable[CuttingPlane] | np.ndarray
) -> Path:
    """Write ``NAME.ply`` (binary float32 xyz [+ rgb]) and ``NAME.json`` into ``directory`` (created
    if needed) and return ``directory``. ``planes``: CuttingPlanes or (N,6) ``[P0, nz]`` rows.
    ``read_paper_dir`` gives back the float32 points bit for bit and the planes to float64 precision."""
    if not isinstance(name, str) or not _NAME_RE.match(name) or name in (".", ".."):
        raise ValueError(f"sample name must be a plain file name, got {name!r}")
    directory = Path(directory)
    plane_list = _planes_list(planes)  # validate before writing anything
    write_ply(directory / f"{name}.ply", frame)
    write_paper_json(directory / f"{name}.json", plane_list)
    return directory
