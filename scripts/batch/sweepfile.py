"""The sweep file: load, check every key, return a Sweep. Paths are relative to the repository.

    name: noise_latency
    scenario: scenarios/ci/lidar_town01_short.yaml    # or scenarios: [glob, ...] (a suite)
    grid: {lidar.range_stddev_m: [0.02, 0.05]}         # cartesian product of the axes
    zip: {}                                            # axes that vary together
    seeds: {from: 1, count: 5}                         # or a list of seeds
    set: {duration_s: 60}                              # fixed overrides
    expect: {collisions.ego_total: {max: 0}, aggregate: {figure: {mean_min: 0.9}}}
    baseline: {dir: out/sweeps/old, tolerance: {detection.by_row.r20.recall: 0.01}}
    engine: local                                      # local | slurm; also jobs, threads,
    slurm: {max_parallel: 2, partition: batch}         # slurm options
"""

import glob
import os
from dataclasses import dataclass, field

from batch import figures
from batch.marked_yaml import Mark, MarkedList, MarkedMap, SweepError, fail, load, mark_of

TOP_KEYS = ("name", "scenario", "scenarios", "grid", "zip", "seeds", "set", "expect",
            "baseline", "engine", "jobs", "threads", "slurm")
ENGINES = ("local", "slurm")
RUN_BOUNDS = ("min", "max")
AGGREGATE_BOUNDS = ("mean_min", "mean_max", "std_max")


@dataclass
class Override:
    """One `--set path=value`, and where in the sweep file it came from."""
    path: str
    value: object
    mark: Mark
    key: str  # the sweep file's key path, for messages: grid.lidar.range_stddev_m


@dataclass
class Axis:
    path: str
    values: list
    marks: list
    section: str  # grid | zip


@dataclass
class Sweep:
    file: str
    name: str
    root: str
    scenarios: list            # absolute paths
    scenario_mark: Mark
    suite: bool
    grid: list = field(default_factory=list)
    zip: list = field(default_factory=list)
    seeds: list = None         # None: each scenario's own seed
    seeds_mark: Mark = None
    fixed: list = field(default_factory=list)      # Override
    expect: list = field(default_factory=list)     # Override (expect.<figure>.<bound>)
    aggregate: list = field(default_factory=list)  # (figure, bound, value, mark)
    tolerance: dict = field(default_factory=dict)
    baseline_dir: str = None
    baseline_mark: Mark = None
    engine: str = "local"
    jobs: int = None
    threads: int = None
    slurm_max_parallel: int = None
    slurm_partition: str = None

    @property
    def axes(self):
        return self.grid + self.zip


def repo_root():
    return os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def resolve(root, path):
    return path if os.path.isabs(path) else os.path.join(root, path)


def load_sweep(path, root=None):
    root = root or repo_root()
    doc = load(path)
    if not isinstance(doc, MarkedMap):
        raise SweepError(f"{Mark(path, 1, 1)}: the sweep file must be a map")
    for key in doc:
        if key not in TOP_KEYS:
            fail(doc.key_marks[key], key, f"unknown key (allowed keys: {', '.join(TOP_KEYS)})")
    name = _string(doc, "name", required=True)
    sweep = Sweep(file=path, name=name, root=root, scenario_mark=doc.mark, suite=False,
                  scenarios=[])
    _read_scenarios(doc, sweep)
    sweep.grid = _read_axes(doc, "grid")
    sweep.zip = _read_axes(doc, "zip")
    _check_axes(doc, sweep)
    _read_seeds(doc, sweep)
    sweep.fixed = _read_set(doc)
    _read_expect(doc, sweep)
    _read_baseline(doc, sweep)
    _read_engine(doc, sweep)
    return sweep


def suite_sweep(pattern, root=None):
    """`scripts/sweep DIR_OR_GLOB`: every scenario file once."""
    root = root or repo_root()
    sweep = Sweep(file=pattern, name=os.path.basename(pattern.rstrip("/")) or "suite", root=root,
                  scenarios=[], scenario_mark=Mark(pattern), suite=True)
    full = resolve(root, pattern) if not os.path.exists(pattern) else pattern
    if os.path.isdir(full):
        full = os.path.join(full, "*.yaml")
    sweep.scenarios = sorted(os.path.abspath(p) for p in glob.glob(full))
    if not sweep.scenarios:
        raise SweepError(f"{pattern}: matches no scenario file")
    sweep.name = sweep.name.replace("*", "").replace(".yaml", "") or "suite"
    return sweep


def _string(doc, key, required=False):
    if key not in doc:
        if required:
            fail(doc.mark, key, "required")
        return None
    value = doc[key]
    if not isinstance(value, str) or not value:
        fail(mark_of(doc, key), key, f"expected a non-empty string, got {value!r}")
    return value


