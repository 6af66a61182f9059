"""scripts/sweep: the command line. Exit 0 every bound holds, 1 a bound failed, a run failed or
regressed against the baseline, 2 bad input (and then nothing is written)."""

import argparse
import os
import signal
import sys

import yaml

from batch import aggregate, atomic, baseline, checks, engine_local, engine_slurm, jobs
from batch import junit, marked_yaml, report
from batch.expand import expand, run_line
from batch.marked_yaml import Mark, SweepError
from batch.sweepfile import ENGINES, Override, load_sweep, repo_root, suite_sweep

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2


def parse_args(argv):
    p = argparse.ArgumentParser(prog="scripts/sweep", description=__doc__)
    p.add_argument("target", nargs="?", help="a sweep file, or a folder / glob of scenarios")
    p.add_argument("--engine", choices=ENGINES, help="default: the sweep file's, else local")
    p.add_argument("--jobs", type=int, help="runs at once (default: cores)")
    p.add_argument("--threads", type=int, help="threads per run (default: cores / jobs)")
    p.add_argument("--out", help="output folder (default out/sweeps/<name>)")
    p.add_argument("--baseline", help="a previous sweep's output folder to compare with")
    p.add_argument("--dry-run", action="store_true", help="check and print the runs only")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="an extra override for every run (after the sweep file's set:)")
    p.add_argument("--seeds", type=int, help="replace the seed count (keep the first seed)")
    p.add_argument("--max-parallel", type=int, help="slurm: array tasks at once (default jobs)")
    p.add_argument("--no-wait", action="store_true", help="slurm: submit, print the job id")
    p.add_argument("--collect", metavar="DIR", help="aggregate a sweep's folder (after --no-wait)")
    p.add_argument("--jointsim", help="the executable (default build/sim/jointsim)")
    args = p.parse_args(argv)
    if not args.target and not args.collect:
        p.error("a sweep file, a scenario folder or glob, or --collect DIR is required")
    for name in ("jobs", "threads", "seeds", "max_parallel"):
        if getattr(args, name) is not None and getattr(args, name) < 1:
            raise SweepError(f"--{name.replace('_', '-')} {getattr(args, name)}: must be >= 1")
    return args


def default_jointsim(root):
    build = os.environ.get("JOINTSIM_BUILD_DIR", os.path.join(root, "build"))
    return os.path.abspath(os.path.join(build, "sim", "jointsim"))


def load_target(target, root):
    """A sweep file (it names its scenario or scenarios), else a suite of scenario files."""
    if os.path.isfile(target):
        head = marked_yaml.load(target)
        if not isinstance(head, dict) or "scenario" in head or "scenarios" in head:
            return load_sweep(target, root)
    return suite_sweep(target, root)


def apply_cli(sweep, args):
    for text in args.set:
        path, sep, value = text.partition("=")
        if not sep or not path:
            raise SweepError(f"--set {text}: expected key.path=value")
        sweep.fixed = [o for o in sweep.fixed if o.path != path]
        sweep.fixed.append(Override(path, yaml.safe_load(value), Mark(f"--set {text}"), path))
    if args.seeds is not None:
        start = sweep.seeds[0] if sweep.seeds else 1
        sweep.seeds = list(range(start, start + args.seeds))
        sweep.seeds_mark = sweep.seeds_mark or Mark(f"--seeds {args.seeds}")
    sweep.engine = args.engine or sweep.engine
    sweep.baseline_dir = args.baseline or sweep.baseline_dir
    if args.baseline:
        sweep.baseline_mark = None


