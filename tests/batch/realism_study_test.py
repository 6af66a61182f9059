"""scripts/realism_study.py on a hand-made sweep folder: conditions grouped over their seeds,
mean ± std of the rows' figures, blocking ticks as a share of ticks, collisions summed, the
least gap, and the figures written. No simulator runs."""

import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

import support

SCRIPT = os.path.join(support.ROOT, "scripts", "realism_study.py")
FOG = "lidar.weather.fog_visibility_m"
RAIN = "lidar.weather.rain_mm_per_h"
SPIN = "lidar.motion_distortion"
DESKEW = "perception.deskew"
FILTER = "perception.weather_filter.enabled"
AXES = (SPIN, DESKEW, FOG, RAIN, FILTER)


def metrics(recall, miou, phantom, collisions, gap, ticks=1200):
    row = {"recall": recall, "precision": 0.9, "miou": miou, "yaw_err_deg_mean": 0.5,
           "speed_err_mean": 0.2}
    return {"ticks": ticks, "collisions": {"ego_total": collisions},
            "safety": {"phantom_blocking_ticks": phantom, "missed_blocking_ticks": 0,
                       "min_gap_m": gap},
            "following_distance": {"mean_m": 12.0}, "ego": {"mean_speed_mps": 6.0},
            "detection": {"by_row": {"r20": row, "r15": row, "dyn_r20": dict(row, precision=None)},
                          "weather": {"points_per_frame": 100.0, "filter_precision": 0.9,
                                      "filter_recall": 0.95}}}


class RealismStudyTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = self.tmp.name
        # Clear air (two seeds), fog 100 m (two seeds), rain 25 mm/h (one seed).
        runs = [(("True", "True", "0", "0", "True"), 1, metrics(0.9, 0.8, 0, 0, 5.0)),
                (("True", "True", "0", "0", "True"), 2, metrics(1.0, 0.9, 12, 1, 3.0)),
                (("True", "True", "100", "0", "True"), 1, metrics(0.5, 0.6, 24, 0, 4.0)),
                (("True", "True", "100", "0", "True"), 2, metrics(0.7, 0.6, 0, 0, 6.0)),
                (("True", "True", "0", "25", "True"), 1, metrics(0.8, 0.7, 6, 0, 2.5))]
        with open(os.path.join(self.out, "runs.csv"), "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["id", "scenario", *AXES, "seed", "exit_status", "status"])
            for k, (values, seed, m) in enumerate(runs):
                run_id = f"run{k}"
                writer.writerow([run_id, "base.yaml", *values, seed, 0, "pass"])
                os.makedirs(os.path.join(self.out, "runs", run_id))
                with open(os.path.join(self.out, "runs", run_id, "metrics.json"), "w") as mf:
                    json.dump(m, mf)

    def tearDown(self):
        self.tmp.cleanup()

    def test_table_groups_conditions_over_seeds(self):
        figures = os.path.join(self.out, "figures")
        result = subprocess.run([sys.executable, SCRIPT, "weather", self.out, "--figures", figures],
                                capture_output=True, text=True, check=True)
        lines = result.stdout.splitlines()
        clear = [l for l in lines if l.startswith("| clear (spin, de-skew) |")]
        self.assertEqual(len(clear), 2)  # one row in each table
        # Recall 0.9 and 1.0: mean 0.950, sample std 0.071; mIoU 0.85 ± 0.071.
        self.assertIn("| clear (spin, de-skew) | 2 | 0.950 ± 0.071 | 0.900 ± 0.000 | 0.850 ± 0.071",
                      clear[0])
        # Phantom 0 and 12 of 1200 ticks: 0.50 ± 0.71 %; one collision; least gap 3.00 m.
        self.assertIn("| 0.50 ± 0.71 | 0.00 ± 0.00 | 1 | 3.00 |", clear[1])
        fog = [l for l in lines if l.startswith("| fog 100 m |")]
        self.assertIn("| fog 100 m | 2 | 0.600 ± 0.141 |", fog[0])
        rain = [l for l in lines if l.startswith("| rain 25 mm/h |")]
        self.assertIn("| rain 25 mm/h | 1 | 0.800 | 0.900 | 0.700 |", rain[0])  # one seed: no std
        png = os.path.join(figures, "weather_recall_miou.png")
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_missing_folder_is_an_error(self):
        result = subprocess.run([sys.executable, SCRIPT, "weather", os.path.join(self.out, "no")],
                                capture_output=True, text=True)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("no runs.csv", result.stderr)


if __name__ == "__main__":
    unittest.main()
