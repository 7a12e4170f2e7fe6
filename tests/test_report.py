"""`annotator report` on the paper's released arrays reproduces its Table 5 (head) and the
ear task's test row; the report's files are complete."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from annotator.cli import main


#: The paper's Table 5 (head removal) and Table 2's ear test row as the arrays give it (see
#: ../shared/data/README.md): split -> (position "mean (std)" m, angle "mean (std)" deg).
HEAD_TABLE5 = {"train": ("0.003 (0.002)", "0.362 (0.229)"), "val": ("0.013 (0.007)", "4.566 (2.460)"),
               "test": ("0.012 (0.006)", "3.241 (1.775)")}
EAR_TEST = ("0.008 (0.004)", "4.470 (2.702)")


def import_paper_task(store_path: Path, data: Path, task: str, splits: tuple[str, ...]) -> int:
    """Import the released arrays with `annotator import-planes`, as a user would: demonstrated
    as annotator `paper` round 1, predicted as model `paper`; rows pair by frame key."""
    n = 0
    for split in splits:
        base = data / "paper_predictions" / f"{task}_{split}"
        assert main(["import-planes", f"{base}_demonstrated.npy", "--store", str(store_path),
                     "--annotator", "paper", "--round", "1", "--split", split]) in (0, None)
        assert main(["import-planes", f"{base}_predicted.npy", "--store", str(store_path),
                     "--model-id", "paper", "--split", split]) in (0, None)
        n += len(np.load(f"{base}_demonstrated.npy"))
    return n


@pytest.fixture(scope="module")
def head_store(shared_data: Path, tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("paper") / "head.h5"
    import_paper_task(path, shared_data, "head", ("train", "val", "test"))
    return path


def _table_rows(md: str) -> dict[str, tuple[str, str, str]]:
    rows = {}
    for line in md.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 4 and re.fullmatch(r"\d+", cells[1]):
            rows[cells[0]] = (cells[1], cells[2], cells[3])
    return rows


def test_report_reproduces_head_table5(head_store: Path, tmp_path: Path, capsys) -> None:
    out = tmp_path / "report"
    assert main(["report", str(head_store), "--model", "paper", "--against", "paper/1", "--out", str(out)]) == 0
    md = (out / "report.md").read_text()
    rows = _table_rows(md)
    for split, (pos, ang) in HEAD_TABLE5.items():
        n = {"train": "188", "val": "64", "test": "64"}[split]
        assert rows[split] == (n, pos, ang), split
    assert rows["all"][0] == "316"
    # best / median / worst: 4 each per split, ranked by the combined error
    for split in HEAD_TABLE5:
        section = md.split(f"## {split}: best, median and worst samples")[1].split("##")[0]
        kinds = [ln.split("|")[1].strip() for ln in section.splitlines() if ln.startswith("| best")
                 or ln.startswith("| median") or ln.startswith("| worst")]
        assert kinds == ["best"] * 4 + ["median"] * 4 + ["worst"] * 4
    page = (out / "report.html").read_text()
    assert "<td>0.012 (0.006)</td><td>3.241 (1.775)</td>" in page and 'src="histograms.png"' in page
    img = np.asarray(Image.open(out / "histograms.png").convert("RGB"))
    assert img.shape[0] > 600 and img.shape[1] > 800  # 3 splits x (position, angle)
    printed = capsys.readouterr().out
    assert "0.013 (0.007) m, 4.566 (2.460)°" in printed


def test_report_ear_test_row_and_default_against(shared_data: Path, tmp_path: Path) -> None:
    path = tmp_path / "lay.h5"
    assert import_paper_task(path, shared_data, "lay", ("test",)) == 440
    out = tmp_path / "lay_report"
    # --against omitted: the store has one demonstration set (paper, round 1)
    assert main(["report", str(path), "--model", "paper", "--out", str(out)]) == 0
    rows = _table_rows((out / "report.md").read_text())
    assert rows["test"] == ("440", *EAR_TEST)
    assert "all" not in rows  # one split: no extra total row


def test_report_errors(head_store: Path, tmp_path: Path, capsys) -> None:
    assert main(["report", str(head_store), "--model", "nope", "--out", str(tmp_path / "r")]) == 2
    assert "nope" in capsys.readouterr().err
    assert main(["report", str(tmp_path / "none.h5"), "--model", "paper"]) == 2
    assert "none.h5" in capsys.readouterr().err


def test_report_by_the_training_sets_splits(shared_data: Path, tmp_path: Path) -> None:
    """Finding 9: on the store a model was trained from (real ears: no split in the store) the
    report mixed training and held-out ears in one "(no split)" row; --splits-from TRAIN.h5
    reports by the training set's own splits."""
    from annotator.model.export import export_store
    from annotator.model.trainset import read_splits
    from annotator.store import LabelStore
    from annotator.store.cloud_import import import_clouds
    from annotator.store.records import PredictionIn

    path = tmp_path / "ears.h5"
    import_clouds(sorted((shared_data / "real_ears").glob("ear_*.ply"))[:8], path, annotator="expert")
    train = tmp_path / "train.h5"
    export_store(path, train, annotator="expert", fractions=(0.5, 0.25, 0.25))
    with LabelStore(path) as s:
        s.add_predictions("m", [PredictionIn(d.frame_id, d.roi_id, d.p0 + 0.001, d.nz) for d in s.demonstrations()])
    splits = read_splits(train)
    assert len(splits) == 8 and len(set(splits.values())) >= 2
    plain, by_train = tmp_path / "r1", tmp_path / "r2"
    assert main(["report", str(path), "--model", "m", "--out", str(plain)]) == 0
    assert set(_table_rows((plain / "report.md").read_text())) == {"(no split)"}
    assert main(["report", str(path), "--model", "m", "--out", str(by_train), "--splits-from", str(train)]) == 0
    rows = _table_rows((by_train / "report.md").read_text())
    want = {sp: str(list(splits.values()).count(sp)) for sp in set(splits.values())}
    assert {k: v[0] for k, v in rows.items() if k != "all"} == want and rows["all"][0] == "8"


