"""The runs' outputs merged: one row per run (runs.csv), one per grid point (summary.csv).

summary.csv gives, per figure over a point's seeds, the mean, the sample standard deviation,
the 95 % confidence interval of the mean, mean +- t(0.975, n - 1) s / sqrt(n), min and max.
"""

import math
import os
import re

from batch import figures, jobs

STATS = ("mean", "std", "ci95_low", "ci95_high", "min", "max")
FAIL_ROW = re.compile(r"^\| (\S+) \| (\S+) \| (\S+) \| (\S+) \| \*\*FAIL\*\* \|$")


def t_quantile_975(dof):
    from scipy.stats import t  # Debian python3-scipy
    return float(t.ppf(0.975, dof))


def stats(values):
    """mean, std, 95 % t interval, min, max of the non-missing values (None when none)."""
    values = [v for v in values if v is not None and math.isfinite(v)]
    n = len(values)
    if n == 0:
        return {"n": 0, **{s: None for s in STATS}}
    mean = sum(values) / n
    std = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else None
    half = t_quantile_975(n - 1) * std / math.sqrt(n) if n > 1 else None
    return {"n": n, "mean": mean, "std": std,
            "ci95_low": None if half is None else mean - half,
            "ci95_high": None if half is None else mean + half,
            "min": min(values), "max": max(values)}


def failed_bounds(report_md):
    """The **FAIL** rows of a run's report.md Expectations table: 'figure = value (min, max)'."""
    try:
        with open(report_md, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError:
        return []
    return [f"{m[1]} = {m[4]} (min {m[2]}, max {m[3]})"
            for m in (FAIL_ROW.match(line) for line in lines) if m]


def run_row(out_dir, state_run, axes):
    directory = jobs.run_dir(out_dir, state_run["id"])
    metrics = jobs.read_json(os.path.join(directory, "metrics.json"))
    timings = jobs.read_json(os.path.join(directory, "timings.json")) or {}
    record = jobs.read_json(os.path.join(directory, "exit.json")) or {}
    bounds = failed_bounds(os.path.join(directory, "report.md")) if metrics else []
    exit_status = record.get("exit", (1 if bounds else 0) if metrics else None)
    status = "failed"
    if metrics is not None and exit_status in jobs.FINISHED_EXITS:
        status = "pass" if exit_status == 0 else "bound_failed"
    row = {"id": state_run["id"], "scenario": os.path.basename(state_run["scenario"]),
           **{a: state_run["axes"].get(a) for a in axes},
           "seed": (metrics or {}).get("seed") if state_run["seed"] is None else state_run["seed"],
           "exit_status": exit_status, "status": status,
           "state_hash": (metrics or {}).get("state_hash"), "wall_s": record.get("wall_s"),
           "failed_bounds": "; ".join(bounds), "command": state_run["line"]}
    for figure in figures.HEADLINE:
        row[figure.key] = figures.lookup(metrics or {}, timings, figure.key)
    return row


def runs_columns(axes):
    return (["id", "scenario", *axes, "seed", "exit_status", "status", "state_hash", "wall_s"]
            + [f.key for f in figures.HEADLINE] + ["failed_bounds"])


def collect(out_dir, state):
    return [run_row(out_dir, r, state["axes"]) for r in state["runs"]]


def point_key(row, axes):
    return (row["scenario"],) + tuple(repr(row[a]) for a in axes)


def summarise(rows, axes):
    """One dict per grid point, in first-run order: scenario, axes, n, <figure>.<stat>."""
    groups = {}
    for row in rows:
        groups.setdefault(point_key(row, axes), []).append(row)
    summary = []
    for members in groups.values():
        ok = [r for r in members if r["status"] != "failed"]
        out = {"scenario": members[0]["scenario"], **{a: members[0][a] for a in axes},
               "runs": len(members), "failed_runs": len(members) - len(ok)}
        for figure in figures.HEADLINE:
            figure_stats = stats([r[figure.key] for r in ok])
            out[f"{figure.key}.n"] = figure_stats.pop("n")
            out.update({f"{figure.key}.{s}": v for s, v in figure_stats.items()})
        summary.append(out)
    return summary


def summary_columns(axes):
    columns = ["scenario", *axes, "runs", "failed_runs"]
    for figure in figures.HEADLINE:
        columns += [f"{figure.key}.{s}" for s in ("n",) + STATS]
    return columns


def aggregate_failures(summary, state):
    """Broken aggregate bounds: (point label, figure, bound, bound value, actual value)."""
    failures = []
    for point in summary:
        label = point_label(point, state["axes"])
        for figure, bound, limit in state["aggregate"]:
            stat, side = bound.rsplit("_", 1)
            value = point.get(f"{figure}.{stat}")
            broken = value is None or (value < limit if side == "min" else value > limit)
            if broken:
                failures.append((label, figure, bound, limit, value))
    return failures


def point_label(point, axes):
    parts = [f"{a.rsplit('.', 1)[-1]}={point[a]}" for a in axes]
    return ",".join([point["scenario"]] + parts) if parts else point["scenario"]
