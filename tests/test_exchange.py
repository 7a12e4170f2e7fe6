"""The store's import and export modules (cloud_import, plane_rows, selection, row_export,
paper_export) through the Python API, and the export-labels / import CLI over them, on the
shared reference data and real files made here."""

from __future__ import annotations

import csv
import json
import os
import shutil
import stat
from pathlib import Path

import numpy as np
import pytest

from annotator.cli import main
from annotator.errors import StoreError
from annotator.clouds import Frame, read_paper_dir, write_bag
from annotator.store import LabelStore
from annotator.store.cloud_import import import_clouds
from annotator.store.paper_export import FRAME_IDS_FILE, export_paper
from annotator.store.plane_rows import import_planes, read_plane_rows
from annotator.store.row_export import csv_text, export_rows, label_rows, rows_text, write_rows
from annotator.store.provenance import (
    import_provenance,
    is_model_made,
    is_model_provenance,
    model_provenance,
    parse_provenance,
    plane_row_provenance,
    provenance_kind,
    serve_provenance,
    suggestion_provenance,
)
from annotator.store.selection import LabelConflictError, select_labels


def _ears(shared_data: Path, n: int) -> list[Path]:
    plys = sorted((shared_data / "real_ears").glob("*.ply"))[:n]
    assert len(plys) == n
    return plys


@pytest.fixture
def umask022():
    old = os.umask(0o022)
    yield
    os.umask(old)


# ---------------------------------------------------------------- import


def test_import_clouds_reports_frames_labels_and_skips(shared_data: Path, tmp_path: Path) -> None:
    plys = _ears(shared_data, 3)
    store = tmp_path / "ears.h5"
    rep = import_clouds(plys, store, annotator="expert")
    assert rep.ok and rep.created
    assert rep.frame_ids == [p.stem for p in plys] and rep.n_frames == 3 and rep.n_labels == 3
    assert [f.path for f in rep.imported] == plys
    with LabelStore(store, readonly=True) as s:
        assert s.frame_ids() == rep.frame_ids
        d = s.demonstrations(annotator="expert", round=1)
        assert len(d) == 3 and {x.provenance for x in d} == {f"import:{p.name}" for p in plys}
        # the ROI sits at the bounding-box centre of the cloud, never at P0
        roi = s.rois(plys[0].stem)[0]
        pts = s.load_frame(plys[0].stem).points
        np.testing.assert_allclose(roi.center, (pts.min(0).astype(float) + pts.max(0)) / 2)
    again = import_clouds(plys[:2], store, annotator="expert")
    assert again.ok and again.n_frames == 0 and [fid for _, fid in again.skipped] == rep.frame_ids[:2]
    assert not again.created


def test_import_clouds_into_an_open_store(shared_data: Path, tmp_path: Path) -> None:
    with LabelStore(tmp_path / "S.h5") as s:
        rep = import_clouds(_ears(shared_data, 1), s, annotator="expert", round=2, split="test", group="pig7")
        assert rep.ok
        s.add_roi(rep.frame_ids[0], "extra")  # still open: import_clouds leaves a store it was given open
        info = s.frame_info(rep.frame_ids[0])
        assert (info.split, info.group) == ("test", "pig7")
        assert s.demonstrations()[0].round == 2


def test_refused_depth_png_import_creates_no_store_and_names_the_flag(shared_data: Path, tmp_path: Path, capsys) -> None:
    """A 640x480 depth PNG without intrinsics is refused and no empty store is left behind. An existing store is never removed by a refused import."""
    png = shared_data / "kinect_frames" / "tum_depth.png"
    store = tmp_path / "K.h5"
    assert main(["import", str(png), "--store", str(store)]) == 1
    out = capsys.readouterr().out
    assert "tum_depth.png" in out and "intrinsics" in out
    assert not store.exists() and list(tmp_path.iterdir()) == []
    rep = import_clouds([png], store)
    assert not rep.ok and not rep.created and not store.exists()

    # refused only while writing (an annotator name the store refuses): the store it had just
    # created goes again, with every file beside it
    rep = import_clouds(_ears(shared_data, 1), store, annotator=" expert")
    assert not rep.ok and "whitespace" in rep.refused[0][1] and list(tmp_path.iterdir()) == []

    with LabelStore(store) as s:
        s.add_cloudless_frame("kept")
    rep = import_clouds([png, tmp_path / "missing.pcd"], store)
    assert len(rep.refused) == 2 and rep.n_frames == 0
    with LabelStore(store, readonly=True) as s:
        assert s.frame_ids() == ["kept"]


