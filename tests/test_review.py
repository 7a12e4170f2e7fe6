"""The review model (plain Python under the app): samples, sorting, filtering, best/median/worst,
extra comparisons, accept/correct, on a real HDF5 store."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from annotator.app.web.security import md_code, md_text
from annotator.app.review_data import ReviewData, ReviewView
from annotator.compare import SelectorError
from annotator.geometry import compare_planes
from annotator.store import LabelStore, PredictionIn

N = 13


def _rot_x(deg: float) -> np.ndarray:
    t = math.radians(deg)
    return np.array([[1, 0, 0], [0, math.cos(t), -math.sin(t)], [0, math.sin(t), math.cos(t)]])


def build_review_store(path: Path, n: int = N) -> dict[str, float]:
    """n cloud-less samples; sample k's prediction is off by err[k] mm along x and err[k] deg
    about x (err a permutation of 1..n), alice round 1 labels everything, alice round 2 = round 1
    moved 2 mm, bob labels sample 0 in round 1 too (another annotator in the filter). Model `m2`
    is exact. Splits alternate train/test."""
    rng = np.random.default_rng(5)
    err = rng.permutation(n) + 1.0
    with LabelStore(path) as s:
        preds, preds2 = [], []
        for k in range(n):
            fid = s.add_cloudless_frame(f"s{k:03d}", split="train" if k % 2 == 0 else "test")
            p0 = np.array([0.01 * k, 0.0, 0.8])
            nz = np.array([0.0, 0.0, 1.0])
            roi = "ear"
            s.add_roi(fid, roi, center=tuple(p0))
            s.add_demonstration(fid, roi, p0, nz, annotator="alice", round=1)
            s.add_demonstration(fid, roi, p0 + [0, 0.002, 0], nz, annotator="alice", round=2)
            preds.append(PredictionIn(fid, roi, p0 + [err[k] / 1000, 0, 0], _rot_x(err[k]) @ nz, 3.0, p0))
            preds2.append(PredictionIn(fid, roi, p0, nz, 3.0, p0))
        s.add_predictions("m1", preds)
        s.add_predictions("m2", preds2)
    return {f"s{k:03d}": float(err[k]) for k in range(n)}


@pytest.fixture()
def review_store(tmp_path: Path) -> tuple[Path, dict[str, float]]:
    path = tmp_path / "review.h5"
    return path, build_review_store(path)


def test_samples_carry_the_metrics_modules_errors(review_store) -> None:
    path, err = review_store
    with LabelStore(path) as s:
        data = ReviewData(s, "m1", ["alice/1"])
        demos = {d.frame_id: d for d in s.demonstrations(annotator="alice", round=1)}
        preds = {p.frame_id: p for p in s.predictions("m1")}
    assert len(data.samples) == N
    for smp in data.samples:
        d, p = demos[smp.frame_id], preds[smp.frame_id]
        pos, ang = compare_planes(np.r_[d.p0, d.nz][None], np.r_[p.p0, p.nz][None])
        assert smp.position_m == pos[0] and smp.angle_deg == ang[0]
        assert smp.position_m == pytest.approx(err[smp.frame_id] / 1000, abs=1e-12)
        assert smp.angle_deg == pytest.approx(err[smp.frame_id], abs=1e-9)
        assert not smp.has_cloud and smp.annotator == "alice"


def test_sorting_and_best_median_worst(review_store) -> None:
    path, err = review_store
    by_err = sorted(err, key=err.get)  # frame ids, best first
    with LabelStore(path) as s:
        view = ReviewView(ReviewData(s, "m1", "alice/1"))
    fid = lambda i: view.data.samples[i].frame_id  # noqa: E731
    assert [fid(i) for i in view.rows] == by_err[::-1]  # default: combined score, worst first
    view.set_sort("position", descending=False)
    assert [fid(i) for i in view.rows] == by_err
    view.set_sort("frame", descending=False)
    assert [fid(i) for i in view.rows] == sorted(err)
    bmw = view.best_median_worst(4)
    assert [fid(i) for i in bmw["best"]] == by_err[:4]
    assert [fid(i) for i in bmw["worst"]] == by_err[::-1][:4]
    assert [fid(i) for i in bmw["median"]] == by_err[4:8]  # 13 samples: ranks 5..8 around the median 7
    # jump cycles through the four
    assert [fid(view.jump("worst").index) for _ in range(5)] == by_err[::-1][:4] + [by_err[-1]]
    assert view.jump_label() == "worst 1"
    assert fid(view.jump("best").index) == by_err[0]
    # worst first, then step
    assert view.worst_first().frame_id == by_err[-1]
    assert view.step(1).frame_id == by_err[-2] and view.step(1).frame_id == by_err[-3]
    assert view.step(-5).frame_id == by_err[-1]  # clamped at the top
    with pytest.raises(SelectorError):
        view.set_sort("colour")


def test_filters(review_store) -> None:
    path, err = review_store
    with LabelStore(path) as s:
        s.add_demonstration("s000", "ear", np.array([0, 0, 0.8]), np.array([0, 0, 1.0]), annotator="bob", round=1)
        with pytest.raises(SelectorError, match="name the annotators"):
            ReviewData(s, "m1", "round=1")  # alice and bob both labelled s000 in round 1
        view = ReviewView(ReviewData(s, "m1", "alice/1"))
    samples = view.data.samples
    view.set_filter(split="test")
    assert view.rows and all(samples[i].split == "test" for i in view.rows)
    assert len(view.rows) == sum(1 for k in range(N) if k % 2 == 1)
    view.set_filter(split=None, frame="s01")
    assert sorted(samples[i].frame_id for i in view.rows) == ["s010", "s011", "s012"]
    view.set_filter(frame="", min_position_mm=10.0)
    assert sorted(samples[i].frame_id for i in view.rows) == sorted(f for f, e in err.items() if e >= 10.0)
    view.set_filter(min_position_mm=0.0, min_angle_deg=12.5)
    assert [samples[i].frame_id for i in view.rows] == [max(err, key=err.get)]
    assert view.current == view.rows[0]  # the hidden current sample gave way to the visible one
    view.set_filter(min_angle_deg=100.0)
    assert view.rows == [] and view.sample is None and "No sample" in view.info_markdown()
    assert view.step(1) is None and view.jump("best") is None


def test_extra_comparisons_rounds_and_models(review_store) -> None:
    path, err = review_store
    with LabelStore(path) as s:
        data = ReviewData(s, "m1", ["alice/1", "alice/2"], compare_models=["m2"])
    names = [n for n, _ in data.extras]
    assert names == ["annotator=alice,round=2 vs model=m1", "annotator=alice,round=1 vs annotator=alice,round=2",
                     "annotator=alice,round=1 vs model=m2"]
    for smp in data.samples:
        human = smp.extra["annotator=alice,round=1 vs annotator=alice,round=2"]
        assert human == (pytest.approx(0.002), 0.0)
        assert smp.extra["annotator=alice,round=1 vs model=m2"] == (0.0, 0.0)
        r2_pos, r2_ang = smp.extra["annotator=alice,round=2 vs model=m1"]
        e = err[smp.frame_id] / 1000
        assert r2_pos == pytest.approx(math.hypot(e, 0.002)) and r2_ang == pytest.approx(err[smp.frame_id])
    md = data.summary_markdown()
    name = md_text("annotator=alice,round=1 vs annotator=alice,round=2")
    assert f"| {name} | all | 13 | 0.002 (0.000) | 0.000 (0.000) |" in md
    table = ReviewView(data).table_html()
    assert table.count("<tr") == 1 + 13 and "round=2/model=m1 mm" in table


def test_accept_and_correct_write_demonstrations_with_provenance(review_store) -> None:
    path, err = review_store
    with LabelStore(path) as s:
        data = ReviewData(s, "m1", "alice/1", reviewer="rita", round=3)
        view = ReviewView(data)
        worst = view.worst_first()
        demo = data.accept(worst.index)
        corrected_p0 = np.array([0.5, 0.01, 0.79])
        corrected_nz = np.array([0.0, 0.6, 0.8])
        second = view.step(1)
        demo2 = data.correct(second.index, corrected_p0, corrected_nz)
        with pytest.raises(Exception, match="cannot save"):
            data.correct(second.index, corrected_p0, [0.0, 0.0, 0.0])
    with LabelStore(path, readonly=True) as s:
        saved = {d.frame_id: d for d in s.demonstrations(annotator="rita", round=3)}
        pred = {p.frame_id: p for p in s.predictions("m1")}
    assert set(saved) == {worst.frame_id, second.frame_id}
    a = saved[worst.frame_id]
    assert a.provenance == "model:m1" and a.status == "ok" and a.uid == demo.uid
    np.testing.assert_allclose(a.p0, pred[worst.frame_id].p0)
    np.testing.assert_allclose(a.nz, pred[worst.frame_id].nz / np.linalg.norm(pred[worst.frame_id].nz))
    c = saved[second.frame_id]
    assert c.provenance == "model:m1 corrected" and c.uid == demo2.uid
    np.testing.assert_allclose(c.p0, corrected_p0)
    np.testing.assert_allclose(c.nz, corrected_nz)
    assert worst.reviewed == "accepted" and second.reviewed == "corrected"


def test_samples_without_a_split_are_named_and_kept_apart(tmp_path: Path) -> None:
    """Imported data often has no split: the table, the info panel and the summary say
    "(no split)" (not "-"), those samples stay out of the train/test rows, and the summary says
    why their errors may mix training and held-out frames."""
    path = tmp_path / "mixed.h5"
    with LabelStore(path) as s:
        preds = []
        for k, split in enumerate(["train", "test", "", "", ""]):
            fid = s.add_cloudless_frame(f"f{k}", split=split)
            p0, nz = np.array([0.0, 0.0, 0.8]), np.array([0.0, 0.0, 1.0])
            s.add_roi(fid, "ear", center=tuple(p0))
            s.add_demonstration(fid, "ear", p0, nz, annotator="alice", round=1)
            preds.append(PredictionIn(fid, "ear", p0 + [0.001 * (k + 1), 0, 0], nz, 1.0, p0))
        s.add_predictions("m1", preds)
        data = ReviewData(s, "m1", "alice/1")
    view = ReviewView(data)
    table = view.table_html(page_size=20)
    cells = re.findall(r"<td[^>]*>([^<]*)</td>", table)
    assert cells.count("(no split)") == 3 and "-" not in cells
    view.set_filter(split="(no split)")
    assert sorted(data.samples[i].frame_id for i in view.rows) == ["f2", "f3", "f4"]
    assert "no split" in view.info_markdown() and "train or held-out is unknown" in view.info_markdown()
    md = data.summary_markdown()
    rows = {line.split("|")[2].strip(): line for line in md.splitlines() if line.startswith("| ") and "---" not in line}
    assert rows["train"].split("|")[3].strip() == "1" and rows["test"].split("|")[3].strip() == "1"
    assert rows[md_text("(no split)")].split("|")[3].strip() == "3"
    assert "3 of 5 samples are on frames without a split" in md and "mix frames the model was trained on" in md


def test_store_text_is_escaped_in_the_panel_and_the_table(tmp_path: Path) -> None:
    """Frame / ROI ids, annotator names and comments come from the store (an import, another
    user): markup in them is shown as text, never rendered."""
    path = tmp_path / "evil.h5"
    evil = '<img src=x onerror="alert(1)">'
    with LabelStore(path) as s:
        fid = s.add_cloudless_frame(f"f{evil}", split="train")
        roi = "ear`|**b**"
        p0, nz = np.array([0.0, 0.0, 0.8]), np.array([0.0, 0.0, 1.0])
        s.add_roi(fid, roi, center=tuple(p0))
        s.add_demonstration(fid, roi, p0, nz, annotator="[x](http://e.vil)", round=1, comment=f"see {evil}", status="unsure")
        s.add_predictions("m1", [PredictionIn(fid, roi, p0 + [0.002, 0, 0], nz, 1.0, p0)])
        data = ReviewData(s, "m1", "[x](http://e.vil)/1")
    view = ReviewView(data)
    table, info, md = view.table_html(), view.info_markdown(), data.summary_markdown()
    assert "<img" not in table and "&lt;img src=x onerror=&quot;alert(1)&quot;&gt;" in table
    for text in (info, md):  # markdown: every "<", "[", "]" of the store's text is backslash-escaped
        assert not re.search(r"(?<!\\)<img", text) and not re.search(r"(?<!\\)\]\(", text), text
    assert md_text(f"f{evil}") in info and md_text(f"see {evil}") in info and "unsure" in info
    assert md_code(roi) in info  # the ROI id is a code span: shown literally, not bold
