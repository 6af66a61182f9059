#!/usr/bin/env python3
"""Issue 16's tracking bars on the CI lidar scenario (scenarios/ci/lidar_town01_short.yaml), on
the three seeds the bars are measured on: the dynamic rows' speed error, MOTA, the heading error
std and recall at R=20, and R=50's recall and precision. The figures measured when the bars
were set are in the comments; each bound is the issue's.
Usage: tracking_bars_test.py JOINTSIM_BINARY SOURCE_DIR"""
import json
import subprocess
import sys
import tempfile

# (key path in metrics.json's detection.by_row, "max" or "min", the bound)
BARS = [
    # measured, seeds 7 / 8 / 9: 0.058 / 0.085 / 0.118
    (("dyn_r20", "speed_err_mean"), "max", 0.15),
    # 0.064 / 0.093 / 0.142
    (("dyn_r15", "speed_err_mean"), "max", 0.15),
    # 0.996 / 0.993 / 0.985
    (("r20", "tracking", "mota"), "min", 0.95),
    # 0.98 / 1.11 / 0.59 degrees
    (("r20", "heading_err_deg_std"), "max", 3.0),
    # 0.994 / 0.959 / 0.926
    (("r50", "recall"), "min", 0.90),
    # 1.000 / 0.996 / 0.967
    (("r50", "precision"), "min", 0.95),
    # no ID switch within 30 m on any seed
    (("r30", "tracking", "idsw_per_1000_frames"), "max", 1.0),
]


def lookup(rows, path):
    value = rows
    for key in path:
        value = value[key]
    return value


def main():
    jointsim, source = sys.argv[1], sys.argv[2]
    failures = []
    for seed in (7, 8, 9):
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([jointsim, "run", f"{source}/scenarios/ci/lidar_town01_short.yaml",
                            "--set", f"seed={seed}", "--out", out, "--quiet"], check=True)
            with open(f"{out}/metrics.json") as f:
                rows = json.load(f)["detection"]["by_row"]
        for path, kind, bound in BARS:
            value = lookup(rows, path)
            name = ".".join(path)
            print(f"seed {seed} {name} = {value} ({kind} {bound})")
            if value is None or (value > bound if kind == "max" else value < bound):
                failures.append(f"seed {seed}: {name} = {value}, {kind} {bound}")
    for failure in failures:
        print("FAILED", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
