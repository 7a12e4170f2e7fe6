"""Depth PNG (uint16) + optional registered colour image + intrinsics -> organized Frame.

Depth in metres = raw / ``depth_scale``; raw 0 = no return (NaN point, kept in place). The
cloud is in the depth camera's frame (x right, y down, z forward, metres), row-major, (H, W)
= the image size.

Intrinsics come from, in order: the ``intrinsics`` argument (a CameraIntrinsics, a dict or a
JSON file path); a JSON file beside the image named ``NAME.intrinsics.json`` or
``intrinsics.json``; else the Kinect V2 defaults (fx = fy = 365.5, cx = 257, cy = 211,
512x424, depth_scale 1000 = millimetres), which only apply to a 512x424 image. The JSON holds
``{"fx", "fy", "cx", "cy", "depth_scale"}`` and optionally ``"width", "height"`` (pixels); a
size that differs from the image is an error.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Union

import numpy as np

from annotator.clouds._common import check_decoded, check_points, finish_frame, library_boundary, read_bytes
from annotator.clouds.camera import KINECT_V2, CameraIntrinsics, depth_to_points
from annotator.clouds.frame import Frame
from annotator.errors import CloudReadError

__all__ = ["IntrinsicsLike", "find_color_image", "load_intrinsics", "read_depth_png"]

IntrinsicsLike = Union[CameraIntrinsics, dict, str, Path, None]
ColorLike = Union[str, Path, np.ndarray, None]


def load_intrinsics(source: CameraIntrinsics | dict | str | Path, size: tuple[int, int] | None = None) -> CameraIntrinsics:
    """CameraIntrinsics from an instance, a dict or a JSON file; ``size`` = (W, H) fills a missing
    width/height. Errors are CloudReadError naming the JSON file (or ``<intrinsics>``)."""
    if isinstance(source, CameraIntrinsics):
        return source
    where: object = "<intrinsics>"
    if isinstance(source, (str, Path)):
        where = Path(source)
        text = read_bytes(where)
        try:
            source = json.loads(text)
        except (ValueError, UnicodeDecodeError, RecursionError) as exc:
            raise CloudReadError(where, f"intrinsics file is not JSON: {exc}") from exc
    if not isinstance(source, dict):
        raise CloudReadError(where, f"intrinsics must be a JSON object, got {type(source).__name__}")
    d = dict(source)
    if size is not None:
        d.setdefault("width", size[0])
        d.setdefault("height", size[1])
    for key, value in d.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CloudReadError(where, f"intrinsics field {key!r} must be a number, got {value!r}")
    try:
        return CameraIntrinsics.from_dict(d)
    except (ValueError, TypeError, OverflowError) as exc:
        raise CloudReadError(where, str(exc)) from exc


def _sidecar_intrinsics(path: Path) -> Path | None:
    for cand in (path.with_name(path.stem + ".intrinsics.json"), path.with_name("intrinsics.json")):
        if cand.is_file():
            return cand
    return None


def find_color_image(depth_path: str | Path) -> Path | None:
    """The colour image that goes with a depth PNG by name: ``depth`` in the file name replaced by
    ``color``, ``colour`` or ``rgb`` (``tum_depth.png`` -> ``tum_color.png``), if such a file exists."""
    p = Path(depth_path)
    if "depth" not in p.name:
        return None
    for word in ("color", "colour", "rgb"):
        for suffix in (p.suffix, ".png", ".jpg"):
            cand = p.with_name(p.stem.replace("depth", word) + suffix)
            if cand.is_file() and cand != p:
                return cand
    return None


def _open_image(path: Path):
    read_bytes(path)  # missing / empty / a FIFO or device -> a clear error first, before PIL loads
    from PIL import Image

    with library_boundary(path, "bad image"):
        img = Image.open(path)  # lazy: reads the header only
        n = img.width * img.height
        check_points(path, n, f"image of {img.width}x{img.height} pixels")
        deep = 4 if img.mode in ("I", "F", "RGBA", "CMYK") else 2 if "16" in img.mode else len(img.getbands())
        check_decoded(path, n * max(deep, len(img.getbands())), f"image of {img.width}x{img.height} pixels")
        img.load()
    return img


def _color_array(color: ColorLike, size: tuple[int, int]) -> tuple[np.ndarray, str]:
    w, h = size
    if isinstance(color, np.ndarray):
        arr, where = color, "<color array>"
    else:
        where = str(color)
        img = _open_image(Path(color))  # type: ignore[arg-type]
        with library_boundary(color, "bad colour image"):
            arr = np.asarray(img.convert("RGB"))
    if arr.ndim == 3 and arr.shape[2] == 4:
        arr = arr[:, :, :3]
    if arr.ndim != 3 or arr.shape[2] != 3:
        raise CloudReadError(where, f"colour image must be (H,W,3), got {arr.shape}")
    if arr.shape[:2] != (h, w):
        raise CloudReadError(where, f"colour image is {arr.shape[1]}x{arr.shape[0]}, depth is {w}x{h}")
    if arr.dtype != np.uint8:
        raise CloudReadError(where, f"colour image must be 8-bit, got {arr.dtype}")
    return np.ascontiguousarray(arr).reshape(-1, 3), where


def read_depth_png(path: str | Path, intrinsics: IntrinsicsLike = None, color: ColorLike = None) -> Frame:
    """Read a uint16 depth PNG (and optionally a registered colour image) into an organized Frame."""
    path = Path(path)
    img = _open_image(path)
    if img.mode not in ("I;16", "I;16B", "I;16L", "I"):
        raise CloudReadError(path, f"not a 16-bit depth image (PNG mode {img.mode!r})")
    with library_boundary(path, "bad depth image"):
        raw = np.asarray(img)
    if raw.ndim != 2:
        raise CloudReadError(path, f"depth image must be single-channel, got shape {raw.shape}")
    if raw.dtype != np.uint16:
        if raw.size and (raw.min() < 0 or raw.max() > 65535):
            raise CloudReadError(path, "depth image values outside uint16")
        raw = raw.astype(np.uint16)
    h, w = raw.shape
    if intrinsics is None:
        side = _sidecar_intrinsics(path)
        if side is not None:
            intr = load_intrinsics(side, (w, h))
        elif (w, h) == (KINECT_V2.width, KINECT_V2.height):
            intr = KINECT_V2
        else:
            raise CloudReadError(
                path, f"{w}x{h} depth image and no intrinsics: give them with --intrinsics FILE.json or put "
                f"{path.stem}.intrinsics.json beside it (Kinect V2 defaults fit 512x424 only)"
            )
    else:
        intr = load_intrinsics(intrinsics, (w, h))
    if (intr.width, intr.height) != (w, h):
        raise CloudReadError(path, f"intrinsics are for {intr.width}x{intr.height}, image is {w}x{h}")
    depth_m = raw.astype(np.float32) / np.float32(intr.depth_scale)
    points = depth_to_points(depth_m, intr)
    colors = None
    meta = {"format": "png", "depth_scale": f"{intr.depth_scale:g}"}
    if color is not None:
        colors, where = _color_array(color, (w, h))
        meta["color_source"] = where
    return finish_frame(path, points, colors, (h, w), intrinsics=intr, metadata=meta, owned=True)
