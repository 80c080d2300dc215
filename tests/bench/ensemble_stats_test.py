#!/usr/bin/env python3
"""bench/ensemble_stats against numbers worked by hand and the ensemble of 18 Dec 2026."""

import os
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.environ.get("SEEDTWIN_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TOOL = os.path.join(SOURCE, "bench", "ensemble_stats")
HEADER = ("arm,throw,settled,impact_x_mm,impact_y_mm,rest_dx_mm,rest_dy_mm,roll_mm,bounce_mm,"
          "active_particles_max,wall_s\n")


def run(*arguments):
    return subprocess.run([sys.executable, TOOL, *arguments], capture_output=True, text=True)


class EnsembleStats(unittest.TestCase):
    def write(self, text):
        handle = tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False)
        handle.write(text)
        handle.close()
        self.addCleanup(os.unlink, handle.name)
        return handle.name

    def test_paired_differences_match_a_hand_computation(self):
        # Reference rolls 2, 4, 6, 8 (mean 5); the arm rolls 3, 4, 8, 9: differences 1, 0, 2, 1,
        # mean 1, sample SD sqrt(2/3) = 0.816, standard error 0.408; t(3, 0.975) = 3.182, so
        # the 95 % half width is 1.299 mm = 26.0 % of the reference mean. Three of four rolled
        # further: sign test p = 2 x 5/16 = 0.625. The rest points are 1, 0, 2, 1 mm apart along
        # travel: median 1. Throws for +-5 %: (1.96 x 0.816 / 0.25)^2 = 40.97 -> 41.
        rows = [HEADER]
        for k, (ref, arm) in enumerate([(2, 3), (4, 4), (6, 8), (8, 9)]):
            rows.append(f"full,{k},1,100,0,{ref},0,{ref},0,10,1.0\n")
            rows.append(f"narrow,{k},1,100,0,{arm},0,{arm},0,5,1.0\n")
        result = run(self.write("".join(rows)))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("narrow against full, 4 paired throws (0-3)", result.stdout)
        self.assertIn("roll difference +1.00 +- 0.41 mm", result.stdout)
        self.assertIn("relative +20.0 % +- 26.0 % (95 %)", result.stdout)
        self.assertIn("rolled further in 3 of 4 (sign test p = 0.625)", result.stdout)
        self.assertIn("rest offset difference along +1.00 +- 0.41 mm", result.stdout)
        # Single throws within the limits: rest points 1, 0, 2, 1 mm apart, none but the second
        # within 0.5 mm; rolls 1/2, 0/4, 2/6, 1/8 apart, only the second within 5 %.
        self.assertIn("rest points apart, median 1.00 mm; within 0.5 mm in 1 of 4, roll within "
                      "5 % in 1 of 4", result.stdout)
        self.assertIn("+-5 %: 41", result.stdout)

    def test_the_ensemble_of_18_december_gives_the_figures_in_docs_soil(self):
        csv_path = os.path.join(SOURCE, "bench", "results", "active_region_ensemble_2026-12-18.csv")
        result = run(csv_path)
        self.assertEqual(result.returncode, 0, result.stderr)
        # docs/soil.md, "Ensemble of 16 throws": +1.98 +- 0.60 mm at 1.5 diameters (13 of 16
        # longer), +0.22 +- 0.43 mm at 2 diameters.
        self.assertIn("roll difference +1.98 +- 0.60 mm", result.stdout)
        self.assertIn("rolled further in 13 of 16", result.stdout)
        self.assertIn("roll difference +0.22 +- 0.43 mm", result.stdout)

    def test_a_throw_that_differs_between_files_stops_the_pooling(self):
        first = self.write(HEADER + "full,0,1,100,0,1,0,1,0,10,1.0\n")
        second = self.write(HEADER + "full,0,1,100,0,1,0,1.5,0,10,2.0\n")
        result = run(first, second)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("throw 0 differs", result.stderr)
        # The same throw twice, only its wall time apart, pools.
        same = self.write(HEADER + "full,0,1,100,0,1,0,1,0,10,9.0\n")
        self.assertEqual(run(first, same).returncode, 0)


if __name__ == "__main__":
    unittest.main()
