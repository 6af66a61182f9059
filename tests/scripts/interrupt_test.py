#!/usr/bin/env python3
"""Graceful interruption of a real run (README "Interrupting a run").

Starts `jointsim run` on a 5.5-hour town01 drive (about a minute of wall time), signals it once it is simulating, and checks:
exit status 130 (SIGINT) / 143 (SIGTERM); metrics.json, trace.csv, timings.json, timings.csv
and report.md all written for the ticks simulated so far, metrics.json carrying
"interrupted": {"signal", "at_s"}, report.md a line saying so; and that two signals in a row
end the process at once (143) leaving no partial or temporary file.

Usage: interrupt_test.py JOINTSIM REPO_ROOT WORK_DIR   (standard library only)
"""

import json
import pathlib
import shutil
import signal
import subprocess
import sys
import time

SETTLE_S = 3.0  # set-up (town, 50 NPCs) takes well under a second; then it is simulating


def start(jointsim, root, out):
    shutil.rmtree(out, ignore_errors=True)
    scenario = root / "scenarios/ci/town01_traffic_short.yaml"
    return subprocess.Popen(
        [str(jointsim), "run", str(scenario), "--set", "duration_s=20000", "--out", str(out),
         "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def check(condition, message):
    if not condition:
        print("FAIL:", message)
        sys.exit(1)


def check_graceful(jointsim, root, work, sig, status):
    out = work / sig.name
    process = start(jointsim, root, out)
    time.sleep(SETTLE_S)
    process.send_signal(sig)
    _, stderr = process.communicate(timeout=120)
    check(process.returncode == status, f"{sig.name}: exit {process.returncode}, want {status}")
    check(f"interrupted by {sig.name}" in stderr, f"{sig.name}: stderr says nothing: {stderr}")
    for name in ("metrics.json", "trace.csv", "timings.json", "timings.csv", "report.md"):
        check((out / name).is_file(), f"{sig.name}: {name} missing")
    metrics = json.loads((out / "metrics.json").read_text())
    interrupted = metrics.get("interrupted", {})
    check(interrupted.get("signal") == sig.name, f"{sig.name}: metrics.json {interrupted}")
    at_s = interrupted.get("at_s", -1)
    check(0 < at_s < 20000, f"{sig.name}: at_s {at_s} not within the run")
    check(abs(metrics["simulated_s"] - at_s) < 1e-9, f"{sig.name}: simulated_s != at_s")
    rows = len((out / "trace.csv").read_text().splitlines()) - 1
    check(rows == metrics["ticks"], f"{sig.name}: trace.csv has {rows} rows, {metrics['ticks']}"
          " ticks")
    report = (out / "report.md").read_text()
    check(f"| interrupted | by {sig.name} at t = " in report, f"{sig.name}: no line in report.md")
    print(f"{sig.name}: exit {status}, stopped at t = {at_s} s, {rows} ticks written")


def check_second_signal(jointsim, root, work):
    out = work / "twice"
    process = start(jointsim, root, out)
    time.sleep(SETTLE_S)
    process.send_signal(signal.SIGTERM)
    time.sleep(0.01)  # two pending SIGTERMs would merge into one
    process.send_signal(signal.SIGTERM)
    process.communicate(timeout=120)
    check(process.returncode == 143, f"twice: exit {process.returncode}, want 143")
    leftovers = [p.name for p in out.glob("*") if p.name.startswith(".") or "tmp" in p.name]
    check(not leftovers, f"twice: temporary files left: {leftovers}")
    if (out / "metrics.json").exists():  # the first signal's outputs, if they won the race
        json.loads((out / "metrics.json").read_text())
    print("twice: exit 143, nothing partial left")


def main():
    jointsim, root, work = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
    work.mkdir(parents=True, exist_ok=True)
    check_graceful(jointsim, root, work, signal.SIGINT, 130)
    check_graceful(jointsim, root, work, signal.SIGTERM, 143)
    check_second_signal(jointsim, root, work)


if __name__ == "__main__":
    main()
