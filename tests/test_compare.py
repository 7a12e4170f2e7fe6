"""Label-set comparisons: selectors, pairing, errors against hand-computed values, histograms."""

from __future__ import annotations

import math

import numpy as np
import pytest
from PIL import Image

from annotator.compare import (
    NO_SPLIT,
    Label,
    Selector,
    SelectorError,
    compare_labels,
    parse_selector,
    split_order,
)
from annotator.figures import figure_to_rgb, histogram_figure, save_histogram, summary_table
from annotator.geometry import compare_planes


def rot_about(axis: np.ndarray, deg: float) -> np.ndarray:
    axis = axis / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    t = math.radians(deg)
    return np.eye(3) + math.sin(t) * k + (1 - math.cos(t)) * (k @ k)


def known_noise_case():
    """4 labels; the second set is moved by 10, 20, 30, 40 mm and tilted by 2, 4, 6, 8 degrees.

    Hand-computed: position mean 0.025 m, population std sqrt(1.25e-4) = 0.01118 m;
    angle mean 5 deg, std sqrt(5) = 2.2361 deg.
    """
    rng = np.random.default_rng(7)
    a, b = [], []
    for i, (d_m, t_deg) in enumerate([(0.010, 2.0), (0.020, 4.0), (0.030, 6.0), (0.040, 8.0)]):
        p0 = rng.normal(0, 0.1, 3) + [0, 0, 1.0]
        nz = rng.normal(0, 1, 3)
        nz /= np.linalg.norm(nz)
        step = rng.normal(0, 1, 3)
        step *= d_m / np.linalg.norm(step)
        perp = np.cross(nz, rng.normal(0, 1, 3))
        nz_b = rot_about(perp, t_deg) @ nz
        a.append(Label(f"f{i}", "ear0", p0, nz, annotator="alice", round=1, source="annotator=alice,round=1"))
        b.append(Label(f"f{i}", "ear0", p0 + step, nz_b, annotator="alice", round=2, source="annotator=alice,round=2"))
    return a, b


def test_parse_selector_forms() -> None:
    assert parse_selector("round=2") == Selector("demonstrations", round=2)
    assert parse_selector("annotator=alice") == Selector("demonstrations", annotator="alice")
    assert parse_selector("annotator=alice,round=1") == Selector("demonstrations", annotator="alice", round=1)
    assert parse_selector("round=1, annotator=alice") == parse_selector("alice/1")
    assert parse_selector("model=pointnet-3") == Selector("model", model_id="pointnet-3")
    assert parse_selector("reference") == parse_selector("references") == Selector("reference")
    assert str(parse_selector("alice/1")) == "annotator=alice,round=1"
    assert parse_selector("annotator=a b,round=1").slug == "annotator-a_b_round-1"
    for bad in ("round", "round=x", "annotator=", "colour=red", "model=m,round=1", "round=1,round=2"):
        with pytest.raises(SelectorError):
            parse_selector(bad)


def test_known_noise_matches_hand_computed_values() -> None:
    a, b = known_noise_case()
    comp = compare_labels(a, b, a="alice/1", b="alice/2")
    assert comp.n == 4 and comp.only_a == comp.only_b == 0
    np.testing.assert_allclose(comp.position_m, [0.010, 0.020, 0.030, 0.040], atol=1e-12)
    np.testing.assert_allclose(comp.angle_deg, [2.0, 4.0, 6.0, 8.0], atol=1e-9)
    s = comp.summary
    assert s.n == 4
    assert s.position_mae_m == pytest.approx(0.025, abs=1e-12)
    assert s.position_std_m == pytest.approx(math.sqrt(1.25e-4), abs=1e-12)
    assert s.angle_mae_deg == pytest.approx(5.0, abs=1e-9)
    assert s.angle_std_deg == pytest.approx(math.sqrt(5.0), abs=1e-9)
    assert str(s) == "0.025 (0.011) m, 5.000 (2.236)°"
    # the per-pair errors are the metrics module's
    pos, ang = compare_planes(np.stack([x.as_array() for x in a]), np.stack([x.as_array() for x in b]))
    np.testing.assert_array_equal(comp.position_m, pos)
    np.testing.assert_array_equal(comp.angle_deg, ang)


def test_pairing_by_frame_and_roi_ignores_order_and_counts_unpaired() -> None:
    a, b = known_noise_case()
    extra_a = Label("f9", "ear0", np.zeros(3), np.array([0, 0, 1.0]), annotator="alice", round=1)
    extra_b = Label("f0", "ear1", np.zeros(3), np.array([0, 0, 1.0]), annotator="alice", round=2)
    comp = compare_labels(a + [extra_a], [extra_b] + b[::-1], a="alice/1", b="alice/2")
    assert comp.n == 4 and comp.only_a == 1 and comp.only_b == 1
    assert comp.frame_ids == ("f0", "f1", "f2", "f3")
    assert [x.key for x in comp.b_labels] == [x.key for x in comp.a_labels]
    np.testing.assert_allclose(comp.position_m, [0.010, 0.020, 0.030, 0.040], atol=1e-12)