def test_depth_png_refusal_names_the_cli_flag(shared_data: Path, tmp_path: Path, capsys) -> None:
    png = shared_data / "kinect_frames" / "tum_depth.png"
    assert main(["import", str(png), "--store", str(tmp_path / "K.h5")]) == 1
    out = capsys.readouterr().out
    assert "--intrinsics" in out and "intrinsics=" not in out


def test_depth_png_import_with_intrinsics_as_the_readme_shows(shared_data: Path, tmp_path: Path, capsys) -> None:
    kf = shared_data / "kinect_frames"
    intr = tmp_path / "tum.json"
    intr.write_text(json.dumps({"fx": 525.0, "fy": 525.0, "cx": 319.5, "cy": 239.5, "depth_scale": 5000.0}))
    store = tmp_path / "K.h5"
    assert main(["import", str(kf / "tum_depth.png"), "--store", str(store), "--intrinsics", str(intr)]) == 0
    assert "imported 1 files: 1 frames" in capsys.readouterr().out
    with LabelStore(store, readonly=True) as s:
        f = s.load_frame("tum_depth")
        assert f.shape == (480, 640) and f.colors is not None and f.n_valid > 100_000


def test_a_directory_of_clouds_imports_each_and_a_paper_sample_can_leave_its_planes(
    shared_data: Path, tmp_path: Path, capsys
) -> None:
    """Finding 9: `annotator import DIR` of PCDs was refused as a paper layout, and a paper
    sample's planes could not be left out."""
    import shutil

    kf = shared_data / "kinect_frames"
    folder = tmp_path / "frames"
    folder.mkdir()
    for name in ("office1.pcd", "milk_cartoon_all_small_clorox.pcd", "tum_depth.png", "tum_color.png"):
        shutil.copy(kf / name, folder / name)
    intr = tmp_path / "tum.json"
    intr.write_text(json.dumps({"fx": 525.0, "fy": 525.0, "cx": 319.5, "cy": 239.5, "depth_scale": 5000.0}))
    store = tmp_path / "K.h5"
    assert main(["import", str(folder), "--store", str(store), "--intrinsics", str(intr)]) == 0
    assert "imported 3 files: 3 frames" in capsys.readouterr().out  # the colour PNG goes with its depth
    with LabelStore(store, readonly=True) as s:
        assert sorted(s.frame_ids()) == ["milk_cartoon_all_small_clorox", "office1", "tum_depth"]
        assert s.load_frame("tum_depth").colors is not None
    ears = tmp_path / "E.h5"
    assert main(["import", *map(str, _ears(shared_data, 2)), "--store", str(ears), "--no-planes"]) == 0
    with LabelStore(ears, readonly=True) as s:
        assert s.demonstrations() == [] and [r.roi_id for r in s.rois()] == ["roi0", "roi0"]


