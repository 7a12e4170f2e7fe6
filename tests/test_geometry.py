"""Cutting planes, tool poses, quaternions and the error metrics."""

from __future__ import annotations

import numpy as np
import pytest

from annotator.errors import AnnotatorError
from annotator.geometry import (
    DEFAULT_ROB,
    CuttingPlane,
    RollUndefinedError,
    angle_errors_deg,
    compare_planes,
    drawing_rotation,
    matrix_to_quaternion,
    position_errors_m,
    quaternion_to_matrix,
    roll_defined,
    summarize_errors,
    tool_pose,
    tool_rotation,
)


def shepperd(rot: np.ndarray) -> np.ndarray:
    """Independent reference: Shepperd's method (1978), largest-pivot selection, w >= 0."""
    t = np.trace(rot)
    cands = [t, rot[0, 0], rot[1, 1], rot[2, 2]]
    k = int(np.argmax(cands))
    if k == 0:
        w = 0.5 * np.sqrt(1 + t)
        q = np.array([w, (rot[2, 1] - rot[1, 2]) / (4 * w), (rot[0, 2] - rot[2, 0]) / (4 * w), (rot[1, 0] - rot[0, 1]) / (4 * w)])
    elif k == 1:
        x = 0.5 * np.sqrt(1 + 2 * rot[0, 0] - t)
        q = np.array([(rot[2, 1] - rot[1, 2]) / (4 * x), x, (rot[0, 1] + rot[1, 0]) / (4 * x), (rot[0, 2] + rot[2, 0]) / (4 * x)])
    elif k == 2:
        y = 0.5 * np.sqrt(1 + 2 * rot[1, 1] - t)
        q = np.array([(rot[0, 2] - rot[2, 0]) / (4 * y), (rot[0, 1] + rot[1, 0]) / (4 * y), y, (rot[1, 2] + rot[2, 1]) / (4 * y)])
    else:
        z = 0.5 * np.sqrt(1 + 2 * rot[2, 2] - t)
        q = np.array([(rot[1, 0] - rot[0, 1]) / (4 * z), (rot[0, 2] + rot[2, 0]) / (4 * z), (rot[1, 2] + rot[2, 1]) / (4 * z), z])
    return q if q[0] >= 0 else -q


def random_rotations(rng: np.random.Generator, n: int) -> np.ndarray:
    q = rng.normal(size=(n, 4))
    return quaternion_to_matrix(q / np.linalg.norm(q, axis=1, keepdims=True))


def same_rotation(q1: np.ndarray, q2: np.ndarray, atol: float = 1e-9) -> bool:
    # q and -q are the same rotation; at w == 0 the w >= 0 convention cannot pick one.
    return np.allclose(q1, q2, atol=atol) or np.allclose(q1, -q2, atol=atol)


def test_plane_normalises_and_validates():
    plane = CuttingPlane([0.1, 0.2, 0.9], [0, 0, 2])
    np.testing.assert_allclose(plane.nz, [0, 0, 1])
    assert plane == CuttingPlane.from_array(plane.as_array())
    with pytest.raises(ValueError, match="nz must have norm"):
        CuttingPlane([0, 0, 0], [0, 0, 1e-9])
    with pytest.raises(ValueError, match="p0 must be finite"):
        CuttingPlane([np.nan, 0, 0], [0, 0, 1])
    with pytest.raises(ValueError, match="nz must be finite"):
        CuttingPlane([0, 0, 0], [np.inf, 0, 1])
    with pytest.raises(ValueError, match="3 numbers"):
        CuttingPlane([0, 0], [0, 0, 1])
    with pytest.raises(ValueError, match="3 numbers"):
        CuttingPlane("abc", [0, 0, 1])


def test_signed_distance():
    plane = CuttingPlane([0, 0, 1], [0, 0, 1])
    np.testing.assert_allclose(plane.signed_distance(np.array([[0, 0, 1.5], [3, 4, 0.5]])), [0.5, -0.5])


def test_tool_rotation_follows_section_2_7():
    rng = np.random.default_rng(0)
    nz = rng.normal(size=(200, 3))
    nz /= np.linalg.norm(nz, axis=1, keepdims=True)
    rob = np.array(DEFAULT_ROB)
    rot = tool_rotation(nz, rob)
    for r, n in zip(rot, nz):
        np.testing.assert_allclose(r.T @ r, np.eye(3), atol=1e-12)
        assert np.linalg.det(r) == pytest.approx(1.0)
        np.testing.assert_allclose(r[:, 2], n, atol=1e-12)
        nx = np.cross(n, rob)
        np.testing.assert_allclose(r[:, 0], nx / np.linalg.norm(nx), atol=1e-12)
        np.testing.assert_allclose(r[:, 1], np.cross(n, r[:, 0]), atol=1e-12)


