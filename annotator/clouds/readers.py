"""One entry point per job: ``read_cloud`` (one-frame files), ``read_path`` (anything), chosen by
suffix unless ``format=`` says otherwise.

| format  | what                                              | suffix / how detected            |
|---------|---------------------------------------------------|----------------------------------|
| pcd     | PCL PCD (ascii, binary, binary_compressed)        | ``.pcd``                         |
| ply     | PLY (ascii, binary; colour optional)              | ``.ply``                         |
| png     | uint16 depth PNG (+ colour image, intrinsics)     | ``.png``                         |
| npy     | NumPy array                                       | ``.npy``                         |
| npz     | NumPy archive with ``points`` [+ ``colors``]      | ``.npz``                         |
| bag     | ROS 1 ``.bag`` or ROS 2 bag dir, PointCloud2      | ``.bag``, ``.db3``, ``.mcap``, a dir with ``metadata.yaml`` |
| paper   | directory of ``NAME.ply`` + ``NAME.json``         | any other directory              |
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

from annotator.clouds._common import check_name
from annotator.clouds.arrays import read_npy, read_npz
from annotator.clouds.bags import bag_root, read_bag
from annotator.clouds.depth import ColorLike, IntrinsicsLike, find_color_image, read_depth_png
from annotator.clouds.frame import Frame
from annotator.clouds.paper import LabeledFrame, read_paper_dir, read_paper_json
from annotator.clouds.pcd import read_pcd
from annotator.clouds.ply import read_ply
from annotator.errors import CloudReadError

__all__ = ["FORMATS", "detect_format", "iter_path", "read_cloud", "read_path"]

#: The names ``format=`` accepts.
FORMATS: tuple[str, ...] = ("pcd", "ply", "png", "npy", "npz", "bag", "paper")
_ONE_FRAME = ("pcd", "ply", "png", "npy", "npz")
_SUFFIXES = {".pcd": "pcd", ".ply": "ply", ".png": "png", ".npy": "npy", ".npz": "npz",
             ".bag": "bag", ".db3": "bag", ".mcap": "bag"}


def _check_format(path: Path, fmt: str) -> str:
    f = fmt.lower().lstrip(".")
    if f not in FORMATS:
        raise CloudReadError(path, f"unknown format {fmt!r}; formats: {', '.join(FORMATS)}")
    return f


def detect_format(path: str | Path) -> str:
    """The format of ``path`` from its suffix (or, for a directory, its contents)."""
    p = Path(path)
    if p.is_dir():
        return "bag" if (p / "metadata.yaml").exists() or (p / "metadata.yaml").is_symlink() else "paper"
    if p.name == "metadata.yaml":
        return "bag"
    fmt = _SUFFIXES.get(p.suffix.lower())
    if fmt is None:
        raise CloudReadError(
            p, f"unknown file type {p.suffix or '(no suffix)'!r}; known suffixes: "
            f"{', '.join(sorted(_SUFFIXES))} (formats: {', '.join(FORMATS)}; pass format= to override)"
        )
    return fmt


def read_cloud(
    path: str | Path,
    format: str | None = None,  # noqa: A002 - the public keyword
    *,
    intrinsics: IntrinsicsLike = None,
    color: ColorLike = None,
) -> Frame:
    """Read one frame from a one-frame file (pcd, ply, png, npy, npz).

    ``intrinsics`` and ``color`` apply to depth PNGs only: intrinsics as a CameraIntrinsics, a
    dict or a JSON path (default: ``NAME.intrinsics.json`` / ``intrinsics.json`` beside the
    image, else Kinect V2 for 512x424); ``color`` a registered colour image path or (H,W,3)
    uint8 array (default: none). Raises CloudReadError naming the file for any problem.
    """
    p = Path(path)
    check_name(p)
    fmt = _check_format(p, format) if format is not None else detect_format(p)
    if fmt not in _ONE_FRAME:
        raise CloudReadError(
            p, f"format {fmt!r} holds many frames: use read_bag / read_path (read_cloud reads {', '.join(_ONE_FRAME)})"
        )
    if fmt != "png" and (intrinsics is not None or color is not None):
        raise CloudReadError(p, f"intrinsics/color only apply to depth PNGs, not {fmt}")
    if p.is_dir():
        raise CloudReadError(p, f"is a directory, expected a {fmt} file")
    if fmt == "pcd":
        return read_pcd(p)
    if fmt == "ply":
        return read_ply(p)
    if fmt == "npy":
        return read_npy(p)
    if fmt == "npz":
        return read_npz(p)
    return read_depth_png(p, intrinsics=intrinsics, color=color)


def read_path(
    path: str | Path,
    format: str | None = None,  # noqa: A002 - the public keyword
    *,
    intrinsics: IntrinsicsLike = None,
) -> list[LabeledFrame]:
    """Read anything into named frames (with planes where the data has them).

    - a one-frame file -> one LabeledFrame named by the file stem; a PLY with a paper-layout
      ``NAME.json`` beside it gets its planes; a depth PNG gets its colour image by name
      (``*depth*`` -> ``*color*``/``*rgb*``) and ``intrinsics`` (as ``read_cloud`` takes them;
      ignored for the other formats), else its intrinsics as ``read_cloud`` finds them;
    - a bag -> one LabeledFrame per PointCloud2 message, named ``bagstem/topic/index`` (topic
      without its leading slash, index per topic from 0);
    - a paper-layout directory -> ``read_paper_dir`` (sorted by name).

    :func:`iter_path` gives the same frames one at a time (a long bag need not fit in memory).
    """
    return list(iter_path(path, format, intrinsics=intrinsics))


def iter_path(
    path: str | Path,
    format: str | None = None,  # noqa: A002 - the public keyword
    *,
    intrinsics: IntrinsicsLike = None,
) -> Iterator[LabeledFrame]:
    """:func:`read_path`, one frame at a time: a bag's frames are decoded as they are taken.
    Checks the path (exists, format) when called, reads when iterated."""
    p = Path(path)
    check_name(p)
    if not p.exists():
        raise CloudReadError(p, "no such file or directory")
    fmt = _check_format(p, format) if format is not None else detect_format(p)
    if fmt == "paper":
        return iter(read_paper_dir(p))
    if fmt == "bag":
        root = bag_root(p)
        stem = root.stem if root.is_file() else root.name
        frames = read_bag(root)
        return (LabeledFrame(f"{stem}/{f.metadata['topic'].strip('/')}/{f.metadata['index']}", f, ()) for f in frames)
    if fmt == "png":
        return iter([LabeledFrame(p.stem, read_cloud(p, "png", intrinsics=intrinsics, color=find_color_image(p)), ())])
    frame = read_cloud(p, fmt)
    planes = ()
    label = p.with_suffix(".json")
    if fmt == "ply" and label.is_file():
        planes = read_paper_json(label)
    return iter([LabeledFrame(p.stem, frame, planes)])