def resources(sweep, args):
    cores = os.cpu_count() or 1
    job_count = args.jobs or sweep.jobs or cores
    threads = args.threads or sweep.threads or max(1, cores // job_count)
    return job_count, threads


def finish(out_dir, state, baseline_dir):
    """Aggregates the runs into every output file; returns the exit status."""
    jobs.ingest_joblog(out_dir)
    rows = aggregate.collect(out_dir, state)
    axes = state["axes"]
    summary = aggregate.summarise(rows, axes)
    aggregate_failures = aggregate.aggregate_failures(summary, state)
    comparison, regressions = None, {}
    if baseline_dir:
        comparison, regressions = baseline.compare(rows, baseline.load(baseline_dir),
                                                   state["tolerance"])
        baseline.write(os.path.join(out_dir, "baseline.csv"), comparison)
    atomic.write_csv(os.path.join(out_dir, "runs.csv"), aggregate.runs_columns(axes), rows)
    atomic.write_csv(os.path.join(out_dir, "summary.csv"), aggregate.summary_columns(axes), summary)
    junit.write(os.path.join(out_dir, "junit.xml"), state["name"], rows, regressions,
                aggregate_failures)
    report.write(out_dir, state, rows, summary, aggregate_failures, regressions, comparison)
    return print_outcome(out_dir, rows, aggregate_failures, regressions)


def print_outcome(out_dir, rows, aggregate_failures, regressions):
    counts = {s: sum(1 for r in rows if r["status"] == s)
              for s in ("pass", "bound_failed", "failed")}
    for row in rows:
        if row["status"] != "pass":
            why = row["failed_bounds"] or f"exit status {row['exit_status']}"
            print(f"{row['status']}: {row['id']}: {why}\n  rerun: {row['command']}",
                  file=sys.stderr)
    print(f"sweep: {counts['pass']} passed, {counts['bound_failed']} failed a bound, "
          f"{counts['failed']} failed to run, {len(aggregate_failures)} aggregate bounds broken, "
          f"{sum(map(len, regressions.values()))} regressions")
    print(f"report: {os.path.join(out_dir, 'report.html')}")
    bad = counts["bound_failed"] or counts["failed"] or aggregate_failures or regressions
    return EXIT_FAILED if bad else EXIT_OK


def collect(args):
    state = jobs.read_json(os.path.join(args.collect, "sweep.json"))
    if state is None:
        raise SweepError(f"--collect {args.collect}: no sweep.json (not a sweep's folder)")
    checks.check_baseline(args.baseline, None, "baseline.dir")
    return finish(args.collect, state, args.baseline)


def run_sweep(args):
    root = repo_root()
    jointsim = os.path.abspath(args.jointsim) if args.jointsim else default_jointsim(root)
    sweep = load_target(args.target, root)
    apply_cli(sweep, args)
    runs = expand(sweep)
    job_count, threads = resources(sweep, args)
    out_dir = os.path.abspath(args.out or os.path.join("out", "sweeps", sweep.name))
    checks.check_baseline(sweep.baseline_dir, sweep.baseline_mark, "baseline.dir")
    checks.check_out_dir(out_dir, sweep.name)
    checks.validate_all(jointsim, runs, sweep, workers=min(2, job_count))
    if args.dry_run:
        for run in runs:
            print(run_line(jointsim, run, jobs.run_dir(out_dir, run.id), threads))
        return EXIT_OK
    pending = jobs.prepare(sweep, runs, jointsim, out_dir, threads)
    print(f"sweep {sweep.name}: {len(runs)} runs, {len(pending)} to run "
          f"({len(runs) - len(pending)} finished), engine {sweep.engine}, {job_count} jobs x "
          f"{threads} threads, into {out_dir}")
    if sweep.engine == "slurm":
        max_parallel = args.max_parallel or sweep.slurm_max_parallel or job_count
        job_id = engine_slurm.run(out_dir, pending, sweep.name, threads, max_parallel,
                                  sweep.slurm_partition, root, wait=not args.no_wait)
        if args.no_wait:
            print(f"submitted: {job_id}; aggregate with scripts/sweep --collect {out_dir}")
            return EXIT_OK
    else:
        engine_local.run(out_dir, pending, job_count)
    return finish(out_dir, jobs.read_json(os.path.join(out_dir, "sweep.json")), sweep.baseline_dir)


def interrupted(signum, frame):
    raise KeyboardInterrupt  # the engine stops its runs (parallel kills its jobs) and exits


def main(argv=None):
    signal.signal(signal.SIGTERM, interrupted)
    try:
        args = parse_args(sys.argv[1:] if argv is None else argv)
        return collect(args) if args.collect else run_sweep(args)
    except SweepError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("sweep: interrupted; run the same command again to resume", file=sys.stderr)
        return 130