def test_import_planes_and_read_plane_rows(shared_data: Path, tmp_path: Path) -> None:
    pp = shared_data / "paper_predictions"
    demo = read_plane_rows(pp / "head_test_demonstrated.npy")
    assert demo.shape[1] == 6 and demo.dtype == np.float64
    store = tmp_path / "S.h5"
    rep = import_planes([pp / "head_test_demonstrated.npy"], store, annotator="paper", split="test")
    assert rep.ok and rep.n_labels == len(demo) and rep.frame_ids[0] == "head_test/0000"
    rep = import_planes([pp / "head_test_predicted.npy"], store, model_id="pointnet")
    assert rep.ok and rep.imported[0].what == "predictions of pointnet"
    with LabelStore(store, readonly=True) as s:
        assert len(s.predictions("pointnet")) == len(demo) == len(s.frame_ids())
    bad = tmp_path / "bad.csv"
    bad.write_text("1,2,3\n")
    rep = import_planes([bad], tmp_path / "new.h5", annotator="a")
    assert not rep.ok and "(N,6)" in rep.refused[0][1] and not (tmp_path / "new.h5").exists()


# ---------------------------------------------------------------- select_labels


def _mixed_store(shared_data: Path, path: Path) -> list[str]:
    """The issue's scenario: an expert's import of 4 real ears, a second annotator on two of
    them, a reviewer who accepted a model's prediction on one and corrected it on another (the
    review app saves them as the reviewer's demonstrations with provenance model:ID /
    model:ID corrected)."""
    rep = import_clouds(_ears(shared_data, 4), path, annotator="expert")
    fids = rep.frame_ids
    with LabelStore(path) as s:
        for fid in fids[:2]:
            e = s.demonstrations(annotator="expert", frame_id=fid)[0]
            s.add_demonstration(fid, "roi0", e.p0 + [0.004, 0, 0], e.nz, "bob", 1, provenance="annotator serve")
        e = s.demonstrations(annotator="expert", frame_id=fids[2])[0]
        s.add_demonstration(fids[2], "roi0", e.p0 + [0.0275, 0, 0], e.nz, "reviewer", 1,
                            provenance="model:m1", comment="accepted in review")
        e = s.demonstrations(annotator="expert", frame_id=fids[3])[0]
        s.add_demonstration(fids[3], "roi0", e.p0 + [0.001, 0, 0], e.nz, "reviewer", 1,
                            provenance="model:m1 corrected", comment="corrected in review")
    return fids


def test_select_labels_refuses_to_mix_sources_and_shows_who_labelled_what(shared_data: Path, tmp_path: Path) -> None:
    path = tmp_path / "S.h5"
    fids = _mixed_store(shared_data, path)
    with LabelStore(path, readonly=True) as s:
        with pytest.raises(LabelConflictError) as err:
            select_labels(s)
        msg = str(err.value)
        assert "--annotator" in msg and "--mean-rounds" in msg and f"{fids[0]}/roi0" in msg
        table = {(r["annotator"], r["round"], r["kind"]): (r["labels"], r["shared ROIs"]) for r in err.value.table}
        # the accepted model prediction is no candidate at all; the correction is human
        assert table == {("bob", 1, "annotator serve"): (2, 2), ("expert", 1, "import"): (4, 3),
                         ("reviewer", 1, "model corrected"): (1, 1)}

        expert = select_labels(s, annotator="expert")
        assert sorted(expert.planes) == [(f, "roi0") for f in fids]
        assert expert.counts() == [{"annotator": "expert", "round": 1, "kind": "import", "samples": 4}]
        for (fid, _), (p0, _) in expert.planes.items():
            np.testing.assert_array_equal(p0, s.demonstrations(annotator="expert", frame_id=fid)[0].p0)

        reviewer = select_labels(s, annotator="reviewer")  # the model's own plane never enters by default
        assert list(reviewer.planes) == [(fids[3], "roi0")] and len(reviewer.excluded) == 1
        assert "left out: 1 accepted model predictions" in reviewer.table()
        both = select_labels(s, annotator="reviewer", include_models=True)
        assert sorted(both.planes) == sorted([(fids[2], "roi0"), (fids[3], "roi0")])

        mean = select_labels(s, mean_rounds=True)
        assert len(mean.planes) == 4 and len(mean.sources[(fids[0], "roi0")]) == 2
        exp0 = s.demonstrations(annotator="expert", frame_id=fids[0])[0].p0
        np.testing.assert_allclose(mean.planes[(fids[0], "roi0")][0], exp0 + [0.002, 0, 0], atol=1e-12)
        np.testing.assert_allclose(mean.planes[(fids[2], "roi0")][0],  # the expert's alone: the model is out
                                   s.demonstrations(annotator="expert", frame_id=fids[2])[0].p0)
        assert {(r["annotator"], r["samples"]) for r in mean.counts([(fids[0], "roi0")])} == {("bob", 1), ("expert", 1)}


