"""Simulated annotators: demonstrations = reference plane + calibrated random error.

Each simulated annotator perturbs P0 by an isotropic 3D Gaussian and tilts nz by a random
rotation whose tangent-plane components are Gaussian. The spreads are given as the *mean*
errors against the reference, so that they add up the way inter-rater figures do:

- position: with per-axis std ``s``, the error |e| is Maxwell distributed with mean
  ``2 s sqrt(2/pi)``; we set ``s = position_sigma_m / (2 sqrt(2/pi))``, so an annotator's mean
  position error against the reference is ``position_sigma_m``. The difference of two
  independent annotators is Gaussian with std ``s sqrt(2)``, so their mean pairwise
  disagreement is ``sqrt(2) * position_sigma_m``.
- angle: the tilt's two tangent components have std ``t``, the tilt angle is Rayleigh with
  mean ``t sqrt(pi/2)``; we set ``t = angle_sigma_deg / sqrt(pi/2)``, and two annotators
  disagree by ``sqrt(2) * angle_sigma_deg`` on average (small-angle approximation, good to a
  few percent at these spreads).

The defaults, ``0.009 / sqrt(2)`` m and ``5.4 / sqrt(2)`` degrees, therefore give two simulated
annotators (or two blind rounds of one) a pairwise disagreement of about the paper's human
inter-rater error, 0.009 m / 5.4 degrees (Philipsen & Moeslund 2020, section 3.2).
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass

import numpy as np

from annotator.geometry import CuttingPlane

__all__ = ["SimAnnotator", "DEFAULT_POSITION_SIGMA_M", "DEFAULT_ANGLE_SIGMA_DEG"]

#: Paper's human inter-rater error (m, degrees) split over two independent annotators.
DEFAULT_POSITION_SIGMA_M = 0.009 / math.sqrt(2.0)
DEFAULT_ANGLE_SIGMA_DEG = 5.4 / math.sqrt(2.0)


@dataclass(frozen=True)
class SimAnnotator:
    """A simulated annotator ``name`` labelling round ``round``.

    ``position_sigma_m``: mean distance (m) of its P0 from the reference P0;
    ``angle_sigma_deg``: mean angle (degrees) of its nz from the reference nz. See the module
    docstring for how these combine into pairwise disagreement.
    """

    name: str
    round: int = 1
    position_sigma_m: float = DEFAULT_POSITION_SIGMA_M
    angle_sigma_deg: float = DEFAULT_ANGLE_SIGMA_DEG

    def __post_init__(self) -> None:
        if not self.name or not self.name.strip():
            raise ValueError("a simulated annotator needs a name")
        if int(self.round) < 1:
            raise ValueError(f"round must be >= 1, got {self.round}")
        for field_name in ("position_sigma_m", "angle_sigma_deg"):
            v = float(getattr(self, field_name))
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"{field_name} must be a finite number >= 0, got {v}")

    def rng(self, seed: int) -> np.random.Generator:
        """The annotator's own random stream for dataset ``seed`` (independent per name and round)."""
        return np.random.default_rng([int(seed), zlib.crc32(self.name.encode("utf-8")), int(self.round), 0x5A17])

    def demonstrate(self, reference: CuttingPlane, rng: np.random.Generator) -> CuttingPlane:
        """One simulated demonstration of ``reference`` (same frame, metres)."""
        s = self.position_sigma_m / (2.0 * math.sqrt(2.0 / math.pi))
        p0 = reference.p0 + rng.normal(0.0, s, 3)
        t = math.radians(self.angle_sigma_deg) / math.sqrt(math.pi / 2.0)
        nz = reference.nz
        # two unit tangents of nz
        helper = np.array([1.0, 0.0, 0.0]) if abs(nz[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        e1 = np.cross(nz, helper)
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(nz, e1)
        a, b = rng.normal(0.0, t, 2)
        tilt = math.hypot(a, b)
        if tilt > 0:
            axis_dir = (a * e1 + b * e2) / tilt
            nz = math.cos(tilt) * nz + math.sin(tilt) * axis_dir
        return CuttingPlane(p0, nz)