def test_several_annotators_pair_by_annotator_or_refuse() -> None:
    a, b = known_noise_case()
    bob_a = [Label(x.frame_id, x.roi_id, x.p0, x.nz, annotator="bob", round=1, source="annotator=bob,round=1") for x in a]
    bob_b = [Label(x.frame_id, x.roi_id, x.p0, x.nz, annotator="bob", round=2, source="annotator=bob,round=2") for x in a]
    comp = compare_labels(a + bob_a, b + bob_b, a="round=1", b="round=2")
    assert comp.n == 8
    bob_rows = [i for i, x in enumerate(comp.a_labels) if x.annotator == "bob"]
    assert all(comp.b_labels[i].annotator == "bob" for i in bob_rows)
    np.testing.assert_allclose(comp.position_m[bob_rows], 0.0, atol=0)
    # round 1 by alice and bob against round 2 by carol alone: ambiguous
    carol = [Label(x.frame_id, x.roi_id, x.p0, x.nz, annotator="carol", round=2) for x in b]
    with pytest.raises(SelectorError, match="name the annotators"):
        compare_labels(a + bob_a, carol, a="round=1", b="round=2")


def test_split_filter_and_by_split() -> None:
    a, b = known_noise_case()
    split_of = {"f0": "train", "f1": "test", "f2": "train", "f3": "val"}
    comp = compare_labels(a, b, split_of=split_of)
    assert comp.splits == ("train", "test", "train", "val")
    parts = comp.by_split()
    assert list(parts) == ["train", "val", "test"]
    assert parts["train"].summary.position_mae_m == pytest.approx(0.020)
    assert parts["train"].summary.angle_mae_deg == pytest.approx(4.0)
    only = compare_labels(a, b, split_of=split_of, split="train")
    assert only.n == 2 and only.frame_ids == ("f0", "f2") and only.split == "train"
    assert only.summary == parts["train"].summary
    assert split_order(["x", "test", "", "train"]) == ["train", "test", "", "x"]


def test_ranking_best_median_worst() -> None:
    rng = np.random.default_rng(3)
    n = 21
    a = [Label(f"f{i:02d}", "r", np.zeros(3), np.array([0, 0, 1.0])) for i in range(n)]
    d = rng.permutation(n) + 1.0  # position errors 1..21 mm, angle errors 1..21 deg in the same order
    b = [Label(f"f{i:02d}", "r", np.array([d[i] / 1000, 0, 0]), rot_about(np.array([1.0, 0, 0]), d[i]) @ [0, 0, 1.0])
         for i in range(n)]
    comp = compare_labels(a, b)
    by_rank = {int(round(d[i])): i for i in range(n)}
    bmw = comp.best_median_worst(4)
    assert bmw["best"] == [by_rank[r] for r in (1, 2, 3, 4)]
    assert bmw["worst"] == [by_rank[r] for r in (21, 20, 19, 18)]
    assert bmw["median"] == [by_rank[r] for r in (9, 10, 11, 12)]
    assert comp.worst(3, key="angle") == [by_rank[r] for r in (21, 20, 19)]
    assert comp.order("position")[0] == by_rank[1]
    # score: each error relative to its mean -> 2 for the average sample
    assert comp.score.mean() == pytest.approx(2.0)


def test_histogram_png(tmp_path) -> None:
    a, b = known_noise_case()
    comp = compare_labels(a, b, split_of={"f0": "train", "f1": "train", "f2": "test", "f3": "test"})
    path = save_histogram(comp.by_split(), tmp_path / "h" / "hist.png", title="t")
    img = np.asarray(Image.open(path).convert("RGB"))
    assert img.shape[0] > 300 and img.shape[1] > 600
    # two rows of panels, with the split colours drawn (train blue, test green)
    assert np.any(np.all(np.abs(img.astype(int) - [0x4c, 0x72, 0xb0]) < 40, axis=2))
    assert np.any(np.all(np.abs(img.astype(int) - [0x55, 0xa8, 0x68]) < 40, axis=2))
    rgb = figure_to_rgb(histogram_figure(comp))
    assert rgb.dtype == np.uint8 and rgb.ndim == 3 and rgb.shape[2] == 3
    empty = compare_labels([], [])
    assert empty.n == 0 and math.isnan(empty.summary.position_mae_m)
    assert len(histogram_figure(empty).axes) == 2  # an empty comparison still draws ("no pairs")


