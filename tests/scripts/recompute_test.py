#!/usr/bin/env python3
"""Runs a short lidar scenario and recomputes recall, mIoU, E_theta and E_v and the tracking
figures (MOTA, MOTP, IDSW, fragmentations, IDF1, sAMOTA, AMOTA) from its detections.csv with
scripts/recompute_detection.py: they must agree with metrics.json to 1e-6.
Usage: recompute_test.py JOINTSIM_BINARY SOURCE_DIR"""
import json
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
        if result.returncode != 0:
            return result.returncode
        # The tracking figures were among those compared, and are real numbers.
        with open(f"{out}/metrics.json") as f:
            stored = json.load(f)["detection"]["by_row"]
        printed = dict(line.split(" ", 1) for line in result.stdout.splitlines()[:-1])
        for row in ("r20", "r15"):
            mine, theirs = json.loads(printed[row])["tracking"], stored[row]["tracking"]
            for key in ("mota", "motp_m", "idf1", "samota", "amota"):
                if theirs[key] is None or abs(mine[key] - theirs[key]) > 1e-6:
                    print(f"{row}.tracking.{key}: {mine[key]} recomputed, {theirs[key]} stored")
                    return 1
            print(row, {k: round(theirs[k], 4) for k in ("mota", "idf1", "samota")})
        return 0


if __name__ == "__main__":
    sys.exit(main())
