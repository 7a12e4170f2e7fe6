"""The training-set file (HDF5): the one place that reads, writes (atomically) and subsets it.

Layout, loadable with plain h5py/numpy; N samples, n points each (default 1024); "crop frame" =
camera frame minus ``offset`` (translation only):

==================  ===============  =========================================================
``points``          (N, n, 3) f4     the sampled crop, crop frame, metres
``p0``              (N, 3) f4        label P0, crop frame, metres
``nz``              (N, 3) f4        label unit normal (same in both frames)
``offset``          (N, 3) f8        camera-frame position of the crop-frame origin (the
                                     bounding-box centre of the sphere's points)
``crop_center``     (N, 3) f8        camera-frame centre of the crop sphere
``frame_id``        (N,) str         store frame id
``roi``             (N,) str         store ROI id
``group``           (N,) str         animal / scene group (splits never separate a group)
``split``           (N,) str         ``train`` / ``val`` / ``test`` / any ``--split`` name
``n_in_sphere``     (N,) i4          valid points inside the sphere
``resampled``       (N,) bool        fewer than n points: some drawn twice (with replacement)
``pool/points``     (M, 3) f4        every valid point within ``radius + jitter_m`` of the crop
                                     centre, relative to ``crop_center``, for all samples
``pool/start``,     (N,) i8          sample i owns ``pool/points[start[i]:start[i]+count[i]]``
``pool/count``
==================  ===============  =========================================================

File attributes: ``format`` ("annotator-trainset"), ``version``, the crop spec
(:class:`annotator.model.crop.CropSpec`: ``radius_m``, ``n_points``, ``sampling``), ``jitter_m``,
``seed``, ``label_source``, ``mirror_axis`` ("x"), and whatever else the exporter records.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from annotator.errors import AnnotatorError
from annotator.model.crop import CropError, CropSpec

__all__ = ["FORMAT", "VERSION", "SAMPLE_KEYS", "TrainSetError", "read_crop_spec", "read_trainset",
           "subset_trainset", "write_trainset"]

FORMAT = "annotator-trainset"
VERSION = 1
#: Per-sample datasets besides the pool, in file order.
SAMPLE_KEYS = ("points", "p0", "nz", "offset", "crop_center", "frame_id", "roi", "group", "split",
               "n_in_sphere", "resampled")
_REQUIRED = ("points", "p0", "nz", "offset", "crop_center", "frame_id", "roi", "group", "split", "resampled",
             "pool/points", "pool/start", "pool/count")
_STRINGS = ("frame_id", "roi", "group", "split")
_DTYPES = {"points": np.float32, "p0": np.float32, "nz": np.float32, "offset": np.float64,
           "crop_center": np.float64, "n_in_sphere": np.int32, "resampled": bool}


class TrainSetError(AnnotatorError):
    """A training-set file that is missing, unreadable, not in the documented layout, or unwritable."""


def write_trainset(path: str | Path, samples: dict, spec: CropSpec, attrs: dict | None = None) -> Path:
    """Write a training set to ``path`` atomically (temp file, fsync, rename): nothing or all.

    ``samples``: per-sample sequences of the :data:`SAMPLE_KEYS` (``n_in_sphere`` optional)
    plus ``pool``, a sequence of (m_i, 3) arrays (points relative to ``crop_center``).
    ``spec``: the crop spec the samples were made with. ``attrs``: further file attributes
    (``jitter_m``, ``seed``, ``label_source``, ...); format, version, spec and mirror axis are
    set here.
    """
    import h5py

    from annotator.atomic import commit_tmp

    path = Path(path)
    n = len(samples["p0"])
    if n == 0:
        raise TrainSetError(f"{path}: nothing to write (no usable labelled samples)")
    counts = np.array([len(p) for p in samples["pool"]], dtype=np.int64)
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
    s = h5py.string_dtype()
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with h5py.File(tmp, "w") as f:
            f.attrs.update({"label_source": "", **(attrs or {})})
            f.attrs.update(spec.as_dict())
            f.attrs["format"] = FORMAT
            f.attrs["version"] = VERSION
            f.attrs["mirror_axis"] = "x"
            for key in SAMPLE_KEYS:
                if key not in samples:
                    continue
                if key in _STRINGS:
                    f.create_dataset(key, data=np.array(list(samples[key]), dtype=object), dtype=s)
                    continue
                data = np.asarray(np.stack(samples[key]) if key in ("points", "p0", "nz", "offset", "crop_center")
                                  else samples[key], dtype=_DTYPES[key])
                if key == "points":
                    f.create_dataset(key, data=data, compression="gzip")
                else:
                    f[key] = data
            pool = np.concatenate([np.asarray(p, dtype=np.float32).reshape(-1, 3) for p in samples["pool"]])
            f.create_dataset("pool/points", data=pool, compression="gzip")
            f["pool/start"] = starts
            f["pool/count"] = counts
        commit_tmp(tmp, path)
    except OSError as exc:
        _discard(tmp)
        raise TrainSetError(f"{path}: cannot write the training set ({exc})") from exc
    except BaseException:
        _discard(tmp)
        raise
    return path


def _discard(tmp: Path) -> None:
    try:
        tmp.unlink(missing_ok=True)
    except OSError:  # e.g. its directory is not one: there is nothing to remove
        pass


def _str(ds) -> np.ndarray:
    return np.array([s.decode() if isinstance(s, bytes) else str(s) for s in ds[()]], dtype=object)


def _open(path: Path):
    import h5py

    if not path.is_file():
        raise TrainSetError(f"{path}: no such training-set file")
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise TrainSetError(f"{path}: not an HDF5 file ({exc})") from exc
    if f.attrs.get("format") != FORMAT:
        f.close()
        raise TrainSetError(f"{path}: not an annotator training set (attribute format != {FORMAT!r})")
    return f


def _spec(f, path: Path) -> CropSpec:
    for key in ("radius_m", "n_points"):
        if key not in f.attrs:
            raise TrainSetError(f"{path}: missing attribute {key!r}")
    try:
        return CropSpec.from_dict(dict(f.attrs), where=str(path))
    except CropError as exc:
        raise TrainSetError(str(exc)) from exc


def read_crop_spec(path: str | Path) -> CropSpec:
    """The crop spec a training set was exported with (its attributes only; no arrays read)."""
    path = Path(path)
    with _open(path) as f:
        return _spec(f, path)


def read_trainset(path: str | Path) -> tuple[dict[str, np.ndarray], dict, CropSpec]:
    """(arrays, attributes, crop spec) of a training set, validated.

    ``arrays``: the per-sample datasets (strings as object arrays; ``n_in_sphere`` where the file
    has it) and ``pool/points``, ``pool/start``, ``pool/count``.
    """
    path = Path(path)
    try:
        with _open(path) as f:
            for key in _REQUIRED:
                if key not in f:
                    raise TrainSetError(f"{path}: missing dataset {key!r}")
            spec = _spec(f, path)
            attrs = dict(f.attrs)
            arrays: dict[str, np.ndarray] = {}
            for key in (*SAMPLE_KEYS, "pool/points", "pool/start", "pool/count"):
                if key not in f:
                    continue
                arrays[key] = _str(f[key]) if key in _STRINGS else f[key][()]
    except (KeyError, ValueError, TypeError, OSError) as exc:  # h5py's errors on a damaged file
        raise TrainSetError(f"{path}: cannot read the training set ({exc})") from exc
    n = len(arrays["p0"])
    pts = arrays["points"]
    if pts.ndim != 3 or pts.shape[0] != n or pts.shape[2] != 3:
        raise TrainSetError(f"{path}: points must be (N, n, 3) with N = {n}, got {pts.shape}")
    for key in SAMPLE_KEYS[1:]:
        if key in arrays and len(arrays[key]) != n:
            raise TrainSetError(f"{path}: dataset {key!r} has {len(arrays[key])} rows, not N = {n}")
    for key in ("p0", "nz", "offset", "crop_center", "pool/points"):
        a = arrays[key]
        if a.ndim != 2 or a.shape[1] != 3 or not np.issubdtype(a.dtype, np.number):
            raise TrainSetError(f"{path}: dataset {key!r} must be numbers of shape (rows, 3), got {a.shape} {a.dtype}")
    if not np.issubdtype(pts.dtype, np.number):
        raise TrainSetError(f"{path}: dataset 'points' must be numbers, got {pts.dtype}")
    if len(arrays["pool/start"]) != n or len(arrays["pool/count"]) != n:
        raise TrainSetError(f"{path}: pool/start and pool/count must have N = {n} rows")
    if n == 0:
        raise TrainSetError(f"{path}: the training set has no samples")
    end = arrays["pool/start"] + arrays["pool/count"]
    if np.any(arrays["pool/start"] < 0) or np.any(end > len(arrays["pool/points"])):
        raise TrainSetError(f"{path}: pool/start + pool/count point past pool/points")
    return arrays, attrs, spec


def subset_trainset(src: str | Path, dst: str | Path, keep: np.ndarray) -> Path:
    """Write the samples ``keep`` (indices, in that order) of ``src`` to ``dst`` (atomically),
    with the same attributes and crop spec."""
    arrays, attrs, spec = read_trainset(src)
    keep = np.asarray(keep, dtype=np.int64)
    samples = {k: arrays[k][keep] for k in SAMPLE_KEYS if k in arrays}
    start, count, pool = arrays["pool/start"], arrays["pool/count"], arrays["pool/points"]
    samples["pool"] = [pool[start[i]: start[i] + count[i]] for i in keep]
    extra = {k: v for k, v in attrs.items() if k not in ("format", "version", "mirror_axis", *spec.as_dict())}
    return write_trainset(dst, samples, spec, extra)