def _positive_int(container, key, key_path, allow_zero=False):
    value = container[key]
    low = 0 if allow_zero else 1
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        fail(mark_of(container, key), key_path, f"expected an integer >= {low}, got {value!r}")
    return value


def _read_scenarios(doc, sweep):
    if ("scenario" in doc) == ("scenarios" in doc):
        fail(doc.mark, "scenario", "exactly one of 'scenario' and 'scenarios' is required")
    key = "scenario" if "scenario" in doc else "scenarios"
    sweep.suite = key == "scenarios"
    patterns = doc[key] if sweep.suite else MarkedList(mark_of(doc, key))
    if not sweep.suite:
        patterns.append(doc[key])
        patterns.item_marks.append(mark_of(doc, key))
    if not isinstance(patterns, list) or not patterns:
        fail(mark_of(doc, key), key, "expected a non-empty list of scenario files or globs")
    sweep.scenario_mark = mark_of(doc, key)
    for index, pattern in enumerate(patterns):
        mark = patterns.item_marks[index]
        if not isinstance(pattern, str) or not pattern:
            fail(mark, key, f"expected a file name or glob, got {pattern!r}")
        matches = sorted(glob.glob(resolve(sweep.root, pattern)))
        if not matches:
            what = "glob matches no file" if glob.has_magic(pattern) else "no such file"
            fail(mark, key, f"{what}: '{pattern}'")
        sweep.scenarios += [os.path.abspath(m) for m in matches if m not in sweep.scenarios]


def _read_axes(doc, section):
    if section not in doc:
        return []
    axes_map = doc[section]
    if not isinstance(axes_map, MarkedMap):
        fail(mark_of(doc, section), section, "expected a map of key.path: [values]")
    axes = []
    for path, values in axes_map.items():
        key = f"{section}.{path}"
        mark = mark_of(axes_map, path)
        if not isinstance(values, MarkedList):
            fail(mark, key, f"expected a list of values, got {values!r}")
        if not values:
            fail(mark, key, "an axis needs at least one value")
        # A grid axis repeats no value; a zip column may (its rows must differ: _check_axes).
        if section == "grid" and len(set(map(repr, values))) != len(values):
            fail(mark, key, "repeated values")
        axes.append(Axis(path, list(values), list(values.item_marks), section))
    return axes


def _check_axes(doc, sweep):
    seen = {}
    for axis in sweep.axes:
        if axis.path in seen:
            fail(axis.marks[0], f"{axis.section}.{axis.path}",
                 f"duplicate axis: also in {seen[axis.path]}")
        seen[axis.path] = axis.section
        if axis.path in ("seed",):
            fail(axis.marks[0], f"{axis.section}.seed", "use 'seeds:' for seeds")
    lengths = {len(a.values) for a in sweep.zip}
    if len(lengths) > 1:
        detail = ", ".join(f"{a.path}: {len(a.values)}" for a in sweep.zip)
        fail(mark_of(doc, "zip"), "zip", f"zip axes must have the same length ({detail})")
    rows = {}
    for i in range(len(sweep.zip[0].values) if sweep.zip else 0):
        row = tuple(repr(a.values[i]) for a in sweep.zip)
        if row in rows:
            fail(sweep.zip[0].marks[i], "zip",
                 f"rows {rows[row] + 1} and {i + 1} are the same run: "
                 + ", ".join(f"{a.path}={a.values[i]!r}" for a in sweep.zip))
        rows[row] = i


def _read_seeds(doc, sweep):
    if "seeds" not in doc:
        return
    seeds = doc["seeds"]
    sweep.seeds_mark = mark_of(doc, "seeds")
    if isinstance(seeds, MarkedList):
        if not seeds:
            fail(sweep.seeds_mark, "seeds", "an empty list of seeds")
        sweep.seeds = [_positive_int(seeds, i, f"seeds[{i}]", True) for i in range(len(seeds))]
        if len(set(sweep.seeds)) != len(sweep.seeds):
            fail(sweep.seeds_mark, "seeds", "repeated seeds")
        return
    if not isinstance(seeds, MarkedMap):
        fail(sweep.seeds_mark, "seeds", f"expected {{from: N, count: M}} or a list, got {seeds!r}")
    for key in seeds:
        if key not in ("from", "count"):
            fail(seeds.key_marks[key], f"seeds.{key}", "unknown key (allowed keys: from, count)")
    if "count" not in seeds:
        fail(seeds.mark, "seeds.count", "required")
    start = _positive_int(seeds, "from", "seeds.from", True) if "from" in seeds else 1
    count = _positive_int(seeds, "count", "seeds.count")
    sweep.seeds = list(range(start, start + count))


