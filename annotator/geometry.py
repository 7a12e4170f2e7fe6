"""Cutting planes, tool poses and the error metrics used everywhere.

Conventions: positions in metres, angles in degrees at the API surface, all vectors in the
camera frame of the cloud they belong to. A cutting plane is the paper's 5-DoF label {P0, nz}:
P0 a point on the plane (the cut point between the scissor blades), nz the unit normal, which
is the tool's z-axis. Roll about nz is not part of the label; the tool pose gets it from a fixed
robot-cell vector ``rob`` (paper section 2.7).

Policy where ``rob`` is parallel to nz
--------------------------------------
The tool's x-axis is ``nz x rob``; where ``|nz x rob| < 1e-4`` (nz within 0.006 degrees of
+-rob) the roll about nz, hence the 6-DoF pose, is undefined. The 5-DoF label itself is fine:
it never depends on ``rob``, so it is stored, exported, compared and trained on as usual. Only
a pose is refused, and geometry never invents a roll for one:

- :func:`tool_rotation`, :func:`tool_pose` and :meth:`CuttingPlane.pose` raise
  :class:`RollUndefinedError` (an :class:`~annotator.errors.AnnotatorError`, so the CLI prints
  one line naming rob and nz; also a ``ValueError``).
- Whoever writes many poses (``export-labels``, ``predict --poses``) catches it per row and
  writes that row with a null pose and the message as ``pose_error``; the other rows are not
  affected. :func:`roll_defined` tells beforehand which rows have a pose.
- Drawing, where the roll only turns the tool's picture about nz, uses
  :func:`drawing_rotation`: the roll from ``rob`` where defined, else from the camera x-axis
  (else y). Never use it for a pose the robot executes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from annotator.errors import AnnotatorError

__all__ = [
    "DEFAULT_ROB",
    "CuttingPlane",
    "ErrorSummary",
    "GeometryError",
    "RollUndefinedError",
    "angle_errors_deg",
    "as_vec3",
    "compare_planes",
    "drawing_rotation",
    "matrix_to_quaternion",
    "position_errors_m",
    "quaternion_to_matrix",
    "roll_defined",
    "summarize_errors",
    "tool_pose",
    "tool_rotation",
]


class GeometryError(AnnotatorError, ValueError):
    """A vector, plane or rotation input is malformed (the message names which and why)."""


class RollUndefinedError(GeometryError):
    """``rob`` is (nearly) parallel to nz: the tool roll, hence the 6-DoF pose, is undefined."""

#: Default robot-cell vector: camera-frame "up" for a level Kinect (image y points down).
#: Any fixed vector that is never parallel to a cutting normal works; configure it per cell.
DEFAULT_ROB: tuple[float, float, float] = (0.0, -1.0, 0.0)

_MIN_NORM = 1e-6
_MIN_SIN_ROB = 1e-4  # |nz x rob| below this: rob is (nearly) parallel to nz (< 0.006 deg)


def as_vec3(value: object, name: str) -> np.ndarray:
    """(3,) float64 from 3 finite numbers; :class:`GeometryError` naming ``name`` otherwise."""
    try:
        arr = np.asarray(value, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError) as exc:
        raise GeometryError(f"{name} must be 3 numbers, got {value!r}") from exc
    if arr.shape != (3,):
        raise GeometryError(f"{name} must be 3 numbers, got {arr.size}")
    if not np.all(np.isfinite(arr)):
        raise GeometryError(f"{name} must be finite, got {arr.tolist()}")
    return arr


@dataclass(frozen=True)
class CuttingPlane:
    """The 5-DoF cutting label: ``p0`` (3,) metres, ``nz`` (3,) unit normal (normalised here)."""

    p0: np.ndarray
    nz: np.ndarray

    def __init__(self, p0: object, nz: object) -> None:
        p = as_vec3(p0, "p0")
        n = as_vec3(nz, "nz")
        norm = float(np.linalg.norm(n))
        if norm <= _MIN_NORM:
            raise GeometryError(f"nz must have norm > {_MIN_NORM:g}, got {norm:g}")
        p.setflags(write=False)
        n = n / norm
        n.setflags(write=False)
        object.__setattr__(self, "p0", p)
        object.__setattr__(self, "nz", n)

    @classmethod
    def from_array(cls, row: object) -> "CuttingPlane":
        """From one ``[P0x, P0y, P0z, nzx, nzy, nzz]`` row (the paper's label layout)."""
        arr = np.asarray(row, dtype=np.float64).reshape(-1)
        if arr.shape != (6,):
            raise GeometryError(f"a plane row must have 6 numbers [P0, nz], got {arr.size}")
        return cls(arr[:3], arr[3:])

    def as_array(self) -> np.ndarray:
        """(6,) float64 ``[P0, nz]``."""
        return np.concatenate([self.p0, self.nz])

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        """Signed distance (m) of (N,3) points to the plane, positive on the nz side."""
        return (np.asarray(points, dtype=np.float64) - self.p0) @ self.nz

    def pose(self, rob: object = DEFAULT_ROB) -> tuple[np.ndarray, np.ndarray]:
        """6-DoF tool pose: (position (3,), quaternion (4,) as w, x, y, z). See :func:`tool_pose`."""
        return tool_pose(self.p0, self.nz, rob)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, CuttingPlane):
            return NotImplemented
        return bool(np.array_equal(self.p0, other.p0) and np.array_equal(self.nz, other.nz))

    def __hash__(self) -> int:
        return hash((self.p0.tobytes(), self.nz.tobytes()))

    def __repr__(self) -> str:
        p, n = self.p0, self.nz
        return f"CuttingPlane(p0=[{p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f}], nz=[{n[0]:.4f}, {n[1]:.4f}, {n[2]:.4f}])"