def test_provenance_kinds() -> None:
    assert provenance_kind("model:m1") == "model"
    assert provenance_kind("model:run-3 corrected") == "model corrected"
    assert provenance_kind("import:ear_000.ply") == "import"
    assert provenance_kind("import-planes:x.npy#3") == "import-planes"
    assert provenance_kind("annotator serve (vr)") == "annotator serve"
    assert provenance_kind("cli:label") == "cli"
    assert provenance_kind("") == "unrecorded"
    assert provenance_kind("suggest:m1 accepted") == "suggest accepted"
    assert provenance_kind("suggest:m1 adjusted") == "suggest adjusted"
    assert provenance_kind("synthetic") == "synthetic"


def test_provenance_builders_write_the_stored_strings_and_parse_back() -> None:
    """The one home's builders give the strings on disk (docs/store.md) byte for byte, and the
    parser returns the kind and the model / file they name."""
    built = {
        model_provenance("m1"): ("model:m1", "model", "m1", True),
        model_provenance("run 3", corrected=True): ("model:run 3 corrected", "model corrected", "run 3", False),
        suggestion_provenance("m1", accepted=True): ("suggest:m1 accepted", "suggest accepted", "m1", True),
        suggestion_provenance("m1", accepted=False): ("suggest:m1 adjusted", "suggest adjusted", "m1", False),
        import_provenance("ear_000.ply"): ("import:ear_000.ply", "import", "ear_000.ply", False),
        plane_row_provenance("x.npy", 3): ("import-planes:x.npy#3", "import-planes", "x.npy#3", False),
        serve_provenance(): ("annotator serve", "annotator serve", "", False),
        serve_provenance("vr"): ("annotator serve (vr)", "annotator serve", "vr", False),
    }
    for text, (stored, kind, source, model_made) in built.items():
        assert text == stored
        assert parse_provenance(text) == (kind, source), text
        assert is_model_provenance(text) is model_made, text
    assert is_model_made("model:det corrected") and not is_model_made("suggest:m1 accepted")


# ---------------------------------------------------------------- export-labels


def _bag_store(tmp_path: Path) -> tuple[Path, list[Frame]]:
    rng = np.random.default_rng(5)
    frames = [Frame(points=rng.normal(size=(30, 3)).astype(np.float32)) for _ in range(3)]
    bag = write_bag(tmp_path / "run1.bag", frames, topic="/kinect/points")
    store = tmp_path / "S.h5"
    assert import_clouds([bag], store).ok
    with LabelStore(store) as s:
        for i, fid in enumerate(s.frame_ids()):
            s.add_roi(fid, "ear", (0, 0, 0))
            s.add_demonstration(fid, "ear", (0.01 * i, -0.02, 0.5), (0, 0, 1), "=cmd|' /C calc'!A0", 1,
                                comment="@SUM(A1:A9)" if i == 0 else "-2+3")
    return store, frames