def test_the_readme_loops_review_and_report_lines_run_on_the_loops_store(shared_data: Path, tmp_path: Path) -> None:
    """Finding 9: after the README's loop (expert, then alice in round 1 and bob in round 2) the
    store holds three label sets, and its `review` / `report` lines, without --against, failed."""
    import shlex

    from annotator.compare import compare_model
    from annotator.model.export import export_store
    from annotator.store import LabelStore
    from annotator.store.cloud_import import import_clouds
    from annotator.store.records import PredictionIn

    readme = (Path(__file__).resolve().parent.parent / "README.md").read_text()
    loop = readme.split("## The loop")[1].split("```")[1]
    line = {w: next(ln for ln in loop.splitlines() if ln.startswith(f"annotator {w} ")) for w in ("review", "report")}
    path = tmp_path / "ears.h5"
    import_clouds(sorted((shared_data / "real_ears").glob("ear_*.ply"))[:6], path, annotator="expert")
    with LabelStore(path) as s:
        for d in s.demonstrations()[:3]:
            s.add_demonstration(d.frame_id, d.roi_id, d.p0, d.nz, annotator="alice", round=1)
            s.add_demonstration(d.frame_id, d.roi_id, d.p0, d.nz, annotator="bob", round=2)
        s.add_predictions("full", [PredictionIn(d.frame_id, d.roi_id, d.p0, d.nz) for d in s.demonstrations(annotator="expert")])
    export_store(path, tmp_path / "train.h5", annotator="expert")
    paths = {"ears.h5": str(path), "train.h5": str(tmp_path / "train.h5"), "report/": str(tmp_path / "report")}
    args = [paths.get(a, a) for a in shlex.split(line["report"].split("#")[0])[1:]]
    assert main(args) == 0 and (tmp_path / "report" / "report.md").is_file()
    review = shlex.split(line["review"].split("#")[0])
    against = review[review.index("--against") + 1] if "--against" in review else None
    with LabelStore(path, readonly=True) as s:  # the comparison review opens with (its server aside)
        assert compare_model(s, review[review.index("--model") + 1], against).n == 6
