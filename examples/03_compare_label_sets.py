"""Compare two label sets: a blind second round against the first, a model against the experts.

    python examples/03_compare_label_sets.py [OUT_DIR]

1. The bundled synthetic sample (datasets/sample/sample.h5) holds a simulated annotator's two
   blind rounds of every ear and the generator's reference planes: the inter-rater error (round 1
   vs round 2, like the paper's section 3.5) and each round against the references, as Table 2
   per split, the worst pairs and the error histograms (paper Fig. 12).
2. Where ../shared/data/paper_predictions is present (ANNOTATOR_SHARED_DATA overrides the data
   folder): the paper's released demonstrated and predicted planes of the head task go into a new
   store, and the model compared with the demonstrations gives the paper's Table 5.

Writes OUT_DIR/sample_rounds.png, OUT_DIR/paper_head.h5 and OUT_DIR/paper_head.png (default: a
temporary folder, removed at the end).
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

from annotator.compare import compare, compare_model
from annotator.figures import save_histogram, summary_table
from annotator.store import LabelStore
from annotator.store import import_planes

REPO = Path(__file__).resolve().parent.parent

#: The paper's Table 5 (head removal), position m and angle degrees, mean (std).
PAPER_TABLE5 = {"train": ("0.003 (0.002)", "0.362 (0.229)"), "val": ("0.013 (0.007)", "4.566 (2.460)"),
                "test": ("0.012 (0.006)", "3.241 (1.775)")}


def sample_rounds(out: Path) -> None:
    with LabelStore(REPO / "datasets" / "sample" / "sample.h5", readonly=True) as s:
        # a selector names a label set: NAME/K (annotator NAME, round K), round=K, model=ID, reference
        rounds = compare(s, "sim-expert/1", "sim-expert/2")  # paired by (frame, ROI)
        print(f"{rounds.a} vs {rounds.b}: n = {rounds.n}, error {rounds.summary}")
        print(summary_table(rounds).text())  # Table 2: mean (std) per split, then all
        print("worst 3 pairs (position / mean + angle / mean):")
        for i in rounds.worst(3):
            r = rounds.row(i)
            print(f"  {r['frame_id']} {r['roi_id']}: {r['position_m'] * 1000:.1f} mm, {r['angle_deg']:.2f}°")
        path = save_histogram(rounds.by_split(), out / "sample_rounds.png", title=f"{rounds.a} vs {rounds.b}")
        print(f"histograms: {path}")

        # each round against the generator's ground truth, side by side in one table
        table = summary_table([(f"reference vs round {k}", compare(s, "reference", f"round={k}")) for k in (1, 2)])
        print(table.markdown())
    assert rounds.n > 0 and rounds.only_a == rounds.only_b == 0


def paper_head_task(out: Path, data: Path) -> None:
    store = out / "paper_head.h5"
    for split in PAPER_TABLE5:
        base = data / f"head_{split}"
        # row i of each file becomes frame head_SPLIT/iiii, so demonstrated and predicted rows pair up
        for rep in (import_planes([f"{base}_demonstrated.npy"], store, annotator="paper", split=split),
                    import_planes([f"{base}_predicted.npy"], store, model_id="paper", split=split)):
            assert rep.ok, rep.refused
    with LabelStore(store, readonly=True) as s:
        comp = compare_model(s, "paper", against="paper/1")  # demonstrations (a) vs the model (b)
        table = summary_table(comp)
        print(f"paper head task, {comp.b} against {comp.a} (the paper's Table 5):")
        print(table.markdown())
        save_histogram(comp.by_split(), out / "paper_head.png", title="paper head task")
    got = {r.split: (r.summary.position_text(), r.summary.angle_text()) for r in table.rows}
    for split, expected in PAPER_TABLE5.items():
        assert got[split] == expected, (split, got[split], expected)


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    sample_rounds(out)
    shared = Path(os.environ.get("ANNOTATOR_SHARED_DATA", REPO.parent / "shared" / "data"))
    if (shared / "paper_predictions").is_dir():
        paper_head_task(out, shared / "paper_predictions")
    else:
        print(f"(no {shared / 'paper_predictions'}: the paper's Table 5 part is skipped)")


if __name__ == "__main__":
    if len(sys.argv) > 1:
        main(Path(sys.argv[1]))
    else:
        with tempfile.TemporaryDirectory() as tmp:
            main(Path(tmp))