def _unit_rows(nz: object) -> np.ndarray:
    n = np.atleast_2d(np.asarray(nz, dtype=np.float64))
    norms = np.linalg.norm(n, axis=1, keepdims=True)
    if n.shape[-1] != 3 or np.any(~np.isfinite(n)) or np.any(norms <= _MIN_NORM):
        raise GeometryError("nz must be finite 3-vectors with norm > 1e-6")
    return n / norms


def _rob_rows(rob: object, shape: tuple[int, ...]) -> np.ndarray:
    r = np.broadcast_to(np.asarray(rob, dtype=np.float64), shape)
    rn = np.linalg.norm(r, axis=1, keepdims=True)  # per row: an (N,3) rob is N cell vectors
    bad = np.flatnonzero(~np.isfinite(r).all(axis=1) | (rn[:, 0] <= _MIN_NORM))
    if bad.size:
        raise GeometryError(f"rob must be a finite non-zero vector, got {r[bad[0]].tolist()}")
    return r / rn


def roll_defined(nz: object, rob: object = DEFAULT_ROB) -> np.ndarray:
    """(N,) bool (or a bool for one (3,) nz): where ``rob`` fixes the tool roll about ``nz``,
    i.e. where :func:`tool_rotation` gives a pose (see the policy in the module docstring)."""
    n = _unit_rows(nz)
    ok = np.linalg.norm(np.cross(n, _rob_rows(rob, n.shape)), axis=1) >= _MIN_SIN_ROB
    return bool(ok[0]) if np.ndim(nz) == 1 else ok


def tool_rotation(nz: object, rob: object = DEFAULT_ROB) -> np.ndarray:
    """Tool rotation R = [nx ny nz] (columns), paper section 2.7.

    ``nx = normalize(nz x rob)``, ``ny = nz x nx``. ``nz`` and ``rob`` are (3,) or (N,3);
    returns (3,3) or (N,3,3). Raises :class:`RollUndefinedError` where ``rob`` is (nearly)
    parallel to ``nz``, since the roll is then undefined (module docstring: the policy).
    """
    single = np.ndim(nz) == 1
    n = _unit_rows(nz)
    r = _rob_rows(rob, n.shape)
    x = np.cross(n, r)
    xn = np.linalg.norm(x, axis=1, keepdims=True)
    bad = np.flatnonzero(xn[:, 0] < _MIN_SIN_ROB)
    if bad.size:
        raw = np.broadcast_to(np.asarray(rob, dtype=np.float64), n.shape)
        raise RollUndefinedError(
            f"rob {raw[bad[0]].tolist()} is (nearly) parallel to nz {n[bad[0]].tolist()}: the tool roll is "
            "undefined; choose a robot-cell vector that is never parallel to a cutting normal"
        )
    x = x / xn
    y = np.cross(n, x)
    rot = np.stack([x, y, n], axis=2)
    return rot[0] if single else rot


def drawing_rotation(nz: object, rob: object = DEFAULT_ROB) -> np.ndarray:
    """A rotation whose z column is ``nz``, for drawing only: :func:`tool_rotation` where
    ``rob`` fixes the roll, else the roll from the camera x-axis (else y). (3,) or (N,3) nz.

    The picture of the tool then turns about nz by an arbitrary angle, which no label or
    comparison depends on; a pose for the robot must come from :func:`tool_rotation`.
    """
    single = np.ndim(nz) == 1
    n = _unit_rows(nz)
    r = np.array(_rob_rows(rob, n.shape))
    for fallback in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)):
        bad = np.linalg.norm(np.cross(n, r), axis=1) < _MIN_SIN_ROB
        r[bad] = fallback
    rot = tool_rotation(n, r)
    return rot[0] if single else rot