def _read_set(doc):
    if "set" not in doc:
        return []
    values = doc["set"]
    if not isinstance(values, MarkedMap):
        fail(mark_of(doc, "set"), "set", "expected a map of key.path: value")
    return [Override(path, value, mark_of(values, path), f"set.{path}")
            for path, value in values.items()]


def _read_expect(doc, sweep):
    if "expect" not in doc:
        return
    expect = doc["expect"]
    if not isinstance(expect, MarkedMap):
        fail(mark_of(doc, "expect"), "expect", "expected a map of figure: {min, max}")
    for metric, bounds in expect.items():
        key = f"expect.{metric}"
        allowed = AGGREGATE_BOUNDS if metric == "aggregate" else RUN_BOUNDS
        if metric == "aggregate":
            if not isinstance(bounds, MarkedMap):
                fail(mark_of(expect, metric), key, "expected a map of figure: {mean_min, ...}")
            for figure, inner in bounds.items():
                if figure not in figures.BY_KEY:
                    fail(bounds.key_marks[figure], f"{key}.{figure}",
                         "unknown figure (aggregates cover the headline figures of runs.csv)")
                for bound, value, mark in _bounds(inner, mark_of(bounds, figure),
                                                  f"{key}.{figure}", allowed):
                    sweep.aggregate.append((figure, bound, value, mark))
            continue
        for bound, value, mark in _bounds(bounds, mark_of(expect, metric), key, allowed):
            sweep.expect.append(Override(f"expect.{metric}.{bound}", value, mark, key))


def _bounds(bounds, mark, key, allowed):
    if not isinstance(bounds, MarkedMap) or not bounds:
        fail(mark, key, f"expected a map with {' and/or '.join(allowed)}")
    for bound, value in bounds.items():
        if bound not in allowed:
            fail(bounds.key_marks[bound], f"{key}.{bound}",
                 f"unknown key (allowed keys: {', '.join(allowed)})")
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            fail(mark_of(bounds, bound), f"{key}.{bound}", f"expected a number, got {value!r}")
        yield bound, value, mark_of(bounds, bound)


def _read_baseline(doc, sweep):
    sweep.tolerance = {f.key: f.tolerance for f in figures.DETERMINISTIC}
    if "baseline" not in doc:
        return
    baseline = doc["baseline"]
    if not isinstance(baseline, MarkedMap):
        fail(mark_of(doc, "baseline"), "baseline", "expected a map with dir and/or tolerance")
    for key in baseline:
        if key not in ("dir", "tolerance"):
            fail(baseline.key_marks[key], f"baseline.{key}",
                 "unknown key (allowed keys: dir, tolerance)")
    if "dir" in baseline:
        sweep.baseline_dir = resolve(sweep.root, _string(baseline, "dir"))
        sweep.baseline_mark = mark_of(baseline, "dir")
    tolerance = baseline.get("tolerance", MarkedMap(baseline.mark))
    if not isinstance(tolerance, MarkedMap):
        fail(mark_of(baseline, "tolerance"), "baseline.tolerance", "expected a map figure: value")
    for key, value in tolerance.items():
        where, full = mark_of(tolerance, key), f"baseline.tolerance.{key}"
        if key not in sweep.tolerance:
            fail(tolerance.key_marks[key], full, "unknown figure (known: "
                 + ", ".join(f.key for f in figures.DETERMINISTIC) + ")")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or value < 0:
            fail(where, full, f"expected a number >= 0, got {value!r}")
        sweep.tolerance[key] = float(value)


def _read_engine(doc, sweep):
    if "engine" in doc:
        sweep.engine = doc["engine"]
        if sweep.engine not in ENGINES:
            fail(mark_of(doc, "engine"), "engine",
                 f"unknown engine {sweep.engine!r} (allowed: {', '.join(ENGINES)})")
    for key in ("jobs", "threads"):
        if key in doc:
            setattr(sweep, key, _positive_int(doc, key, key))
    if "slurm" in doc:
        slurm = doc["slurm"]
        if not isinstance(slurm, MarkedMap):
            fail(mark_of(doc, "slurm"), "slurm", "expected a map")
        for key in slurm:
            if key == "max_parallel":
                sweep.slurm_max_parallel = _positive_int(slurm, key, "slurm.max_parallel")
            elif key == "partition":
                sweep.slurm_partition = _string(slurm, key)
            else:
                fail(slurm.key_marks[key], f"slurm.{key}",
                     "unknown key (allowed keys: max_parallel, partition)")
