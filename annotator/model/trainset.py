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

__all__ = ["FORMAT", "VERSION", "SAMPLE_KEYS", "TrainSetError", "TrainSetWriter", "read_crop_spec", "read_splits", "read_trainset",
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
    set here. The same file as :class:`TrainSetWriter` writes from the same samples.
    """
    path = Path(path)
    n = len(samples["p0"])
    if n == 0:
        raise TrainSetError(f"{path}: nothing to write (no usable labelled samples)")
    with TrainSetWriter(path, spec, with_n_in_sphere="n_in_sphere" in samples) as w:
        for i in range(n):
            w.add(**{k: samples[k][i] for k in SAMPLE_KEYS if k in samples}, pool=samples["pool"][i])
        return w.commit(attrs)


class TrainSetWriter:
    """A training set written one sample at a time, in bounded memory: the crops' points and
    pools go to two unnamed temporary files beside ``path`` (removed whatever happens), the
    small per-sample fields stay in memory; :meth:`commit` writes the file atomically (the
    layout above, byte for byte what :func:`write_trainset` writes from the same samples,
    copied into HDF5 a few MiB at a time). Use it as a context manager: leaving the block
    without a commit discards everything."""

    def __init__(self, path: str | Path, spec: CropSpec, *, with_n_in_sphere: bool = True) -> None:
        import tempfile

        self.path = Path(path)
        self.spec = spec
        self._keys = [k for k in SAMPLE_KEYS if k != "points" and (with_n_in_sphere or k != "n_in_sphere")]
        self._cols: dict[str, list] = {k: [] for k in self._keys}
        self._counts: list[int] = []
        self._n_points: int | None = None
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._points = tempfile.TemporaryFile(dir=self.path.parent, prefix=f".{self.path.name}.", suffix=".points")
            self._pool = tempfile.TemporaryFile(dir=self.path.parent, prefix=f".{self.path.name}.", suffix=".pool")
        except OSError as exc:
            raise TrainSetError(f"{self.path}: cannot write the training set ({exc})") from exc

    def __len__(self) -> int:
        return len(self._counts)

    def __enter__(self) -> "TrainSetWriter":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Drop the temporary files (after a commit, or to discard)."""
        self._points.close()
        self._pool.close()

    def add(self, points, p0, nz, offset, crop_center, frame_id, roi, group, split, resampled, pool,
            n_in_sphere=None) -> None:
        """One sample (the :data:`SAMPLE_KEYS` and its pool, as in :func:`write_trainset`)."""
        pts = np.ascontiguousarray(points, dtype=np.float32)
        if self._n_points is None:
            self._n_points = len(pts)
        if pts.shape != (self._n_points, 3):
            raise TrainSetError(f"{self.path}: sample {len(self)} has points of shape {pts.shape}, "
                                f"the others ({self._n_points}, 3)")
        pl = np.ascontiguousarray(np.asarray(pool, dtype=np.float32).reshape(-1, 3))
        try:
            self._points.write(pts.tobytes())
            self._pool.write(pl.tobytes())
        except OSError as exc:
            raise TrainSetError(f"{self.path}: cannot write the training set ({exc})") from exc
        row = {"p0": p0, "nz": nz, "offset": offset, "crop_center": crop_center, "frame_id": frame_id, "roi": roi,
               "group": group, "split": split, "n_in_sphere": n_in_sphere, "resampled": resampled}
        for k in self._keys:
            self._cols[k].append(row[k])
        self._counts.append(len(pl))

    def commit(self, attrs: dict | None = None) -> Path:
        """Write the file (``attrs`` as in :func:`write_trainset`) atomically; TrainSetError when
        there is no sample or the file cannot be written."""
        import h5py

        from annotator.atomic import commit_tmp

        path, n = self.path, len(self)
        if n == 0:
            raise TrainSetError(f"{path}: nothing to write (no usable labelled samples)")
        counts = np.array(self._counts, dtype=np.int64)
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
        s = h5py.string_dtype()
        tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
        try:
            with h5py.File(tmp, "w") as f:
                f.attrs.update({"label_source": "", **(attrs or {})})
                f.attrs.update(self.spec.as_dict())
                f.attrs["format"] = FORMAT
                f.attrs["version"] = VERSION
                f.attrs["mirror_axis"] = "x"
                for key in SAMPLE_KEYS:
                    if key == "points":
                        ds = f.create_dataset(key, shape=(n, self._n_points, 3), dtype=np.float32, compression="gzip")
                        _copy_spool(self._points, ds)
                    elif key not in self._cols:
                        continue
                    elif key in _STRINGS:
                        f.create_dataset(key, data=np.array(list(self._cols[key]), dtype=object), dtype=s)
                    else:
                        vals = self._cols[key]
                        f[key] = np.asarray(np.stack(vals) if key in ("p0", "nz", "offset", "crop_center") else vals,
                                            dtype=_DTYPES[key])
                ds = f.create_dataset("pool/points", shape=(int(counts.sum()), 3), dtype=np.float32, compression="gzip")
                _copy_spool(self._pool, ds)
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


def _copy_spool(fh, ds, budget: int = 4 << 20) -> None:
    """Copy the float32 rows spooled in ``fh`` into the chunked dataset ``ds``, whole chunk rows
    at a time (about ``budget`` bytes): the chunks are written in the order and shape one write
    of the whole array makes, and flushed as it flushes them, so the file comes out the same
    byte for byte (checked against h5py 3.16 / HDF5 2.0)."""
    n = ds.shape[0]
    if n == 0:
        ds.id.flush()
        return
    per_row = int(np.prod(ds.shape[1:]))
    rows = ds.chunks[0] * max(1, budget // (ds.chunks[0] * per_row * 4))
    fh.flush()
    fh.seek(0)
    for i in range(0, n, rows):
        k = min(rows, n - i)
        block = np.fromfile(fh, dtype=np.float32, count=k * per_row)
        if len(block) != k * per_row:
            raise OSError(f"the temporary file of {ds.name} is short")
        ds[i:i + k] = block.reshape(k, *ds.shape[1:])
    ds.id.flush()  # the chunks go to disk now, as after one h5py write of the whole array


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


def read_splits(path: str | Path) -> dict[str, str]:
    """frame_id -> split of a training set's samples (its ``frame_id`` and ``split`` datasets
    only): which frames a model trained from it saw in training, and which it held out."""
    path = Path(path)
    try:
        with _open(path) as f:
            for key in ("frame_id", "split"):
                if key not in f:
                    raise TrainSetError(f"{path}: missing dataset {key!r}")
            fids, splits = _str(f["frame_id"]), _str(f["split"])
    except (KeyError, ValueError, TypeError, OSError) as exc:
        raise TrainSetError(f"{path}: cannot read the training set ({exc})") from exc
    if len(fids) != len(splits):
        raise TrainSetError(f"{path}: frame_id and split differ in length ({len(fids)} vs {len(splits)})")
    out: dict[str, str] = {}
    for fid, split in zip(fids, splits):
        if out.setdefault(str(fid), str(split)) != str(split):
            raise TrainSetError(f"{path}: frame {fid!r} has samples in two splits ({out[str(fid)]!r} and {split!r})")
    return out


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
