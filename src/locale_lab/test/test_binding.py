"""The Python binding gives the C++ core's numbers: checked against OpenCV on the same arrays."""

import os
import unittest

import cv2
import numpy as np

import locale_lab_py as lf

FIXTURES = os.path.join(os.path.dirname(__file__), "..", "..", "locale_core", "test", "data")


def random_map(seed):
    rng = np.random.default_rng(seed)
    grid = np.zeros((100, 100), dtype=np.uint8)
    grid[20:60, 30:75] = rng.integers(0, 16, size=(40, 45), dtype=np.uint8)
    return grid


class Binding(unittest.TestCase):
    def test_hu_invariants_match_opencv(self):
        for seed in range(5):
            grid = random_map(seed)
            ours = lf.hu_invariants(grid, centroid="weighted")
            theirs = cv2.HuMoments(cv2.moments(grid, False)).ravel()
            np.testing.assert_allclose(ours, theirs, rtol=1e-9)

    def test_moments_and_the_sensed_centroid(self):
        grid = np.zeros((100, 100), dtype=np.uint8)
        grid[10, 10], grid[10, 12] = 15, 1
        m = lf.moments(grid)
        self.assertEqual(m["centroid_x"], 11.0)
        self.assertEqual(m["mu00"], 16.0)
        self.assertEqual(lf.moments(grid, centroid="weighted")["centroid_x"], 10.0 + 2.0 / 16.0)

    def test_feature_vector_names_values_and_empty_maps(self):
        names, values, empty = lf.features({"sonar": random_map(1)})
        self.assertEqual(len(names), 24)
        self.assertEqual(names[:2], ["mu00_S", "phi1_S"])
        self.assertEqual(empty, ["vision", "infrared"])
        self.assertEqual(values[8:], [0.0] * 16)
        self.assertFalse(any(np.isnan(values)))

    def test_saved_maps_load_through_the_core(self):
        maps = lf.load_locale_maps(FIXTURES, "fixture_room")
        self.assertEqual(sorted(maps), ["bumper", "infrared", "sonar"])
        self.assertEqual(maps["sonar"].shape, (100, 100))
        self.assertEqual(int(maps["sonar"][50, 55]), 3)
        confined = lf.load_locale_maps(FIXTURES, "fixture_room", confine_to_room=True)
        self.assertEqual(sorted(confined), sorted(maps))
        for sensor, grid in confined.items():  # cells kept as they were, or cut to never sensed
            self.assertTrue(np.all((grid == maps[sensor]) | (grid == 0)), sensor)

    def test_bad_input_is_refused_with_a_reason(self):
        with self.assertRaises(ValueError):
            lf.hu_invariants(np.zeros((4, 4, 3), dtype=np.uint8))
        with self.assertRaises(ValueError):
            lf.hu_invariants(np.full((5, 5), 16, dtype=np.uint8))
        with self.assertRaises(RuntimeError):
            lf.load_locale_maps(FIXTURES, "no_such_map")


if __name__ == "__main__":
    unittest.main()
