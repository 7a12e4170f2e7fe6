"""Make docs/img/synth_frames.png and the generated-vs-real crop figures of docs/synthetic.md.

    .venv/bin/python docs/make_synth_figures.py [--scenes 40] [--json stats.json]

Top rows: three generated Kinect V2 frames of the sample dataset (registered colour, depth).
Bottom row: sphere crops (r = 0.15 m) around generated reference P0s next to real ear crops from
../shared/data/real_ears (ANNOTATOR_SHARED_DATA overrides), image-plane view (x right, y down)
coloured by depth, with P0 (star) and nz (arrow). Prints the three comparison figures (extent,
point spacing, point count) for ``--scenes`` generated scenes and all real crops.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent


def real_crops(root: Path) -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]:
    """(name, points (N,3), p0, nz) of every real ear crop in ``root``/real_ears."""
    from annotator.synth.realism import read_real_crops

    return read_real_crops(root / "real_ears")


def generated_crops(n_scenes: int, seed: int = 7):
    """(name, crop points, p0, nz) of every visible ear of ``n_scenes`` scenes of dataset ``seed``."""
    from annotator.synth import generate_scene
    from annotator.synth.dataset import scene_seed
    from annotator.model.crop import sphere_points

    out = []
    for i in range(n_scenes):
        for view in generate_scene(scene_seed(seed, i)):
            for ear in view.ears:
                crop = sphere_points(view.frame.points, ear.reference.p0, 0.15)
                out.append((f"{view.frame.source} {ear.roi_id}", crop, ear.reference.p0, ear.reference.nz))
    return out


def _crop_panel(ax, name: str, pts: np.ndarray, p0: np.ndarray, nz: np.ndarray, centre: np.ndarray) -> None:
    q = pts - centre
    order = np.argsort(-q[:, 2])  # far first, near on top
    ax.scatter(q[order, 0], q[order, 1], c=q[order, 2], s=3, cmap="viridis_r", vmin=-0.12, vmax=0.12)
    p = p0 - centre
    ax.plot(p[0], p[1], "r*", ms=12)
    ax.annotate("", xy=(p[0] + 0.06 * nz[0], p[1] + 0.06 * nz[1]), xytext=(p[0], p[1]),
                arrowprops={"arrowstyle": "->", "color": "red", "lw": 2})
    ax.set_xlim(-0.17, 0.17)
    ax.set_ylim(0.17, -0.17)
    ax.set_aspect("equal")
    ax.set_title(f"{name}\n{len(pts)} points", fontsize=8)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def make_figure(out_png: Path, shared: Path | None) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from annotator.synth import generate_scene
    from annotator.synth.dataset import scene_seed
    from annotator.model.crop import sphere_points

    views = [generate_scene(scene_seed(7, i))[j] for i, j in ((0, 0), (3, 1), (5, 0))]
    fig, axs = plt.subplots(3, 4, figsize=(17, 12.5), gridspec_kw={"height_ratios": [1, 1, 1.1]})
    for k, v in enumerate(views):
        f = v.frame
        img = f.colors.reshape(*f.shape, 3)
        axs[0, k].imshow(img, interpolation="nearest")
        axs[0, k].set_title(f"{f.source}\ncolour (black = no return)", fontsize=8)
        depth = f.points[:, 2].reshape(f.shape)
        im = axs[1, k].imshow(depth, cmap="viridis", interpolation="nearest", vmin=1.0, vmax=2.0)
        axs[1, k].set_title("depth (m), NaN = white", fontsize=8)
        for ear in v.ears:
            p = ear.reference.p0
            u = f.intrinsics.fx * p[0] / p[2] + f.intrinsics.cx
            vv = f.intrinsics.fy * p[1] / p[2] + f.intrinsics.cy
            axs[0, k].plot(u, vv, "c*", ms=9)
    fig.colorbar(im, ax=axs[1, 2], fraction=0.04)
    # zoom on the head in the fourth column
    v = views[0]
    lab = v.labels
    ys, xs = np.nonzero(lab > 1)
    y0, y1, x0, x1 = ys.min() - 8, ys.max() + 8, xs.min() - 8, xs.max() + 8
    axs[0, 3].imshow(v.frame.colors.reshape(*v.frame.shape, 3)[y0:y1, x0:x1], interpolation="nearest")
    axs[0, 3].set_title("first frame, zoomed (cyan * = reference P0)", fontsize=8)
    for ear in v.ears:
        p = ear.reference.p0
        axs[0, 3].plot(365.5 * p[0] / p[2] + 257 - x0, 365.5 * p[1] / p[2] + 211 - y0, "c*", ms=12)
    axs[1, 3].imshow(v.frame.points[:, 2].reshape(v.frame.shape)[y0:y1, x0:x1], cmap="viridis", interpolation="nearest")
    axs[1, 3].set_title("zoomed depth: flying pixels and missing returns at edges", fontsize=8)
    # crops: two generated, two real
    gen = []
    for v in views[:2]:
        ear = v.ears[0]
        crop = sphere_points(v.frame.points, ear.reference.p0, 0.15)
        gen.append((f"generated: {v.frame.source.split(':')[1]} {v.frame.camera_id} {ear.roi_id}", crop,
                    ear.reference.p0, ear.reference.nz))
    for k, (name, pts, p0, nz) in enumerate(gen):
        centre = (pts.max(axis=0) + pts.min(axis=0)) / 2
        _crop_panel(axs[2, k], name + " (r=0.15 m crop)", pts, p0, nz, centre)
    if shared is not None:
        real = real_crops(shared)
        for k, idx in enumerate((0, 5)):
            name, pts, p0, nz = real[idx]
            _crop_panel(axs[2, 2 + k], f"real Kinect V2 crop: {name}", pts, p0, nz, (pts.max(axis=0) + pts.min(axis=0)) / 2)
    for ax in axs[:2].ravel():
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle("Synthetic Kinect V2 pig-head frames (annotator synth) and ear crops, generated vs real", fontsize=12)
    fig.tight_layout()
    out_png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out_png, dpi=72)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=40, help="generated scenes for the statistics")
    ap.add_argument("--out", type=Path, default=REPO / "docs" / "img" / "synth_frames.png")
    ap.add_argument("--json", type=Path, default=None, help="also write the statistics here")
    args = ap.parse_args(argv)
    from annotator.synth.realism import crop_stats, summarize_crops

    shared = Path(os.environ.get("ANNOTATOR_SHARED_DATA", REPO.parent / "shared" / "data"))
    if not (shared / "real_ears").is_dir():
        print(f"warning: no real ear crops at {shared}; the figure shows generated crops only", file=sys.stderr)
        shared = None
    make_figure(args.out, shared)
    stats = {"generated": summarize_crops([crop_stats(c, p0) for _, c, p0, _ in generated_crops(args.scenes)])}
    if shared is not None:
        stats["real"] = summarize_crops([crop_stats(c, p0) for _, c, p0, _ in real_crops(shared)])
    print(json.dumps(stats, indent=2))
    if args.json:
        args.json.write_text(json.dumps(stats, indent=2) + "\n")
    print(f"wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
