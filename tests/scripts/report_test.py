#!/usr/bin/env python3
"""Tests for scripts/report.py on hand-written fixtures.

Run: python3 tests/scripts/report_test.py
report.py needs matplotlib; it is run with this interpreter when that can
import matplotlib, else with /usr/bin/python3 (Debian's python3-matplotlib).
"""

import json
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))
REPORT = os.path.join(ROOT, "scripts", "report.py")
FIGURES = ("following_hist.png", "timeseries.png", "speed_cases.png",
           "stage_times.png", "detection_range.png", "stage_ticks.png")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
TRACE_HEAD = ("time_s,ego_x_m,ego_y_m,ego_yaw_rad,ego_speed_mps,"
              "target_speed_mps,speed_case,lead_id,lead_speed_mps,"
              "following_distance_m,time_headway_s,ttc_s,collision\n")
DET_HEAD = ("frame,time_s,gt_id,range_m,visible,gt_points,gt_speed_mps,"
            "pred_id,iou,yaw_err_deg,speed_err_mps\n")


def has_matplotlib(python):
    try:
        return subprocess.run([python, "-c", "import matplotlib"],
                              capture_output=True).returncode == 0
    except OSError:
        return False


def pick_python():
    for python in (sys.executable, "/usr/bin/python3"):
        if has_matplotlib(python):
            return python
    return None


PYTHON = pick_python()


def metrics(scenario, seed, min_m, with_detection):
    m = {"scenario": scenario, "town": "town01", "seed": seed, "dt_s": 0.05,
         "ticks": 6, "simulated_s": 0.3, "npc_vehicles": 2,
         "state_hash": "0x0123456789abcdef",
         "collisions": {"ego_total": 0, "ego_vehicle": 0, "ego_static": 0,
                        "npc_npc": 0, "npc_static": 0},
         "traffic": {"npc_mean_speed_mps": 4.0, "max_stopped_outside_red_s": 0.0,
                     "max_stopped_any_s": 0.0, "vehicles_stopped_over_90s": 0},
         "safety": {"min_gap_m": min_m, "min_clearance_m": 2.0,
                    "phantom_blocking_ticks": 0, "missed_blocking_ticks": 1},
         "ego": {"model": "sedan", "driver": "planner", "distance_m": 1.5,
                 "mean_speed_mps": 5.0, "red_light_violations": 0,
                 "route": {"kind": "random goals", "driven_m": 1.5,
                           "goals_reached": 0, "completion_pct": None},
                 "ticks_by_case": {"free": 3, "following": 3}},
         "following_distance": {"samples": 3, "min_m": min_m, "p5_m": min_m,
                                "mean_m": 11.0, "p50_m": 11.0, "p95_m": 12.0,
                                "max_m": 12.0,
                                "histogram_1m": [0] * 10 + [1, 1, 1]},
         "time_headway": {"samples": 3, "min_s": 2.0, "p5_s": 2.0,
                          "mean_s": 2.2, "p50_s": 2.2, "p95_s": 2.4,
                          "max_s": 2.4},
         "ttc": {"samples": 0, "min_s": None}}
    if with_detection:
        m["detection"] = {"frames": 2, "rows": [{
            "name": "R=20", "range_m": 20, "dynamic": False, "gt": 4, "tp": 3,
            "fp": 1, "recall": 0.75, "precision": 0.75, "miou": 0.6,
            "yaw_err_deg_mean": 2.0, "yaw_err_deg_std": 1.0,
            "speed_err_mean": 0.3, "speed_err_std": 0.1, "heading_tp": 3,
            "heading_err_deg_mean": 2.0, "heading_err_deg_std": 1.0,
            "velocity_err_mean": 0.3, "velocity_err_std": 0.1}],
            "tracking": {"id_switches": 0, "fragmentations": 0, "tracks": 2,
                         "mean_track_lifetime_frames": 2.0}}
    return m


def timings():
    stage = {"samples": 6, "mean_ms": 0.5, "p50_ms": 0.5, "p99_ms": 0.9,
             "max_ms": 1.0}
    names = ("path_generation", "speed_planning", "local_planner",
             "perception", "perception.total", "lidar", "tick")
    return {"build": "fixture", "real_time_factor": 10.0, "setup_s": 0.1,
            "loop_wall_s": 0.03,
            "stages": {n: dict(stage) for n in names}}


def trace():
    rows = [TRACE_HEAD]
    for i in range(6):
        t = 0.05 * (i + 1)
        if i < 3:
            rows.append(f"{t:.2f},0,{i},0,5.0,5.0,free,,,,,,0\n")
        else:
            rows.append(f"{t:.2f},0,{i},0,5.0,5.0,following,7,4.5,"
                        f"{8 + i},2.2,,0\n")
    return "".join(rows)


def tick_timings():
    rows = ["tick,time_s,path_generation,speed_planning,local_planner,"
            "perception,perception.total,lidar,tick\n"]
    for i in range(6):
        lidar = "" if i % 2 else "2.5"  # a stage that skips ticks
        rows.append(f"{i + 1},{0.05 * (i + 1):.2f},0.01,0.001,0.011,4.0,4.0,"
                    f"{lidar},{6.5 + i}\n")
    return "".join(rows)


def detections():
    return DET_HEAD + "".join((
        "0,0.05,7,3.0,1,120,4.5,1,0.8,1.5,0.2\n",
        "0,0.05,8,12.0,1,40,0.0,,,,\n",
        "0,0.05,,,,,,2,,,\n",
        "1,0.10,7,47.0,1,8,4.5,1,0.4,-3.0,-0.5\n",
        "1,0.10,9,20.0,0,0,0.0,,,,\n"))