def test_paper_export_of_bag_frame_ids_writes_safe_names_and_a_map(tmp_path: Path, capsys) -> None:
    """Frame ids with '/' (every bag import) get safe file names; frame_ids.json maps them back,
    and importing the export restores the original ids."""
    store, frames = _bag_store(tmp_path)
    out = tmp_path / "paper"
    assert main(["export-labels", str(store), "--format", "paper", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "wrote 3 samples" in printed and FRAME_IDS_FILE in printed
    mapping = json.loads((out / FRAME_IDS_FILE).read_text())
    assert sorted(mapping.values()) == [f"run1/kinect/points/{i}" for i in range(3)]
    assert all("/" not in n and (out / f"{n}.ply").is_file() and (out / f"{n}.json").is_file() for n in mapping)
    assert sorted(p.name for p in out.iterdir() if p.suffix == ".ply") == sorted(f"{n}.ply" for n in mapping)
    back = {lf.name: lf for lf in read_paper_dir(out)}
    for name, fid in mapping.items():
        i = int(fid.rsplit("/", 1)[1])
        assert np.array_equal(back[name].frame.points, frames[i].points)
        assert back[name].planes[0].p0.tolist() == [0.01 * i, -0.02, 0.5]
    rep = import_clouds([out], tmp_path / "back.h5", annotator="ann")
    assert rep.ok and sorted(rep.frame_ids) == sorted(mapping.values())


def test_csv_export_neutralises_formulas_and_keeps_numbers(tmp_path: Path, capsys) -> None:
    store, _ = _bag_store(tmp_path)
    out = tmp_path / "l.csv"
    assert main(["export-labels", str(store), "--format", "csv", "--out", str(out)]) == 0
    recs = list(csv.DictReader(out.open()))
    assert len(recs) == 3
    for r in recs:
        assert r["annotator"] == "'=cmd|' /C calc'!A0"
        assert r["comment"][0] == "'" and r["comment"][1:] in ("@SUM(A1:A9)", "-2+3")
        assert float(r["p0_y"]) == -0.02  # numbers stay numbers, minus sign and all
    with LabelStore(store, readonly=True) as s:
        text = csv_text(label_rows(s))
    assert "\n=" not in text and ",=" not in text and ",@" not in text and ",-2+3" not in text
    # JSON keeps the text as it is
    assert main(["export-labels", str(store), "--format", "json", "--out", str(tmp_path / "l.json")]) == 0
    assert {r["annotator"] for r in json.loads((tmp_path / "l.json").read_text())} == {"=cmd|' /C calc'!A0"}


def test_exported_files_get_the_umask_mode(tmp_path: Path, umask022, capsys) -> None:
    store, _ = _bag_store(tmp_path)
    for fmt in ("json", "csv"):
        out = tmp_path / f"l.{fmt}"
        assert main(["export-labels", str(store), "--format", fmt, "--out", str(out)]) == 0
        assert stat.S_IMODE(out.stat().st_mode) == 0o644, fmt
    out = tmp_path / "paper"
    assert main(["export-labels", str(store), "--format", "paper", "--out", str(out)]) == 0
    modes = {p.name: stat.S_IMODE(p.stat().st_mode) for p in out.iterdir()}
    assert len(modes) == 7 and set(modes.values()) == {0o644}, modes
    os.umask(0o077)
    with LabelStore(store, readonly=True) as s:
        write_rows(label_rows(s), tmp_path / "private.json")
    assert stat.S_IMODE((tmp_path / "private.json").stat().st_mode) == 0o600


def test_a_failed_paper_export_changes_nothing_in_out(tmp_path: Path) -> None:
    """The paper layout is built aside and moved in only when every sample was written: an
    export that fails on its third frame (a damaged cloud file) leaves the earlier export in OUT
    as it was, and no temporary files."""
    store, _ = _bag_store(tmp_path)
    out = tmp_path / "paper"
    with LabelStore(store, readonly=True) as s:
        first = export_paper(s, out)
    assert first.n_samples == 3
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    with LabelStore(store) as s:
        for fid in s.frame_ids():
            s.add_demonstration(fid, "ear", (0, 0, 0.4), (0, 1, 0), "=cmd|' /C calc'!A0", 1)  # new planes
    cloud = next((tmp_path / "S.frames").glob("run1_kinect_points_2-*"))
    with cloud.open("r+b") as fh:
        fh.truncate(200)
    with LabelStore(store, readonly=True) as s:
        with pytest.raises(StoreError, match="run1_kinect_points_2"):  # names the damaged file
            export_paper(s, out)
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before


def _files(d: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in d.iterdir() if p.is_file()}


def _export_killed_at(store: Path, out: Path, k: int) -> int:
    """Re-export into ``out`` in a forked child that SIGKILLs itself at its k-th file-system step
    (fsync, rename or replace); returns the number of steps when it was not killed."""
    import signal

    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        os.close(r)
        calls = [0]

        def hook(fn):
            def step(*a, **kw):
                calls[0] += 1
                if calls[0] == k:
                    os.kill(os.getpid(), signal.SIGKILL)
                return fn(*a, **kw)
            return step

        os.fsync, os.rename, os.replace = hook(os.fsync), hook(os.rename), hook(os.replace)
        try:
            with LabelStore(store, readonly=True) as s:
                export_paper(s, out)
            os.write(w, str(calls[0]).encode())
        finally:
            os._exit(0)
    os.close(w)
    got = os.read(r, 64)
    os.close(r)
    os.waitpid(pid, 0)
    return int(got) if got else -1


def test_a_killed_paper_re_export_leaves_the_old_export_or_the_new_one(tmp_path: Path) -> None:
    """Issue 24 item 11. Before: the samples were moved into OUT one by one, so a re-export killed
    among them left old and new samples mixed, and its ``.export-*`` folder inside OUT. Now the
    directory is built aside and swapped in whole: killed at its file-system steps, OUT
    holds exactly the old export or exactly the new one, and the next export cleans up."""
    store, _ = _bag_store(tmp_path)
    out = tmp_path / "paper"
    with LabelStore(store, readonly=True) as s:
        export_paper(s, out)
    old = _files(out)
    with LabelStore(store) as s:
        for fid in s.frame_ids():
            s.add_demonstration(fid, "ear", (0, 0, 0.4), (0, 1, 0), "=cmd|' /C calc'!A0", 1)  # new planes
    with LabelStore(store, readonly=True) as s:
        export_paper(s, tmp_path / "ref")
    new = _files(tmp_path / "ref")
    assert old.keys() == new.keys() and old != new
    saved = tmp_path / "saved"
    shutil.copytree(out, saved)
    steps = _export_killed_at(store, out, 0)
    assert steps > 3
    shutil.rmtree(out)
    shutil.copytree(saved, out)
    seen = set()
    # the samples are written first (atomic file writes), the directory is published last: kill
    # at the first step and at each of the last 8 (the old code's 7 moves into OUT among them)
    for k in sorted({1, *range(max(1, steps - 7), steps + 1)}):
        assert _export_killed_at(store, out, k) == -1  # killed
        got = _files(out)
        assert got in (old, new), (k, sorted(n for n in got if got[n] != old.get(n)))
        seen.add("new" if got == new else "old")
        shutil.rmtree(out)
        shutil.copytree(saved, out)  # the next kill starts from the old export again
    assert seen == {"old", "new"}
    with LabelStore(store, readonly=True) as s:
        export_paper(s, out)
    assert _files(out) == new
    assert [p.name for p in out.iterdir() if p.is_dir()] == []
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".paper")) == []


