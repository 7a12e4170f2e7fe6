"""Generated ear crops look like the real Kinect V2 ear crops (shared/data/real_ears) in the three
figures the issue names: extent, point spacing and point count of a sphere crop r = 0.15 m around
the reference P0, each within a factor of 2; and P0 sits off the visible surface as in the real
labels."""

from __future__ import annotations

import numpy as np

from annotator.synth import generate_scene
from annotator.synth.dataset import scene_seed
from annotator.model.crop import sphere_points
from annotator.synth.realism import crop_stats, nearest_neighbour_distances, read_real_crops, summarize_crops


def test_nearest_neighbour_distances_on_a_grid():
    g = np.stack(np.meshgrid(np.arange(10), np.arange(7), indexing="ij"), -1).reshape(-1, 2) * 0.004
    pts = np.c_[g, np.zeros(len(g))]
    assert np.allclose(nearest_neighbour_distances(pts, chunk=16), 0.004)


def test_generated_crops_match_the_real_crops_within_a_factor_of_two(shared_data):
    real = summarize_crops([crop_stats(c, p0) for _, c, p0, _ in read_real_crops(shared_data / "real_ears")])
    gen_stats = []
    for i in range(8):
        for view in generate_scene(scene_seed(7, i)):
            for ear in view.ears:
                gen_stats.append(crop_stats(sphere_points(view.frame.points, ear.reference.p0, 0.15), ear.reference.p0))
    gen = summarize_crops(gen_stats)
    assert real["n_crops"] == 70 and gen["n_crops"] >= 16

    def within2(a: float, b: float) -> bool:
        return 0.5 <= a / b <= 2.0

    for axis in range(3):
        assert within2(gen["extent_mean_m"][axis], real["extent_mean_m"][axis]), (gen, real)
    assert within2(gen["spacing_median_m"], real["spacing_median_m"]), (gen, real)
    assert within2(gen["count_median"], real["count_median"]), (gen, real)
    assert within2(gen["p0_to_surface_median_m"], real["p0_to_surface_median_m"]), (gen, real)
    # and the real figures are what the reference data's README says they are
    assert 0.004 < real["spacing_median_m"] < 0.005
    assert 1084 <= real["count_min_max"][0] and real["count_min_max"][1] <= 1937