def test_tool_rotation_refuses_parallel_rob():
    with pytest.raises(ValueError, match="parallel"):
        tool_rotation([0, 1e-7, -1], (0, 0, 1))
    with pytest.raises(ValueError, match="parallel"):
        tool_pose([0, 0, 0], [0, -1, 0])  # default rob is (0, -1, 0)
    with pytest.raises(ValueError, match="rob"):
        tool_rotation([0, 0, 1], (0, 0, 0))


def test_parallel_rob_policy_refuses_poses_and_draws_with_a_fallback_roll():
    """The one policy (geometry's docstring): a pose where rob is parallel to nz raises
    RollUndefinedError, an AnnotatorError (the CLI prints one line, no traceback) and a
    ValueError; roll_defined says which rows have a pose; drawing_rotation keeps nz and takes
    the roll from camera x (else y) only where rob cannot give it."""
    nz = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1e-7, 1.0], [1.0, 0.0, 0.0]])
    with pytest.raises(RollUndefinedError, match=r"rob \[0\.0, -1\.0, 0\.0\] is \(nearly\) parallel") as info:
        tool_pose(np.zeros((4, 3)), nz)
    assert isinstance(info.value, AnnotatorError) and isinstance(info.value, ValueError)
    with pytest.raises(RollUndefinedError):
        CuttingPlane([0, 0, 0], [0, 1, 0]).pose()
    np.testing.assert_array_equal(roll_defined(nz), [False, True, True, True])
    np.testing.assert_array_equal(roll_defined(nz, (0, 0, 1)), [True, False, False, True])
    assert roll_defined([0, 0, 1]) is True and roll_defined([0, 0, 1], (0, 0, -3)) is False

    drawn = drawing_rotation(nz, (0, 0, 1))
    for r, n in zip(drawn, nz):
        np.testing.assert_allclose(r.T @ r, np.eye(3), atol=1e-12)
        assert np.linalg.det(r) == pytest.approx(1.0)
        np.testing.assert_allclose(r[:, 2], n / np.linalg.norm(n), atol=1e-12)
    np.testing.assert_allclose(drawn[0], tool_rotation(nz[0], (0, 0, 1)), atol=0)  # rob gives the roll
    np.testing.assert_allclose(drawn[1], tool_rotation(nz[1], (1, 0, 0)), atol=0)  # fallback: camera x
    np.testing.assert_allclose(drawing_rotation([1, 0, 0], (1, 0, 0)), tool_rotation([1, 0, 0], (0, 1, 0)), atol=0)
    np.testing.assert_allclose(drawing_rotation(nz[3]), tool_rotation(nz[3]), atol=0)


def test_export_labels_writes_pose_error_for_a_parallel_rob(tmp_path, capsys):
    """export-labels follows the policy: the row whose nz is parallel to --rob keeps its plane
    and gets a null pose with the reason; the other rows get their poses; exit status 0."""
    import json

    from annotator.cli import main
    from annotator.store import LabelStore

    store = tmp_path / "S.h5"
    with LabelStore(store) as s:
        s.add_cloudless_frame("f1")
        s.add_roi("f1", "up")
        s.add_roi("f1", "side")
    for roi, nz in (("up", ("0", "0", "1")), ("side", ("1", "0", "0"))):
        assert main(["label", str(store), "--frame", "f1", "--roi", roi, "--p0", "0", "0", "1", "--nz", *nz,
                     "--annotator", "a"]) == 0
    capsys.readouterr()
    assert main(["export-labels", str(store), "--format", "json", "--rob", "0", "0", "1"]) == 0
    rows = {r["roi_id"]: r for r in json.loads(capsys.readouterr().out)}
    assert rows["up"]["position"] is None and rows["up"]["quaternion_wxyz"] is None
    assert "parallel" in rows["up"]["pose_error"] and rows["up"]["nz"] == [0, 0, 1]
    _, quat = tool_pose((0, 0, 1), (1, 0, 0), (0, 0, 1))
    assert rows["side"]["quaternion_wxyz"] == quat.tolist() and "pose_error" not in rows["side"]


def test_tool_rotation_per_row_rob_is_normalised_per_row():
    """(N,3) rob: each row is its own cell vector; the parallel test (sin < 1e-4) is per row,
    not scaled by the norm of the whole (N,3) array."""
    n = 100
    nz = np.tile([0.0, 0.0, 1.0], (n, 1))
    rob = np.tile([0.0, -1.0, 0.0], (n, 1))
    rob[0] = [0.0, -np.sin(5e-4), np.cos(5e-4)]  # 5e-4 rad off nz: allowed
    rot = tool_rotation(nz, rob)
    np.testing.assert_allclose(rot[0], tool_rotation(nz[0], rob[0]), atol=1e-12)
    np.testing.assert_allclose(rot[1:], np.broadcast_to(tool_rotation(nz[0], rob[1]), (n - 1, 3, 3)), atol=1e-12)
    rob[1] = [0.0, 1e-6, 1.0]
    with pytest.raises(ValueError, match=r"parallel to nz"):
        tool_rotation(nz, rob)