def matrix_to_quaternion(rot: np.ndarray) -> np.ndarray:
    """Rotation matrix (3,3) or (N,3,3) -> unit quaternion (4,) or (N,4) as (w, x, y, z), w >= 0.

    Magnitudes by the method of Sarabandi & Thomas, "A survey on the computation of quaternions
    from rotation matrices", J. Mechanisms Robotics 11(2), 2019 (their eq. 26-29 with eta = 0):
    each component from the diagonal when that is well conditioned, otherwise from the
    off-diagonal sums, so none loses precision near 180 degrees. Signs: the paper takes them
    from the skew terms r32-r23, r13-r31, r21-r12, which vanish at 180 degrees; we take the
    largest component as positive and sign the others by the products 4*qi*qj, which are all
    well conditioned, then flip to w >= 0. The rotation is the same; only the sign choice is
    made robust.
    """
    m = np.asarray(rot, dtype=np.float64)
    single = m.ndim == 2
    m = m.reshape(-1, 3, 3)
    r11, r12, r13 = m[:, 0, 0], m[:, 0, 1], m[:, 0, 2]
    r21, r22, r23 = m[:, 1, 0], m[:, 1, 1], m[:, 1, 2]
    r31, r32, r33 = m[:, 2, 0], m[:, 2, 1], m[:, 2, 2]

    def component(diag: np.ndarray, num: np.ndarray, den: np.ndarray) -> np.ndarray:
        with np.errstate(invalid="ignore", divide="ignore"):
            alt = 0.5 * np.sqrt(np.maximum(num, 0.0) / np.maximum(den, 1e-300))
        return np.where(diag > 0.0, 0.5 * np.sqrt(np.maximum(1.0 + diag, 0.0)), alt)

    w = component(r11 + r22 + r33, (r32 - r23) ** 2 + (r13 - r31) ** 2 + (r21 - r12) ** 2, 3.0 - r11 - r22 - r33)
    x = component(r11 - r22 - r33, (r32 - r23) ** 2 + (r12 + r21) ** 2 + (r31 + r13) ** 2, 3.0 - r11 + r22 + r33)
    y = component(-r11 + r22 - r33, (r13 - r31) ** 2 + (r12 + r21) ** 2 + (r23 + r32) ** 2, 3.0 + r11 - r22 + r33)
    z = component(-r11 - r22 + r33, (r21 - r12) ** 2 + (r31 + r13) ** 2 + (r32 + r23) ** 2, 3.0 + r11 + r22 - r33)
    mag = np.stack([w, x, y, z], axis=1)

    # prod[:, i, j] = 4 * q_i * q_j for i != j (exact identities of a rotation matrix).
    prod = np.zeros((m.shape[0], 4, 4))
    prod[:, 0, 1] = prod[:, 1, 0] = r32 - r23
    prod[:, 0, 2] = prod[:, 2, 0] = r13 - r31
    prod[:, 0, 3] = prod[:, 3, 0] = r21 - r12
    prod[:, 1, 2] = prod[:, 2, 1] = r12 + r21
    prod[:, 1, 3] = prod[:, 3, 1] = r13 + r31
    prod[:, 2, 3] = prod[:, 3, 2] = r23 + r32
    k = np.argmax(mag, axis=1)
    signs = np.where(prod[np.arange(m.shape[0]), k] < 0.0, -1.0, 1.0)
    signs[np.arange(m.shape[0]), k] = 1.0
    q = signs * mag
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    q = np.where(q[:, :1] < 0.0, -q, q)
    return q[0] if single else q


def quaternion_to_matrix(quat: np.ndarray) -> np.ndarray:
    """Unit quaternion (4,) or (N,4) as (w, x, y, z) -> rotation matrix (3,3) or (N,3,3)."""
    q = np.asarray(quat, dtype=np.float64)
    single = q.ndim == 1
    q = np.atleast_2d(q)
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    rot = np.stack(
        [
            1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
        ],
        axis=1,
    ).reshape(-1, 3, 3)
    return rot[0] if single else rot


def tool_pose(p0: object, nz: object, rob: object = DEFAULT_ROB) -> tuple[np.ndarray, np.ndarray]:
    """5-DoF plane -> 6-DoF tool pose: position (3,) m and quaternion (4,) (w, x, y, z).

    Also vectorised: (N,3) inputs give (N,3) positions and (N,4) quaternions.
    """
    pos = np.asarray(p0, dtype=np.float64)
    return pos.copy(), matrix_to_quaternion(tool_rotation(nz, rob))


