"""Subcommands that compare label sets: agreement, report, review."""

from __future__ import annotations

import json as _json
import sys
from pathlib import Path
from typing import Annotated, Callable, Optional

import tyro

from annotator.errors import AnnotatorError

__all__ = ["COMMANDS", "agreement", "report"]


def _open_readonly(path: Path):
    from annotator.store import LabelStore

    if not Path(path).is_file():
        raise AnnotatorError(f"{path}: no such store file")
    return LabelStore(path, readonly=True)


def _agreement_selectors(
    rounds: Optional[tuple[int, int]], annotators: Optional[tuple[str, ...]], a: Optional[str], b: Optional[str]
) -> tuple[str, str]:
    if (a is None) != (b is None):
        raise AnnotatorError("give both --a and --b (two label sets to compare)")
    if a is not None:
        if rounds is not None or annotators:
            raise AnnotatorError("use either --a/--b or --rounds/--annotators, not both")
        return a, b  # type: ignore[return-value]
    if rounds is None:
        raise AnnotatorError("name what to compare: --rounds 1 2 [--annotators A B], or --a SEL --b SEL")
    if annotators is not None and len(annotators) not in (1, 2):
        raise AnnotatorError(f"--annotators takes one or two names, got {len(annotators)}")
    if not annotators:
        return f"round={rounds[0]}", f"round={rounds[1]}"
    first, second = annotators[0], annotators[-1]
    return f"annotator={first},round={rounds[0]}", f"annotator={second},round={rounds[1]}"


def agreement(
    store: tyro.conf.Positional[Path],
    rounds: Optional[tuple[int, int]] = None,
    annotators: Optional[tuple[str, ...]] = None,
    a: Optional[str] = None,
    b: Optional[str] = None,
    split: Optional[str] = None,
    json: bool = False,
    hist: Optional[Path] = None,
    worst: int = 10,
) -> int:
    """Compare two label sets of a store, paired by (frame, ROI): inter-rater or model error.

    Prints n, position error mean (std) in metres and angle error mean (std) in degrees as the
    paper does ("0.009 (0.004) m, 5.380 (2.587)°") and the worst pairs; with --hist FILE.png it
    also draws the error histograms there (nothing is written unless asked).

    Args:
        store: The label store (.h5); opened read-only.
        rounds: Two rounds to compare, e.g. `--rounds 1 2` (every annotator, same annotator paired).
        annotators: With --rounds: the annotator of the first and of the second round (one name = both).
        a: First label set: round=K, annotator=NAME[,round=K], NAME/K, model=ID or reference.
        b: Second label set, same forms as --a.
        split: Only frames of this split (train, val, test, ...).
        json: Print only {"n", "position_mae_m", "position_std_m", "angle_mae_deg", "angle_std_deg"}.
        hist: Write the error histograms to this PNG (default: no file).
        worst: How many worst pairs to list (ranked by position/mean + angle/mean).
    """
    from annotator.compare import compare
    from annotator.figures import save_histogram, summary_table

    sel_a, sel_b = _agreement_selectors(rounds, annotators, a, b)
    with _open_readonly(store) as s:
        comp = compare(s, sel_a, sel_b, split=split)
    if comp.n == 0:
        raise AnnotatorError(f"{store}: no (frame, ROI) is labelled in both {comp.a} and {comp.b}")
    if hist is not None:
        save_histogram(comp, hist, title=f"{comp.a} vs {comp.b}" + (f" ({split})" if split else ""))
    if json:
        print(_json.dumps(comp.summary.as_dict()))
        if hist is not None:
            print(f"histogram: {hist}", file=sys.stderr)
        return 0
    print(f"{comp.a} vs {comp.b}" + (f", split {split}" if split else ""))
    print(f"n = {comp.n}  ({comp.only_a} unpaired in {comp.a}, {comp.only_b} unpaired in {comp.b})")
    print(f"error: {comp.summary}")
    if len(set(comp.splits)) > 1:
        print(summary_table(comp, total=False).text())
    if worst > 0:
        print(f"worst {min(worst, comp.n)} pairs:")
        print(f"  {'frame':<16} {'ROI':<8} {'split':<6} {'pos (mm)':>9} {'angle (°)':>9}")
        for i in comp.worst(worst):
            r = comp.row(i)
            print(f"  {r['frame_id']:<16} {r['roi_id']:<8} {r['split']:<6} "
                  f"{r['position_m'] * 1000:9.1f} {r['angle_deg']:9.2f}")
    if hist is not None:
        print(f"histogram: {hist}")
    return 0


def report(
    store: tyro.conf.Positional[Path],
    model: Annotated[str, tyro.conf.arg(aliases=("--model-id",))],
    out: Path = Path("report"),
    against: Optional[str] = None,
    samples: int = 4,
    splits_from: Optional[Path] = None,
) -> int:
    """Write an error report of a model's predictions: histograms per split + Markdown/HTML tables.

    Writes OUT/histograms.png (paper Fig. 12), OUT/report.md and OUT/report.html (the Table-2
    summary per split, mean (std) in m and degrees, and best/median/worst samples).

    Args:
        store: The label store (.h5); opened read-only.
        model: The model id whose predictions are reviewed (see `annotator info`).
        out: Output folder (created).
        against: Labels to compare with: annotator=NAME[,round=K], NAME/K, round=K or reference
            (default: the store's only annotator/round, else the references).
        samples: How many best, median and worst samples to list per split.
        splits_from: A training set (`annotator export`'s file): report by its splits (train /
            val / test, "unseen" for frames it lacks), not the store's, e.g. on the store the
            model was trained from, whose frames carry no split.
    """
    from annotator.model.trainset import read_splits
    from annotator.report import build_report

    split_of = read_splits(splits_from) if splits_from is not None else None
    with _open_readonly(store) as s:
        rep = build_report(s, model, out, against, samples=samples, split_of=split_of)
    print(f"{rep.comparison.a} vs {rep.comparison.b}: {rep.comparison.n} pairs")
    print(rep.table.text())
    print(f"wrote {rep.markdown}, {rep.html}, {rep.histograms}")
    return 0


COMMANDS: dict[str, Callable] = {"agreement": agreement, "report": report}
