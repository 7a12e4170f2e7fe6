"""Build the hydraulic-scissors tool mesh and write ``scissors.glb`` beside this script.

Tool frame (the frame of a cutting label): origin = P0, the cut point between the blades;
+z = nz, the cutting-plane normal (the blades close in the plane z = 0, one just above it and
one just below it, and they turn about a pivot axis parallel to z); -x points back along the
tool towards the hydraulic body and handle. Units: metres. Blades ~0.12 m long.

Run: ``python annotator/assets/make_scissor_mesh.py`` (deterministic output). The GLB is package
data (pyproject ``[tool.setuptools.package-data]``), so an installed wheel carries it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

HERE = Path(__file__).resolve().parent
OUT = HERE / "scissors.glb"

BLADE_LENGTH_M = 0.12      # pivot to tip
BLADE_THICKNESS_M = 0.005  # along z, each blade
BLADE_GAP_M = 0.001        # between the blades, centred on z = 0
BLADE_OPEN_DEG = 14.0      # each blade's half-opening angle about the pivot
PIVOT_X_M = -0.075         # the pivot sits behind P0 so P0 lies between the open blades
BODY_LENGTH_M = 0.22       # hydraulic cylinder behind the pivot
BODY_RADIUS_M = 0.028
HANDLE_LENGTH_M = 0.12
HANDLE_RADIUS_M = 0.016

STEEL = (185, 190, 198, 255)
DARK = (40, 44, 52, 255)
ORANGE = (235, 120, 30, 255)


def _coloured(mesh: trimesh.Trimesh, rgba: tuple[int, int, int, int]) -> trimesh.Trimesh:
    mesh.visual = trimesh.visual.ColorVisuals(mesh, face_colors=np.tile(rgba, (len(mesh.faces), 1)))
    return mesh


def blade(sign: float) -> trimesh.Trimesh:
    """One blade as a tapered slab from the pivot along +x, opened by ``sign * BLADE_OPEN_DEG``
    about z, sitting above (sign > 0) or below (sign < 0) the cutting plane."""
    length, root_w, tip_w = BLADE_LENGTH_M, 0.024, 0.004
    outline = np.array([[0.0, -root_w / 2], [length, -tip_w / 2], [length + 0.008, 0.0], [length, tip_w / 2], [0.0, root_w / 2], [-0.018, 0.0]])
    z0 = sign * BLADE_GAP_M / 2
    z1 = z0 + sign * BLADE_THICKNESS_M
    pts = np.concatenate([np.c_[outline, np.full(len(outline), z0)], np.c_[outline, np.full(len(outline), z1)]])
    mesh = trimesh.convex.convex_hull(pts)
    a = np.radians(sign * BLADE_OPEN_DEG)
    rot = trimesh.transformations.rotation_matrix(a, [0, 0, 1])
    rot[:3, 3] = [PIVOT_X_M, 0.0, 0.0]
    mesh.apply_transform(rot)
    return _coloured(mesh, STEEL)


def along_x(mesh: trimesh.Trimesh, x_centre: float) -> trimesh.Trimesh:
    """Turn a z-aligned primitive to lie along x, centred at ``x_centre``."""
    mesh.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [0, 1, 0]))
    mesh.apply_translation([x_centre, 0.0, 0.0])
    return mesh


def build() -> trimesh.Scene:
    pivot = trimesh.creation.cylinder(radius=0.009, height=2 * BLADE_THICKNESS_M + 0.008, sections=32)
    pivot.apply_translation([PIVOT_X_M, 0.0, 0.0])
    body_x = PIVOT_X_M - 0.03 - BODY_LENGTH_M / 2
    body = along_x(trimesh.creation.cylinder(radius=BODY_RADIUS_M, height=BODY_LENGTH_M, sections=40), body_x)
    collar = along_x(trimesh.creation.cylinder(radius=BODY_RADIUS_M + 0.004, height=0.02, sections=40), PIVOT_X_M - 0.03)
    yoke = trimesh.creation.box(extents=[0.04, 0.03, 2 * BLADE_THICKNESS_M + 0.012])
    yoke.apply_translation([PIVOT_X_M - 0.012, 0.0, 0.0])
    handle_x = body_x - BODY_LENGTH_M / 2 - HANDLE_LENGTH_M / 2
    handle = along_x(trimesh.creation.cylinder(radius=HANDLE_RADIUS_M, height=HANDLE_LENGTH_M, sections=24), handle_x)
    scene = trimesh.Scene()
    parts = {
        "blade_upper": blade(+1.0),
        "blade_lower": blade(-1.0),
        "pivot": _coloured(pivot, DARK),
        "yoke": _coloured(yoke, DARK),
        "collar": _coloured(collar, DARK),
        "hydraulic_body": _coloured(body, ORANGE),
        "handle": _coloured(handle, DARK),
    }
    for name, mesh in parts.items():
        scene.add_geometry(mesh, geom_name=name, node_name=name)
    return scene


def main() -> None:
    scene = build()
    OUT.write_bytes(scene.export(file_type="glb"))
    lo, hi = scene.bounds
    print(f"wrote {OUT} ({OUT.stat().st_size} bytes), bounds {np.round(lo, 3).tolist()} .. {np.round(hi, 3).tolist()} m")


if __name__ == "__main__":
    main()
