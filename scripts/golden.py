#!/usr/bin/python3
"""The golden state hashes: every scenarios/ci/ scenario and the paper's 40-minute drives.

  scripts/golden.py check  JOINTSIM [--threads N]   run each listed scenario, compare hashes
  scripts/golden.py update JOINTSIM                 rewrite tests/golden/state_hashes.txt

A run's state_hash (metrics.json) is FNV-1a over every vehicle's pose and speed at every tick,
so any change to what the simulation does changes it. The determinism tests compare two thread
counts with each other; this file pins the results themselves, so a change that alters every
run the same way is caught too. When a change is meant to alter results, run `update` and say
in the commit message which hashes changed and why.
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden" / "state_hashes.txt"
HEADER = """# The state_hash of every scenarios/ci/ scenario and of the paper's 40-minute drives,
# one `scenario-path state_hash` per line. ctest `golden_state_hashes` runs each (2 threads)
# and fails on any difference. Regenerate with `scripts/golden.py update build/sim/jointsim`
# only when a change is meant to alter results, and say why in the commit.
"""


def scenarios():
    files = sorted((ROOT / "scenarios" / "ci").glob("*.yaml"))
    files += sorted((ROOT / "scenarios" / "paper").glob("*_40min.yaml"))
    return [f.relative_to(ROOT).as_posix() for f in files]


def state_hash(jointsim, scenario, threads, out):
    cmd = [jointsim, "run", str(ROOT / scenario), "--out", str(out), "--quiet",
           "--threads", str(threads)]
    result = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if result.returncode not in (0, 1):
        sys.exit(f"{scenario}: jointsim exited {result.returncode}\n{result.stderr}")
    return json.loads((out / "metrics.json").read_text())["state_hash"]


def read_golden():
    golden = {}
    for number, line in enumerate(GOLDEN.read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        parts = line.split()
        if len(parts) != 2:
            sys.exit(f"{GOLDEN}:{number}: expected 'scenario state_hash', got {line!r}")
        golden[parts[0]] = parts[1]
    return golden


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mode", choices=["check", "update"])
    parser.add_argument("jointsim")
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="jointsim_golden_") as tmp:
        hashes = {s: state_hash(args.jointsim, s, args.threads, pathlib.Path(tmp) / str(i))
                  for i, s in enumerate(scenarios())}
    if args.mode == "update":
        lines = [f"{s} {h}" for s, h in hashes.items()]
        GOLDEN.write_text(HEADER + "\n".join(lines) + "\n")
        print(f"wrote {len(lines)} hashes to {GOLDEN.relative_to(ROOT)}")
        return 0
    golden = read_golden()
    failures = []
    for s in sorted(set(golden) | set(hashes)):
        if s not in golden:
            failures.append(f"{s}: not in {GOLDEN.name} (got {hashes[s]})")
        elif s not in hashes:
            failures.append(f"{s}: listed in {GOLDEN.name} but the file is gone")
        elif golden[s] != hashes[s]:
            failures.append(f"{s}: state_hash {hashes[s]}, golden {golden[s]}")
    for f in failures:
        print(f, file=sys.stderr)
    print(f"{len(hashes) - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
