"""Comparisons over a real HDF5 label store, and the `annotator agreement` command."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from annotator.cli import main
from annotator.compare import SelectorError, compare, select
from annotator.geometry import CuttingPlane

from annotator.store import LabelStore, PredictionIn


def _rot(axis: np.ndarray, deg: float) -> np.ndarray:
    axis = axis / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    t = math.radians(deg)
    return np.eye(3) + math.sin(t) * k + (1 - math.cos(t)) * (k @ k)


#: (position offset m, angle deg) of round 2 against round 1, per frame; split of each frame.
NOISE = [(0.004, 3.0), (0.008, 5.0), (0.012, 7.0), (0.016, 9.0), (0.020, 11.0)]
SPLITS = ["train", "train", "val", "test", "test"]


def make_store(path: Path) -> dict:
    """5 cloud-less frames, one ROI each: alice round 1, alice round 2 (known noise), bob round 1
    on frames 0-1, a model `m1` that is exact on all but frame 4, and references = round 1."""
    rng = np.random.default_rng(11)
    truth = {}
    with LabelStore(path) as s:
        for i, ((d, t), split) in enumerate(zip(NOISE, SPLITS)):
            fid = s.add_cloudless_frame(f"f{i}", source="test", group=f"pig{i}", split=split)
            p0 = rng.normal(0, 0.05, 3) + [0, 0, 0.9]
            nz = rng.normal(0, 1, 3)
            nz /= np.linalg.norm(nz)
            step = rng.normal(0, 1, 3)
            step *= d / np.linalg.norm(step)
            nz2 = _rot(np.cross(nz, [0.3, 0.5, 0.8]), t) @ nz
            s.add_roi(fid, "ear", center=tuple(p0))
            s.add_reference(fid, "ear", CuttingPlane(p0, nz))
            s.add_demonstration(fid, "ear", p0, nz, annotator="alice", round=1)
            s.add_demonstration(fid, "ear", p0 + step, nz2, annotator="alice", round=2)
            if i < 2:
                s.add_demonstration(fid, "ear", p0, nz, annotator="bob", round=1)
            truth[fid] = (p0, nz, p0 + step, nz2)
        rows = [PredictionIn(fid, "ear", p[0] + (np.array([0.01, 0, 0]) if fid == "f4" else 0.0), p[1], 5.0, p[0])
                for fid, p in truth.items()]
        s.add_predictions("m1", rows)
    return truth


@pytest.fixture()
def store_path(tmp_path: Path) -> Path:
    path = tmp_path / "S.h5"
    make_store(path)
    return path


def test_select_and_compare_known_noise(store_path: Path) -> None:
    with LabelStore(store_path, readonly=True) as s:
        assert len(select(s, "alice/1")) == 5 and len(select(s, "round=1")) == 7
        assert len(select(s, "model=m1")) == 5 and len(select(s, "reference")) == 5
        comp = compare(s, "annotator=alice,round=1", "annotator=alice,round=2")
        with pytest.raises(SelectorError, match="models in the store: m1"):
            select(s, "model=nope")
        with pytest.raises(SelectorError, match="annotator=alice,round=1"):
            select(s, "annotator=carol")
        with pytest.raises(SelectorError, match="splits"):
            compare(s, "alice/1", "alice/2", split="holdout")
        test_only = compare(s, "alice/1", "alice/2", split="test")
        model = compare(s, "reference", "model=m1")
    np.testing.assert_allclose(comp.position_m, [d for d, _ in NOISE], atol=1e-12)
    np.testing.assert_allclose(comp.angle_deg, [t for _, t in NOISE], atol=1e-9)
    assert comp.summary.position_mae_m == pytest.approx(0.012)
    assert comp.summary.position_std_m == pytest.approx(math.sqrt(np.var([0.004, 0.008, 0.012, 0.016, 0.020])))
    assert comp.summary.angle_mae_deg == pytest.approx(7.0)
    assert comp.summary.angle_std_deg == pytest.approx(math.sqrt(8.0))
    assert comp.splits == tuple(SPLITS)
    assert test_only.frame_ids == ("f3", "f4") and test_only.summary.position_mae_m == pytest.approx(0.018)
    assert model.summary.n == 5
    np.testing.assert_allclose(model.position_m, [0, 0, 0, 0, 0.01], atol=1e-12)


def test_rounds_pair_same_annotator(store_path: Path) -> None:
    """round=1 holds alice and bob; round=2 only alice: frames 0-1 pair alice with alice."""
    with LabelStore(store_path, readonly=True) as s:
        comp = compare(s, "round=1", "round=2")
    assert comp.n == 5 and comp.only_a == 2 and comp.only_b == 0
    assert {x.annotator for x in comp.a_labels} == {"alice"}


def test_agreement_cli_json_and_text(store_path: Path, tmp_path: Path, capsys) -> None:
    hist = tmp_path / "agree.png"
    rc = main(["agreement", str(store_path), "--rounds", "1", "2", "--annotators", "alice", "--json", "--hist", str(hist)])
    assert rc in (0, None)
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {"n", "position_mae_m", "position_std_m", "angle_mae_deg", "angle_std_deg"}
    assert out["n"] == 5
    assert out["position_mae_m"] == pytest.approx(0.012) and out["angle_mae_deg"] == pytest.approx(7.0)
    assert Image.open(hist).size[0] > 500

    rc = main(["agreement", str(store_path), "--a", "alice/1", "--b", "alice/2", "--split", "test", "--worst", "2"])
    text = capsys.readouterr().out
    assert "n = 2" in text and "0.018 (0.002) m, 10.000 (1.000)°" in text
    lines = [ln.split() for ln in text.splitlines() if ln.strip()[:2] in ("f3", "f4")]
    assert [ln[0] for ln in lines] == ["f4", "f3"]  # worst first
    assert float(lines[0][3]) == pytest.approx(20.0) and float(lines[0][4]) == pytest.approx(11.0)
    assert "histogram" not in text
    assert not list(store_path.parent.glob("*agreement*.png")) and not list(Path.cwd().glob("*agreement*.png"))  # none unasked

    # model against reference through the same command
    main(["agreement", str(store_path), "--a", "reference", "--b", "model=m1", "--json", "--hist", str(hist)])
    out = json.loads(capsys.readouterr().out)
    assert out["n"] == 5 and out["position_mae_m"] == pytest.approx(0.01 / 5) and out["angle_mae_deg"] == 0.0


def test_agreement_cli_errors(store_path: Path, tmp_path: Path, capsys) -> None:
    assert main(["agreement", str(tmp_path / "missing.h5"), "--rounds", "1", "2"]) == 2
    assert "missing.h5" in capsys.readouterr().err
    assert main(["agreement", str(store_path), "--a", "alice/1"]) == 2
    assert "--b" in capsys.readouterr().err
    assert main(["agreement", str(store_path), "--a", "alice/1", "--b", "colour=red"]) == 2
    assert "colour=red" in capsys.readouterr().err
    assert main(["agreement", str(store_path), "--rounds", "1", "2", "--annotators", "carol"]) == 2
    assert "carol" in capsys.readouterr().err
