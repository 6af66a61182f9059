"""A sweep into runs: scenario x grid product x zipped axes x seeds, each with a stable id.

An id names the scenario (in a suite), each axis by its last key (the full path when two axes
share it) and the seed: `range_stddev_m=0.05,latency_ticks=2,seed=3`. The same sweep file
always gives the same ids in the same order.
"""

import itertools
import json
import os
import re
import shlex
from dataclasses import dataclass, field

from batch.marked_yaml import SweepError
from batch.sweepfile import Override


@dataclass
class Run:
    id: str
    scenario: str                 # absolute path of the base scenario
    axes: dict                    # axis path -> value
    seed: int = None
    overrides: list = field(default_factory=list)  # Override, in --set order

    def set_args(self):
        return [f"{o.path}={value_text(o.value)}" for o in self.overrides]

    def point(self):
        """The grid point: the run without its seed (the group summary.csv aggregates)."""
        return (self.scenario_name(), tuple(sorted((k, repr(v)) for k, v in self.axes.items())))

    def scenario_name(self):
        return os.path.splitext(os.path.basename(self.scenario))[0]


def value_text(value):
    """A value as the scenario loader reads it after `--set path=` (YAML; JSON is YAML)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return value
    return json.dumps(value, separators=(",", ":"))


def id_text(value):
    return re.sub(r"[^A-Za-z0-9._+-]", "_", value_text(value))


def axis_labels(axes):
    """Each axis path's label in ids: its last key, or the whole path when that is ambiguous."""
    last = [a.path.rsplit(".", 1)[-1] for a in axes]
    return {a.path: (a.path if last.count(tail) > 1 else tail) for a, tail in zip(axes, last)}


def points(sweep):
    """Every combination of axis values as a list of (axis, value index) pairs."""
    grid_choices = [[(axis, i) for i in range(len(axis.values))] for axis in sweep.grid]
    zip_rows = []
    if sweep.zip:
        zip_rows = [[(axis, i) for axis in sweep.zip] for i in range(len(sweep.zip[0].values))]
    combos = list(itertools.product(*grid_choices)) if grid_choices else [()]
    if not zip_rows:
        return [list(c) for c in combos]
    return [list(c) + row for c in combos for row in zip_rows]


def expand(sweep):
    labels = axis_labels(sweep.axes)
    seeds = sweep.seeds if sweep.seeds is not None else [None]
    runs = []
    for scenario in sweep.scenarios:
        for point in points(sweep):
            for seed in seeds:
                runs.append(_make_run(sweep, scenario, point, seed, labels))
    _check_unique(runs)
    return runs


def _make_run(sweep, scenario, point, seed, labels):
    parts = [os.path.splitext(os.path.basename(scenario))[0]] if sweep.suite else []
    axis_overrides = []
    for axis, index in point:
        value = axis.values[index]
        parts.append(f"{labels[axis.path]}={id_text(value)}")
        axis_overrides.append(Override(axis.path, value, axis.marks[index],
                                       f"{axis.section}.{axis.path}"))
    overrides = list(sweep.fixed) + axis_overrides
    if seed is not None:
        parts.append(f"seed={seed}")
        overrides.append(Override("seed", seed, sweep.seeds_mark, "seeds"))
    overrides += sweep.expect
    run_id = ",".join(parts) or "run"
    return Run(run_id, scenario, {a.path: a.values[i] for a, i in point}, seed, overrides)


def _check_unique(runs):
    seen = {}
    for run in runs:
        if run.id in seen:
            raise SweepError(f"two runs share the id '{run.id}': {seen[run.id]} and "
                             f"{run.scenario} (scenario files with the same name?)")
        seen[run.id] = run.scenario


def run_argv(jointsim, run, out_dir, threads):
    argv = [jointsim, "run", run.scenario]
    for arg in run.set_args():
        argv += ["--set", arg]
    return argv + ["--out", out_dir, "--quiet", "--threads", str(threads)]


def run_line(jointsim, run, out_dir, threads):
    """The shell line that repeats this run by hand."""
    return shlex.join(run_argv(jointsim, run, out_dir, threads))