def test_a_paper_export_never_replaces_a_directory_of_other_files(tmp_path: Path) -> None:
    store, _ = _bag_store(tmp_path)
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    with LabelStore(store, readonly=True) as s, pytest.raises(StoreError, match="notes.txt.*new or empty"):
        export_paper(s, out)
    assert _files(out) == {"notes.txt": b"mine"}


def test_paper_export_refuses_mixed_sources_with_the_table(tmp_path: Path, capsys) -> None:
    store, _ = _bag_store(tmp_path)
    with LabelStore(store) as s:
        fid = s.frame_ids()[1]
        s.add_demonstration(fid, "ear", (0, 0, 0.4), (0, 1, 0), "bob", 1)  # two annotators on one ROI
        s.add_cloudless_frame("planes-only")
        s.add_roi("planes-only", "ear")
        s.add_demonstration("planes-only", "ear", (0, 0, 0.4), (0, 1, 0), "bob", 1)
    assert main(["export-labels", str(store), "--format", "paper", "--out", str(tmp_path / "p")]) == 2
    err = capsys.readouterr().err
    assert "--annotator" in err and "bob" in err and "shared ROIs" in err
    with LabelStore(store, readonly=True) as s:
        bob = export_paper(s, tmp_path / "bob", annotator="bob")
    assert bob.n_samples == 1 and bob.notes == ["planes-only: no cloud (planes-only sample)"]


