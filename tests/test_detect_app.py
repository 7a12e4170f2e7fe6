"""A detector's proposed ROIs in the labeling app (issue 25): drawn as proposals, never saved as
labels or ROIs until the labeler accepts one, places the tool on it or saves it; dismissed by
delete; hidden where a real ROI covers the ear; allowed in blind rounds, where suggestions stay
refused. Proposals are built here directly (the detector's own tests train one); the rules
under test are the workspace's and the session's."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from annotator.app.wording import desktop_text
from annotator.labeling.session import LabelingSession
from annotator.labeling.workspace import LabelingWorkspace
from annotator.errors import AnnotatorError
from annotator.model.detect_store import Proposal
from annotator.model.suggest import Suggestion
from annotator.store import LabelStore

from test_app_labeling import make_store

NZ = np.array([0.2, -0.1, -0.97]) / np.linalg.norm([0.2, -0.1, -0.97])


def proposals(ids: list[str]) -> dict:
    """Two proposed ears per frame (the bump frame's ear is at the middle, z about 0.9 m)."""
    return {(fid, rid): Proposal(np.array([x, 0.0, 0.92]), 0.9 - 0.1 * k, "det-a")
            for fid in ids for k, (rid, x) in enumerate((("det1", -0.05), ("det2", 0.05)))}


@pytest.fixture
def store(tmp_path: Path):
    path = tmp_path / "s.h5"
    return path, make_store(path, n_frames=3, rois=False)


def rois(path: Path) -> dict:
    with LabelStore(path, readonly=True) as s:
        return {(r.frame_id, r.roi_id): r for r in s.rois()}


def demos(path: Path) -> list:
    with LabelStore(path, readonly=True) as s:
        return s.demonstrations(include_deleted=True)


def test_proposals_are_shown_but_never_saved_untouched(store):
    path, ids = store
    ws = LabelingWorkspace(path, prefetch=False, proposals=proposals(ids))
    try:
        s = LabelingSession(ws, "alice")
        st = s.open(0)
        assert [r.roi_id for r in st.rois] == ["det1", "det2"] and st.selected == "det1"
        assert all(r.proposal is not None and r.proposal.model == "det-a" for r in st.rois)
        assert st.tool_p0 is not None and not st.tool_placed
        s.next_frame()  # a frame switch autosaves: nothing was placed, nothing is written
        s.prev_frame()
        s.next_unlabeled()
        s.close()
        assert rois(path) == {} and demos(path) == []
        assert not ws.is_labeled(ids[0], "alice")
    finally:
        ws.close()


def test_accepting_placing_or_saving_makes_a_proposal_real(store):
    path, ids = store
    ws = LabelingWorkspace(path, prefetch=False, proposals=proposals(ids))
    try:
        s = LabelingSession(ws, "alice")
        s.open(0)
        st = s.accept_suggestion()  # P on a proposal without a suggestion: keep it as an ROI
        assert "kept the proposed det1 as an ROI" in desktop_text(st.messages[0])  # P and a save say the same
        r = rois(path)[(ids[0], "det1")]
        assert r.provenance == "model:det-a" and demos(path) == []
        np.testing.assert_array_equal(r.center, [-0.05, 0.0, 0.92])
        assert st.roi("det1").proposal is None and st.roi("det2").proposal is not None
        s.open(1)
        st = s.save()  # save on an untouched proposal: a real ROI, still no label
        assert "kept the proposed det1" in desktop_text(st.messages[0])
        assert (ids[1], "det1") in rois(path) and demos(path) == []
        s.select_roi("det2")
        st = s.click((0.0, 0.0, 0.0), (0.0, 0.0, 1.0))  # the tool placed on the ear
        assert st.tool_placed and (ids[1], "det2") in rois(path)
        s.save()
        (d,) = demos(path)
        assert (d.frame_id, d.roi_id, d.status, d.annotator) == (ids[1], "det2", "ok", "alice")
        assert (ids[1], "det2") in rois(path) and (ids[0], "det2") not in rois(path)
    finally:
        ws.close()


def test_delete_dismisses_a_proposal_and_a_covered_ear_is_not_proposed(store):
    path, ids = store
    with LabelStore(path) as st:
        st.add_roi(ids[2], "ear", center=(0.06, 0.01, 0.92))  # 1.4 cm from det2: the same ear
    ws = LabelingWorkspace(path, prefetch=False, proposals=proposals(ids))
    try:
        s = LabelingSession(ws, "alice")
        st = s.open(2)
        assert {r.roi_id for r in st.rois} == {"ear", "det1"}
        st = s.select_roi("det1")
        st = s.delete_label()
        assert [r.roi_id for r in st.rois] == ["ear"] and set(rois(path)) == {(ids[2], "ear")}
        st = s.open(2)  # dismissed for good in this server
        assert [r.roi_id for r in st.rois] == ["ear"]
    finally:
        ws.close()


def test_blind_rounds_allow_proposals_and_still_refuse_suggestions(store):
    path, ids = store
    ws = LabelingWorkspace(path, round=2, prefetch=False, proposals=proposals(ids))
    try:
        s = LabelingSession(ws, "bob")
        st = s.open(s.first_index())
        assert {r.roi_id for r in st.rois} == {"det1", "det2"} and st.suggestion is None
        assert all(r.p0 is None for r in st.rois)  # a proposal carries no plane
    finally:
        ws.close()
    sug = {k: Suggestion(np.array([-0.05, 0.0, 0.91]), NZ, 0.001, 0.01, "m1") for k in proposals(ids)}
    with pytest.raises(AnnotatorError, match="blind"):
        LabelingWorkspace(path, round=2, proposals=proposals(ids), suggestions=sug)


def test_a_proposed_ear_starts_at_the_suggestion_and_accepting_saves_both(store):
    path, ids = store
    sug = {k: Suggestion(np.array([-0.05, 0.0, 0.91]), NZ, 0.001, 0.01, "m1") for k in proposals(ids)}
    ws = LabelingWorkspace(path, prefetch=False, proposals=proposals(ids), suggestions=sug)
    try:
        s = LabelingSession(ws, "alice")
        st = s.open(0)
        assert st.suggestion == ("m1", 0.001, 0.01) and not st.tool_placed
        np.testing.assert_array_equal(st.tool_p0, [-0.05, 0.0, 0.91])
        s.accept_suggestion()
        (d,) = demos(path)
        assert (d.roi_id, d.provenance) == ("det1", "suggest:m1 accepted")
        assert rois(path)[(ids[0], "det1")].provenance == "model:det-a"
    finally:
        ws.close()