def test_quaternion_matches_shepperd_on_random_rotations():
    rng = np.random.default_rng(1)
    rots = random_rotations(rng, 2000)
    ours = matrix_to_quaternion(rots)
    for r, q in zip(rots, ours):
        assert same_rotation(q, shepperd(r))
        np.testing.assert_allclose(quaternion_to_matrix(q), r, atol=1e-12)
    assert np.all(ours[:, 0] >= 0)


@pytest.mark.parametrize("eps", [0.0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-3])
def test_quaternion_near_180_degrees(eps):
    """Rotations by pi - eps about random axes: the skew terms vanish, signs must still be right."""
    rng = np.random.default_rng(2)
    for _ in range(200):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        angle = np.pi - eps
        q_true = np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis])
        rot = quaternion_to_matrix(q_true)
        q = matrix_to_quaternion(rot)
        assert same_rotation(q, q_true, atol=1e-7)
        assert same_rotation(q, shepperd(rot), atol=1e-7)
        np.testing.assert_allclose(quaternion_to_matrix(q), rot, atol=1e-12)


def test_quaternion_special_rotations():
    assert same_rotation(matrix_to_quaternion(np.eye(3)), np.array([1.0, 0, 0, 0]))
    for axis in np.eye(3):
        q_true = np.concatenate([[0.0], axis])  # exactly 180 degrees about a principal axis
        assert same_rotation(matrix_to_quaternion(quaternion_to_matrix(q_true)), q_true)


def test_tool_pose_round_trip():
    pos, quat = tool_pose([0.1, 0.2, 0.8], [1, 0, 0])
    np.testing.assert_allclose(pos, [0.1, 0.2, 0.8])
    rot = quaternion_to_matrix(quat)
    np.testing.assert_allclose(rot[:, 2], [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(rot[:, 0], [0, 0, -1], atol=1e-12)  # (1,0,0) x (0,-1,0)


def test_error_metrics_hand_computed():
    pos = position_errors_m([[0, 0, 0], [1, 1, 1]], [[0.003, 0.004, 0], [1, 1, 1]])
    np.testing.assert_allclose(pos, [0.005, 0.0])
    ang = angle_errors_deg([[0, 0, 1], [0, 0, 1], [1, 0, 0]], [[0, 1, 1], [0, 0, -3], [1, 1e-8, 0]])
    np.testing.assert_allclose(ang, [45.0, 180.0, np.degrees(1e-8)], rtol=1e-6)
    s = summarize_errors([0.005, 0.015], [3.0, 5.0])
    assert (s.n, s.position_mae_m, s.position_std_m, s.angle_mae_deg, s.angle_std_deg) == (2, 0.01, 0.005, 4.0, 1.0)
    assert str(s) == "0.010 (0.005) m, 4.000 (1.000)°"
    assert summarize_errors([], []).n == 0
    with pytest.raises(ValueError):
        position_errors_m(np.zeros((2, 3)), np.zeros((3, 3)))


# Paper tables from the paper's own released arrays (../shared/data/paper_predictions).
# Head task = Table 5 exactly. Ear ("lay") test split: the arrays give 4.470 (2.702) deg where
# Table 2 prints 4.481 (2.692); the released arrays are a slightly different run than the
# printed table, so we assert what the data gives (its train/val rows differ more).
PAPER_ROWS = [
    ("head", "train", "0.003 (0.002)", "0.362 (0.229)"),
    ("head", "val", "0.013 (0.007)", "4.566 (2.460)"),
    ("head", "test", "0.012 (0.006)", "3.241 (1.775)"),
    ("lay", "test", "0.008 (0.004)", "4.470 (2.702)"),
    ("lay", "train", "0.006 (0.003)", "3.279 (1.816)"),
    ("lay", "val", "0.012 (0.008)", "6.418 (4.888)"),
]


@pytest.mark.parametrize("task,split,pos_text,ang_text", PAPER_ROWS)
def test_reproduces_paper_tables(shared_data, task, split, pos_text, ang_text):
    root = shared_data / "paper_predictions"
    demo = np.load(root / f"{task}_{split}_demonstrated.npy")
    pred = np.load(root / f"{task}_{split}_predicted.npy")
    summary = summarize_errors(*compare_planes(demo, pred))
    assert summary.position_text() == pos_text
    assert summary.angle_text() == ang_text
