"""Subcommands that make data: synth (synthetic Kinect V2 scenes)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Callable, Literal

import tyro

__all__ = ["COMMANDS", "synth"]


def _broadcast(values: tuple, n: int, name: str, default: object) -> list:
    from annotator.errors import AnnotatorError

    if not values:
        return [default] * n
    if len(values) == 1:
        return list(values) * n
    if len(values) != n:
        raise AnnotatorError(f"--{name} given {len(values)} times for {n} annotators: give it once or once per --annotator")
    return list(values)


def synth(
    out: Path,
    preset: Literal["sample", "paper", "none"] = "none",
    n_animals: int | None = None,
    seed: int | None = None,
    annotator: Annotated[tuple[str, ...], tyro.conf.UseAppendAction] = (),
    round: Annotated[tuple[int, ...], tyro.conf.UseAppendAction] = (),
    position_sigma_m: Annotated[tuple[float, ...], tyro.conf.UseAppendAction] = (),
    angle_sigma_deg: Annotated[tuple[float, ...], tyro.conf.UseAppendAction] = (),
    split: str = "",
    partial_ears: int = 0,
    overwrite: bool = False,
    progress: bool = True,
    json_summary: bool = False,
) -> int:
    """Generate synthetic Kinect V2 pig-head scenes into a label store (frames, ear ROIs,
    reference cutting planes and, optionally, simulated annotators' demonstrations).

    Each animal gives two organized 424x512 frames ("left"/"right" camera, metres, camera frame
    x right / y down / z forward). Presets: "sample" = datasets/sample/sample.h5 (12 animals,
    24 frames, train/val/test, a simulated annotator's rounds 1 and 2); "paper" = the paper's
    Table 1 sizes (train 1632 / val 393 / test 220 ears, val from a shifted viewpoint
    distribution); "none" = --n-animals scenes in --split.

    Args:
        out: The label store to create (HDF5; frame clouds go beside it in OUT.frames/).
        preset: sample | paper | none (see above).
        n_animals: Animals (scenes) to generate with --preset none (default 12).
        seed: Dataset seed (default: the preset's, 0 for none). Same seed -> same data.
        annotator: A simulated annotator's name; repeat for several (each pairs with the
            --round/--position-sigma-m/--angle-sigma-deg given at the same position, or the one
            given once). Default: the preset's (sample: sim-expert rounds 1 and 2).
        round: Annotation round of each --annotator (default 1).
        position_sigma_m: Mean P0 error (m) of each simulated annotator against the reference
            (default 0.009/sqrt(2) = 0.00636: two of them disagree by ~0.009 m, the paper's
            inter-rater error).
        angle_sigma_deg: Mean nz error (degrees) against the reference (default 5.4/sqrt(2) =
            3.82: two disagree by ~5.4 degrees).
        split: Split name for --preset none (e.g. train).
        partial_ears: Also store each ear seen below the visibility limits (25 % of the ear,
            150 pixels) on at least this many pixels, as an ROI without a reference plane: a
            partly visible ear, which train-detector and evaluate-detector --rois references
            leave out (neither ear nor background). 0 (default): not stored.
        overwrite: Replace an existing store at OUT (deleting its labels!).
        progress: Show a progress bar.
        json_summary: Print the summary as JSON instead of a line of text.
    """
    from annotator.errors import AnnotatorError
    from annotator.synth import DEFAULT_ANGLE_SIGMA_DEG, DEFAULT_POSITION_SIGMA_M, SimAnnotator
    from annotator.synth.dataset import write_preset

    if preset != "none" and (n_animals is not None or split):
        raise AnnotatorError(f"--n-animals and --split apply to --preset none only (preset {preset!r} fixes them)")
    if n_animals is not None and n_animals < 1:
        raise AnnotatorError(f"--n-animals must be >= 1, got {n_animals}")
    if partial_ears < 0:
        raise AnnotatorError(f"--partial-ears must be >= 0, got {partial_ears}")
    sims = None  # the preset's
    if annotator:
        rounds = _broadcast(round, len(annotator), "round", 1)
        pos = _broadcast(position_sigma_m, len(annotator), "position-sigma-m", DEFAULT_POSITION_SIGMA_M)
        ang = _broadcast(angle_sigma_deg, len(annotator), "angle-sigma-deg", DEFAULT_ANGLE_SIGMA_DEG)
        try:
            sims = [SimAnnotator(n, int(r), float(p), float(a)) for n, r, p, a in zip(annotator, rounds, pos, ang)]
        except ValueError as exc:
            raise AnnotatorError(f"simulated annotator: {exc}") from exc
    elif round or position_sigma_m or angle_sigma_deg:
        raise AnnotatorError("--round/--position-sigma-m/--angle-sigma-deg need --annotator")
    summary = write_preset(out, preset, seed=seed, annotators=sims, n_animals=n_animals, split=split,
                           partial_min_pixels=partial_ears, progress=progress, overwrite=overwrite)
    if json_summary:
        print(json.dumps(summary.as_dict(), indent=2))
    else:
        print(f"annotator: wrote {summary}")
    return 0


COMMANDS: dict[str, Callable] = {"synth": synth}
