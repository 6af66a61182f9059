"""Everything checked before anything is written: every run through `jointsim validate`.

The scenario loader rejects unknown keys and out-of-range values and names the key path; the
message is mapped back to the sweep file's line for that key (the grid value, the seed, the
`set:` entry or the expect bound that made it).
"""

import json
import os
import re
import subprocess
from concurrent.futures import ThreadPoolExecutor

from batch.marked_yaml import SweepError

KEY_IN_MESSAGE = re.compile(r"key '([^']*)': (.*)$", re.S)


def covers(override_path, key_path):
    return key_path == override_path or key_path.startswith(override_path + ".")


def locate(run, message, sweep):
    """The jointsim validate message of a run, as the sweep file's FILE:LINE:COL: key '...'."""
    text = message.strip().removeprefix("error: ")
    match = KEY_IN_MESSAGE.search(text)
    if match:
        key, detail = match.groups()
        # The override that set the key, else one under it (expect.<figure>.max for the
        # figure's key).
        origins = ([o for o in run.overrides if covers(o.path, key)]
                   or [o for o in run.overrides if covers(key, o.path)])
        if origins:
            origin = max(origins, key=lambda o: len(o.path))
            return f"{origin.mark}: key '{origin.key}': {detail} (run '{run.id}')"
    return f"{sweep.scenario_mark}: key '{'scenarios' if sweep.suite else 'scenario'}': " \
           f"{os.path.relpath(run.scenario)} does not validate: {text}"


def validate_run(jointsim, run):
    argv = [jointsim, "validate", run.scenario]
    for arg in run.set_args():
        argv += ["--set", arg]
    result = subprocess.run(argv, capture_output=True, text=True, check=False)
    return result.returncode, result.stderr


def validate_all(jointsim, runs, sweep, workers=2):
    """Raises SweepError with the first failing run's located message (in run order)."""
    if not os.access(jointsim, os.X_OK):
        raise SweepError(f"{jointsim}: no jointsim executable (build it: scripts/build)")
    with ThreadPoolExecutor(max_workers=workers) as pool:
        results = list(pool.map(lambda r: validate_run(jointsim, r), runs))
    for run, (status, stderr) in zip(runs, results):
        if status != 0:
            raise SweepError(locate(run, stderr or f"exit status {status}", sweep))


def check_baseline(directory, mark, key):
    """A baseline is a previous sweep's output folder: it must hold runs.csv."""
    if directory is None:
        return
    if not os.path.isfile(os.path.join(directory, "runs.csv")):
        where = f"{mark}: key '{key}'" if mark else f"--baseline {directory}"
        raise SweepError(f"{where}: no runs.csv in '{directory}' (not a sweep's output)")


def check_out_dir(out_dir, name):
    """A sweep resumes into its own folder; refuse a folder that holds another sweep."""
    state = os.path.join(out_dir, "sweep.json")
    if os.path.exists(out_dir) and not os.path.isdir(out_dir):
        raise SweepError(f"--out {out_dir}: not a directory")
    if os.path.isfile(state):
        with open(state, encoding="utf-8") as f:
            other = json.load(f).get("name")
        if other != name:
            raise SweepError(f"--out {out_dir}: holds the sweep '{other}', not '{name}'")
