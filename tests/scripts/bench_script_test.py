#!/usr/bin/python3
"""ctest bench_script_smoke: scripts/bench --quick writes bench.json with every scaling curve
(each with its points and a growth statement), one non-empty PNG per curve and bench.html
naming each; the whole-loop runs report positive real-time factors."""

import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
CURVES = {"lidar_rays": 6, "perception_points": 4, "traffic_vehicles": 12, "loop_vehicles": 3,
          "loop_threads": 4}

with tempfile.TemporaryDirectory() as out:
    subprocess.run([sys.executable, str(ROOT / "scripts/bench"), "--quick", "--out", out],
                   check=True, stdout=subprocess.DEVNULL)
    results = json.loads(pathlib.Path(out, "bench.json").read_text())
    page = pathlib.Path(out, "bench.html").read_text()
    failures = []
    for curve_id, points in CURVES.items():
        curve = results["curves"].get(curve_id)
        if curve is None:
            failures.append(f"curve {curve_id} missing")
            continue
        n = sum(len(s) for s in curve["series"].values())
        if n != points:
            failures.append(f"curve {curve_id}: {n} points, expected {points}")
        if not curve["growth"]:
            failures.append(f"curve {curve_id}: no growth statement")
        png = pathlib.Path(out, f"{curve_id}.png")
        if not png.exists() or png.stat().st_size < 5000:
            failures.append(f"{png.name} missing or empty")
        if f"{curve_id}.png" not in page or curve["title"] not in page:
            failures.append(f"bench.html lacks {curve_id}")
    rays = sorted(x for s in results["curves"]["lidar_rays"]["series"].values() for x, _ in s)
    if rays[0] != 32768 or rays[-1] != 262144:
        failures.append(f"lidar rays {rays[0]}..{rays[-1]}, expected 32768..262144")
    for run in results["runs"]:
        if not run["real_time_factor"] > 0:
            failures.append(f"run {run} has no real-time factor")
    if failures:
        print("\n".join(failures))
        sys.exit(1)
    print(f"bench.json: {len(CURVES)} curves, {len(results['runs'])} runs")