def test_rob_parallel_to_nz_gives_a_pose_error_and_a_bad_rob_a_clear_error(tmp_path: Path, capsys) -> None:
    store, _ = _bag_store(tmp_path)  # every nz is (0, 0, 1)
    with LabelStore(store, readonly=True) as s:
        rows = label_rows(s, rob=(0.0, 0.0, 2.0))
    assert len(rows) == 3 and all(r["position"] is None and "parallel" in r["pose_error"] for r in rows)
    assert main(["export-labels", str(store), "--rob", "0", "0", "0"]) == 2
    captured = capsys.readouterr()
    assert "rob" in captured.err and captured.out == ""


def test_streamed_export_writes_the_bytes_of_the_row_list(tmp_path: Path, capsys) -> None:
    """export_rows (what export-labels runs, a row at a time) writes what write_rows of the
    whole list writes: JSON, and CSV whose pose_error column only a later row needs, deleted
    labels without a plane, a model's predictions, no rows at all; to a file or a stream."""
    import io

    from annotator.store import PredictionIn

    store, _ = _bag_store(tmp_path)
    with LabelStore(store) as s:
        fids = s.frame_ids()
        s.add_demonstration(fids[1], "ear", None, None, "bob", 1, status="deleted")
        s.add_demonstration(fids[0], "ear", (0.0, 0.1, 0.4), (0, 0.6, 0.8), "bob", 1, comment='a "b",\nc')
        s.add_demonstration(fids[2], "ear", (0.0, 0.0, 0.4), (0, -1, 0), "bob", 1)  # rob (0,-1,0) || nz: no pose
        s.add_predictions("m", [PredictionIn(f, "ear", (0.0, 0.0, 0.5), (0, 0, 1), 3.5) for f in fids])
    cases = [{}, {"annotator": "bob", "all_versions": True}, {"annotator": "bob"}, {"model_id": "m"},
             {"annotator": "nobody"}, {"rob": (0.0, 0.0, 1.0)}]
    with LabelStore(store, readonly=True) as s:
        for sel in cases:
            rows = label_rows(s, **sel)
            for fmt in ("json", "csv"):
                want = tmp_path / f"want.{fmt}"
                write_rows(rows, want, fmt)
                got = tmp_path / f"got.{fmt}"
                assert export_rows(s, got, fmt, **sel) == len(rows)
                assert got.read_bytes() == want.read_bytes(), (sel, fmt)
                buf = io.StringIO()
                export_rows(s, buf, fmt, **sel)
                assert buf.getvalue() == rows_text(rows, fmt)
        csv_rows = list(csv.DictReader(io.StringIO(rows_text(label_rows(s, annotator="bob", all_versions=True), "csv"))))
    assert [bool(r["pose_error"]) for r in csv_rows] == [False, False, True]  # only the last row lacks a pose
    assert csv_rows[0]["p0_x"] == "" and csv_rows[1]["comment"] == 'a "b",\nc'