def position_errors_m(p0_a: np.ndarray, p0_b: np.ndarray) -> np.ndarray:
    """Euclidean distance (m) between paired P0s, (N,3) x (N,3) -> (N,)."""
    a = np.asarray(p0_a, dtype=np.float64).reshape(-1, 3)
    b = np.asarray(p0_b, dtype=np.float64).reshape(-1, 3)
    if a.shape != b.shape:
        raise GeometryError(f"cannot pair {len(a)} positions with {len(b)}")
    return np.linalg.norm(a - b, axis=1)


def angle_errors_deg(nz_a: np.ndarray, nz_b: np.ndarray) -> np.ndarray:
    """Angle (degrees, 0..180) between paired normals, (N,3) x (N,3) -> (N,).

    The normals need not be unit length. Computed with atan2(|a x b|, a . b), which stays
    accurate for small angles where arccos of the dot product does not.
    """
    a = np.asarray(nz_a, dtype=np.float64).reshape(-1, 3)
    b = np.asarray(nz_b, dtype=np.float64).reshape(-1, 3)
    if a.shape != b.shape:
        raise GeometryError(f"cannot pair {len(a)} normals with {len(b)}")
    cross = np.linalg.norm(np.cross(a, b), axis=1)
    dot = np.einsum("ij,ij->i", a, b)
    return np.degrees(np.arctan2(cross, dot))


@dataclass(frozen=True)
class ErrorSummary:
    """Mean and (population) standard deviation of paired errors, as the paper's tables print them."""

    n: int
    position_mae_m: float
    position_std_m: float
    angle_mae_deg: float
    angle_std_deg: float

    def as_dict(self) -> dict[str, float | int]:
        return {
            "n": self.n,
            "position_mae_m": self.position_mae_m,
            "position_std_m": self.position_std_m,
            "angle_mae_deg": self.angle_mae_deg,
            "angle_std_deg": self.angle_std_deg,
        }

    def position_text(self, digits: int = 3) -> str:
        """e.g. ``0.008 (0.004)`` (metres, ``digits`` decimals)."""
        return f"{self.position_mae_m:.{digits}f} ({self.position_std_m:.{digits}f})"

    def angle_text(self, digits: int = 3) -> str:
        """e.g. ``4.470 (2.702)`` (degrees, ``digits`` decimals)."""
        return f"{self.angle_mae_deg:.{digits}f} ({self.angle_std_deg:.{digits}f})"

    def __str__(self) -> str:
        return f"{self.position_text()} m, {self.angle_text()}°"


def summarize_errors(position_m: np.ndarray, angle_deg: np.ndarray) -> ErrorSummary:
    """Summarise per-sample errors (m, degrees). Empty input gives n = 0 and NaN statistics."""
    pos = np.asarray(position_m, dtype=np.float64).reshape(-1)
    ang = np.asarray(angle_deg, dtype=np.float64).reshape(-1)
    if pos.shape != ang.shape:
        raise GeometryError(f"{pos.size} position errors but {ang.size} angle errors")
    if pos.size == 0:
        nan = math.nan
        return ErrorSummary(0, nan, nan, nan, nan)
    return ErrorSummary(int(pos.size), float(pos.mean()), float(pos.std()), float(ang.mean()), float(ang.std()))


def position_components_m(p0: np.ndarray, ref_p0: np.ndarray, ref_nz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The P0 error split against a reference plane, (N,3) x3 -> (along nz m (N,), in the plane m (N,)).

    Along nz: |(p0 - ref_p0) . n| with n the unit ``ref_nz`` (how far the tool cuts off the
    labelled plane); in the plane: the rest, so that along^2 + in_plane^2 = position error^2."""
    d = np.asarray(p0, dtype=np.float64).reshape(-1, 3) - np.asarray(ref_p0, dtype=np.float64).reshape(-1, 3)
    n = np.asarray(ref_nz, dtype=np.float64).reshape(-1, 3)
    n = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    along = np.abs(np.einsum("ij,ij->i", d, n))
    return along, np.sqrt(np.maximum((d * d).sum(1) - along * along, 0.0))


def compare_planes(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-row errors between (N,6) ``[P0, nz]`` arrays: (position m (N,), angle deg (N,))."""
    a = np.asarray(a, dtype=np.float64).reshape(-1, 6)
    b = np.asarray(b, dtype=np.float64).reshape(-1, 6)
    return position_errors_m(a[:, :3], b[:, :3]), angle_errors_deg(a[:, 3:], b[:, 3:])