def write_run(path, seed, min_m, lidar):
    os.makedirs(path)
    files = {"metrics.json": json.dumps(metrics("fixture", seed, min_m,
                                                lidar)),
             "timings.json": json.dumps(timings()), "trace.csv": trace(),
             "timings.csv": tick_timings()}
    if lidar:
        files["detections.csv"] = detections()
    for name, text in files.items():
        with open(os.path.join(path, name), "w", encoding="utf-8") as f:
            f.write(text)


def run_report(*args):
    return subprocess.run([PYTHON or sys.executable, REPORT, *args],
                          capture_output=True, text=True, timeout=120)


@unittest.skipIf(PYTHON is None, "no python3 with matplotlib found")
class ReportTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.a = os.path.join(self.tmp.name, "run_a")
        self.b = os.path.join(self.tmp.name, "run_b")
        write_run(self.a, seed=7, min_m=10.0, lidar=True)
        write_run(self.b, seed=9, min_m=10.5, lidar=True)

    def tearDown(self):
        self.tmp.cleanup()

    def read_html(self, folder):
        with open(os.path.join(folder, "report.html"), encoding="utf-8") as f:
            return f.read()

    def assert_figures(self, folder):
        html = self.read_html(folder)
        for name in FIGURES:
            path = os.path.join(folder, name)
            self.assertTrue(os.path.isfile(path), path)
            with open(path, "rb") as f:
                self.assertEqual(f.read(8), PNG_MAGIC, path)
            self.assertIn(f'src="{name}"', html)
        return html

    def test_single_run_writes_all_figures(self):
        r = run_report(self.a)
        self.assertEqual(r.returncode, 0, r.stderr)
        html = self.assert_figures(self.a)
        self.assertIn("Table II", html)
        self.assertIn('<tr data-row="R=20">', html)
        self.assertIn('<td data-run="0" data-col="recall">0.750</td>', html)
        self.assertNotIn('data-run="delta"', html)
        self.assertIn("perception –", html)  # no report.md: not known
        self.assertIn("No <code>expect:</code> bounds", html)

    def test_two_runs_difference_column(self):
        out = os.path.join(self.tmp.name, "both")
        r = run_report(self.a, self.b, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        html = self.assert_figures(out)
        self.assertIn("Δ run_b − run_a", html)
        self.assertIn('<td data-run="0" data-col="">7</td><td data-run="1" data-col="">9'
                      '</td><td data-run="delta" data-col="" class="delta">+2</td>', html)
        # min_m 10.5 - 10.0 in the following-distance table
        self.assertIn('<td data-run="delta" data-col="min" class="delta">+0.50</td>', html)

    def test_interrupted_run_says_so(self):
        path = os.path.join(self.a, "metrics.json")
        with open(path, encoding="utf-8") as f:
            m = json.load(f)
        m["interrupted"] = {"signal": "SIGTERM", "at_s": 12.5}
        with open(path, "w", encoding="utf-8") as f:
            json.dump(m, f)
        r = run_report(self.a)
        self.assertEqual(r.returncode, 0, r.stderr)
        html = self.read_html(self.a)
        line = "by SIGTERM at t = 12.50 s: every figure covers the ticks simulated until then"
        self.assertIn("INTERRUPTED " + line, html)  # in the summary line at the top
        self.assertIn(line, html.split("INTERRUPTED", 1)[1])  # and in the overview table

    def test_failed_bound_from_report_md_is_the_verdict(self):
        with open(os.path.join(self.a, "report.md"), "w", encoding="utf-8") as f:
            f.write("| | |\n|---|---|\n| perception | lidar, latency 0 ticks |\n\n"
                    "## Expectations\n\n| metric | min | max | value | verdict |\n"
                    "|---|---|---|---|---|\n| safety.min_gap_m | 12.000 | – | 10.00 | "
                    "**FAIL** |\n")
        r = run_report(self.a)
        self.assertEqual(r.returncode, 0, r.stderr)
        html = self.read_html(self.a)
        self.assertIn('<span class="badge fail">FAIL</span>', html)
        self.assertIn("perception lidar, latency 0 ticks", html)
        self.assertIn('data-col="verdict" class="fail">FAIL</td>', html)

    def test_without_detections_notes_skip(self):
        os.remove(os.path.join(self.a, "detections.csv"))
        r = run_report(self.a)
        self.assertEqual(r.returncode, 0, r.stderr)
        html = self.read_html(self.a)
        self.assertIn("skipped, no detections.csv", html)
        self.assertFalse(os.path.exists(
            os.path.join(self.a, "detection_range.png")))

    def test_without_tick_timings_notes_skip(self):
        os.remove(os.path.join(self.a, "timings.csv"))
        r = run_report(self.a)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("skipped, no timings.csv", self.read_html(self.a))
        self.assertFalse(os.path.exists(
            os.path.join(self.a, "stage_ticks.png")))

    def test_running_mean_skips_missing_ticks(self):
        sys.path.insert(0, os.path.dirname(REPORT))
        from reporting import figures  # noqa: E402 (stdlib only at import time)
        self.assertEqual(figures.running_mean([1.0, None, 3.0, 5.0], 2),
                         [1.0, 1.0, 3.0, 4.0])
        self.assertEqual(figures.running_mean([None], 3), [None])

    def test_missing_dir_exits_2(self):
        missing = os.path.join(self.tmp.name, "nope")
        r = run_report(missing)
        self.assertEqual(r.returncode, 2)
        self.assertIn(missing, r.stderr)

    def test_missing_metrics_exits_2(self):
        os.remove(os.path.join(self.b, "metrics.json"))
        r = run_report(self.a, self.b)
        self.assertEqual(r.returncode, 2)
        self.assertIn(os.path.join(self.b, "metrics.json"), r.stderr)


if __name__ == "__main__":
    unittest.main()