def test_a_non_utf8_file_name_is_refused_and_the_batch_goes_on(tmp_path: Path, capsys) -> None:
    """A file name that is not UTF-8 cannot be a frame id: that file is refused with a reason
    (bytes shown escaped), the files after it are imported and the summary printed."""
    from annotator.clouds import write_ply

    frame = Frame(points=np.random.default_rng(0).normal(size=(20, 3)).astype(np.float32))
    good = write_ply(tmp_path / "a.ply", frame)
    bad = Path(os.fsdecode(os.fsencode(str(tmp_path)) + b"/b\xff.ply"))
    bad.write_bytes(good.read_bytes())
    last = write_ply(tmp_path / "c.ply", Frame(points=frame.points + 1))
    store = tmp_path / "S.h5"
    assert main(["import", str(good), str(bad), str(last), "--store", str(store)]) == 1
    out = capsys.readouterr().out
    assert "imported 2 files: 2 frames" in out and "b\\xff.ply" in out and "UTF-8" in out
    with LabelStore(store, readonly=True) as s:
        assert s.frame_ids() == ["a", "c"]


def test_annotator_export_never_mixes_label_sources(shared_data: Path, tmp_path: Path, capsys) -> None:
    """The issue's scenario through `annotator export`: the default refuses with the table of who
    labelled what; --annotator expert trains on the expert's planes only; the model's accepted
    prediction never enters by default; every export prints and stores its source counts."""
    import h5py

    path = tmp_path / "S.h5"
    fids = _mixed_store(shared_data, path)
    ts = tmp_path / "train.h5"
    assert main(["export", str(path), "--out", str(ts), "--points", "64"]) == 2
    err = capsys.readouterr().err
    assert "--annotator" in err and "expert" in err and "bob" in err and "model corrected" in err
    assert not ts.exists()

    assert main(["export", str(path), "--out", str(ts), "--points", "64", "--annotator", "expert"]) == 0
    out = capsys.readouterr().out
    assert "wrote 4 samples" in out and "expert" in out and "import" in out
    with h5py.File(ts, "r") as f:
        assert json.loads(f.attrs["label_counts"]) == [{"annotator": "expert", "round": 1, "kind": "import", "samples": 4}]
        assert sorted(x.decode() for x in f["frame_id"][()]) == sorted(fids)
        p0 = f["p0"][()] + f["offset"][()]
        frame_ids = [x.decode() for x in f["frame_id"][()]]
    with LabelStore(path, readonly=True) as s:
        for fid, p in zip(frame_ids, p0):
            np.testing.assert_allclose(p, s.demonstrations(annotator="expert", frame_id=fid)[0].p0, atol=1e-6)

    assert main(["export", str(path), "--out", str(ts), "--points", "64", "--annotator", "reviewer"]) == 0
    out = capsys.readouterr().out
    assert "wrote 1 samples" in out and "left out: 1 accepted model predictions" in out
    with h5py.File(ts, "r") as f:
        assert [x.decode() for x in f["frame_id"][()]] == [fids[3]]  # the correction, not the model's plane
        assert json.loads(f.attrs["label_counts"])[0]["kind"] == "model corrected"
    assert main(["export", str(path), "--out", str(ts), "--points", "64", "--annotator", "reviewer",
                 "--include-models"]) == 0
    assert "wrote 2 samples" in capsys.readouterr().out

    assert main(["export", str(path), "--out", str(ts), "--points", "64", "--mean-rounds"]) == 0
    with h5py.File(ts, "r") as f:
        counts = {(c["annotator"], c["kind"]): c["samples"] for c in json.loads(f.attrs["label_counts"])}
    assert counts == {("bob", "annotator serve"): 2, ("expert", "import"): 4, ("reviewer", "model corrected"): 1}


def test_import_into_a_missing_directory_is_one_clear_error(tmp_path: Path, capsys) -> None:
    frame = Frame(points=np.zeros((5, 3), np.float32))
    from annotator.clouds import write_ply

    ply = write_ply(tmp_path / "a.ply", frame)
    assert main(["import", str(ply), "--store", str(tmp_path / "no" / "S.h5")]) == 2
    err = capsys.readouterr().err
    assert "does not exist" in err and str(tmp_path / "no") in err
