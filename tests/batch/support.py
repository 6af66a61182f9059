"""Shared by the batch tests: paths, running scripts/sweep, reading its outputs.

Every test takes the jointsim executable as its first argument (ctest passes
$<TARGET_FILE:jointsim>) and runs with Debian's /usr/bin/python3.
"""

import csv
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SWEEP = os.path.join(ROOT, "scripts", "sweep")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
JOINTSIM = os.path.abspath(sys.argv.pop(1)) if len(sys.argv) > 1 and not sys.argv[1].startswith("-") \
    else os.path.join(ROOT, "build", "sim", "jointsim")


def sweep(*args, env=None, **kwargs):
    """scripts/sweep with this jointsim, from the repository root; CompletedProcess."""
    env = dict(env or os.environ, CI="true")
    return subprocess.run([SWEEP, *args, "--jointsim", JOINTSIM], cwd=ROOT, env=env,
                          capture_output=True, text=True, check=False, **kwargs)


def read_csv(path):
    with open(path, encoding="utf-8", newline="") as f:
        return list(csv.DictReader(f))


def deterministic(rows):
    """runs.csv rows without the wall-time columns (the only ones that may differ)."""
    from batch import figures
    return [{k: v for k, v in r.items() if k not in figures.WALL_TIME_COLUMNS} for r in rows]
