#!/usr/bin/env python3
"""Runs a short lidar scenario and recomputes recall, mIoU, E_theta and E_v from its
detections.csv with scripts/recompute_detection.py: they must agree with metrics.json to 1e-6.
Usage: recompute_test.py JOINTSIM_BINARY SOURCE_DIR"""
import subprocess
import sys
import tempfile


def main():
    jointsim, source = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([jointsim, "run", f"{source}/scenarios/ci/lidar_town01_short.yaml",
                        "--set", "duration_s=6", "--out", out, "--quiet"], check=True)
        result = subprocess.run([sys.executable, f"{source}/scripts/recompute_detection.py", out,
                                 "--check"], capture_output=True, text=True)
        print(result.stdout.strip().splitlines()[-1] if result.stdout else result.stderr)
        return result.returncode


if __name__ == "__main__":
    sys.exit(main())