def test_summary_table_one_builder_for_every_layout() -> None:
    """Table 2 from a comparison, from named comparisons and from per-split summaries: splits in
    the one split order, an ``all`` row only where a comparison spans several splits, and the
    same cells in Markdown, HTML and text."""
    a, b = known_noise_case()
    split_of = {"f0": "train", "f1": "test", "f2": "train", "f3": ""}
    comp = compare_labels(a, b, a="alice/1", b="alice/2", split_of=split_of)
    table = summary_table(comp)
    assert [(r.split, r.summary.n) for r in table.rows] == [("train", 2), ("test", 1), (NO_SPLIT, 1), ("all", 4)]
    assert table.header() == ["Split", "n", "Position error (m)", "Angle error (°)"]
    md = table.markdown()
    assert "| train | 2 | 0.020 (0.010) | 4.000 (2.000) |" in md
    assert "| all | 4 | 0.025 (0.011) | 5.000 (2.236) |" in md
    assert "<td>test</td><td>1</td><td>0.020 (0.000)</td><td>4.000 (0.000)</td>" in table.html()
    lines = table.text().splitlines()
    assert lines[0] == "       train: n = 2     0.020 (0.010) m, 4.000 (2.000)°"
    assert table.text(position_digits=4).splitlines()[-1].endswith("0.0250 (0.0112) m, 5.000 (2.236)°")
    assert [r.split for r in summary_table(comp, total=False).rows] == ["train", "test", NO_SPLIT]
    # one split: no total row
    single = compare_labels(a, b, split_of={f"f{i}": "test" for i in range(4)})
    assert [r.split for r in summary_table(single).rows] == ["test"]
    # named comparisons get a comparison column
    named = summary_table([("r1 vs r2", comp), ("r1 vs r1", compare_labels(a, a))])
    assert named.header()[0] == "Comparison"
    assert "| r1 vs r1 | (no split) | 4 | 0.000 (0.000) | 0.000 (0.000) |" in named.markdown()
    # per-split summaries as model.evaluate returns them (split -> as_dict()), any order in
    by_split = {s: c.summary.as_dict() for s, c in reversed(comp.by_split().items())}
    from_dicts = summary_table(by_split)
    assert [r.split for r in from_dicts.rows] == ["train", "test", NO_SPLIT]
    assert from_dicts.rows[0].summary == comp.by_split()["train"].summary


def test_compare_imports_no_matplotlib_and_holds_no_figures() -> None:
    """compare is pure pairing; the figure functions live in annotator.figures only."""
    import subprocess
    import sys

    code = "import sys, annotator.compare; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"
    import annotator.compare as compare_module
    import annotator.figures as figures

    assert callable(figures.histogram_figure)
    for name in ("histogram_figure", "figure_to_rgb", "save_histogram"):
        assert not hasattr(compare_module, name), name

def test_plane_views_figure_draws_each_crop_with_both_planes():
    """One row per crop; in the edge-on panel the demonstrated plane is the line u = 0 and the
    predicted plane, tilted by a known angle about the view's depth axis, the line of that slope."""
    from annotator.figures import _edge_basis, plane_views_figure

    rng = np.random.default_rng(0)
    pts = rng.uniform(-0.1, 0.1, size=(500, 3))
    nz = np.array([0.2, -0.9, 0.3])
    nz /= np.linalg.norm(nz)
    across, up = _edge_basis(nz)
    assert abs(across @ up) < 1e-12 and abs(np.linalg.norm(across) - 1) < 1e-12 and np.allclose(up, nz)
    demo = np.r_[0.01, 0.0, 0.02, nz]
    tilt = np.radians(10.0)
    pred = np.r_[demo[:3], np.cos(tilt) * up + np.sin(tilt) * across]  # tilted within the view plane
    fig = plane_views_figure([("ear A", pts, demo, pred), ("ear B", pts, demo, demo)])
    axes = fig.axes
    assert len(axes) == 4
    (demo_line, pred_line) = [ln for ln in axes[1].get_lines() if len(ln.get_xdata()) == 2]
    assert np.allclose(demo_line.get_ydata(), 0.0)
    x, y = pred_line.get_xdata(), pred_line.get_ydata()
    assert abs((y[1] - y[0]) / (x[1] - x[0]) + np.tan(tilt)) < 1e-9  # the plane normal tilts by 10 degrees
    assert figure_to_rgb(fig).shape[2] == 3
    with pytest.raises(ValueError, match="at least one crop"):
        plane_views_figure([])


def test_training_figures_draw_the_val_curve_only_where_there_is_one(tmp_path):
    """A run's loss.png (annotator.figures, like every figure): train in matplotlib's first
    colour, val in its second only where the run has a val split; the size study's two panels."""
    from annotator.figures import loss_curve_figure, size_study_figure

    def has(path, rgb) -> bool:
        img = np.asarray(Image.open(path).convert("RGB")).astype(int)
        return bool(np.any(np.all(np.abs(img - rgb) < 30, axis=2)))

    blue, orange = [0x1f, 0x77, 0xb4], [0xff, 0x7f, 0x0e]
    rows = [{"epoch": e, "train_loss": 1.0 / (e + 1), "val_loss": 2.0 / (e + 1)} for e in range(4)]
    with_val = loss_curve_figure(rows, tmp_path / "a.png")
    without = loss_curve_figure([{**r, "val_loss": math.nan} for r in rows], tmp_path / "b.png")
    assert has(with_val, blue) and has(with_val, orange)
    assert has(without, blue) and not has(without, orange)
    study = [{"n_train": n, "position_mae_m": 0.01 / n, "position_std_m": 0.001, "angle_mae_deg": 5.0 / n,
              "angle_std_deg": 0.5} for n in (8, 16, 32)]
    img = Image.open(size_study_figure(study, tmp_path / "s.png"))
    assert img.size == (900, 350) and has(tmp_path / "s.png", blue)
