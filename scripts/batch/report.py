"""report.html and its PNGs for a sweep (matplotlib, Debian python3-matplotlib), on the page
templates of the run report (scripts/reporting/page.py: the same style sheet, print included).

Per axis, one PNG with every plotted headline figure against that axis: mean +- 95 % CI bands
over the seeds, one line per value of the other axes. Tables: per scenario verdicts (a suite),
grid points, broken bounds, failed runs with the command that reruns each, baseline changes.
"""

import os

from batch import atomic, figures
from batch.aggregate import point_label
from reporting import page

COLUMNS_PER_ROW = 4
TABLE_FIGURES = ("collisions.ego_total", "safety.min_gap_m", "ttc.min_s",
                 "following_distance.mean_m", "detection.by_row.r20.recall",
                 "detection.by_row.r20.miou")


def axis_png_name(axis):
    return "axis_" + axis.replace(".", "_") + ".png"


def sort_key(value):
    return (0, float(value), "") if isinstance(value, (int, float)) else (1, 0.0, str(value))


def nan_if_none(value):
    return float("nan") if value is None else value


def plot_axis(out_dir, summary, axes, axis):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    others = [a for a in axes if a != axis]
    plotted = figures.PLOTTED
    rows = -(-len(plotted) // COLUMNS_PER_ROW)
    fig, grid = plt.subplots(rows, COLUMNS_PER_ROW, figsize=(4 * COLUMNS_PER_ROW, 3 * rows),
                             squeeze=False)
    xs = sorted({p[axis] for p in summary}, key=sort_key)
    numeric = all(isinstance(x, (int, float)) for x in xs)
    lines = {}
    for point in summary:
        label = ", ".join(f"{o.rsplit('.', 1)[-1]}={point[o]}" for o in others)
        if len({p["scenario"] for p in summary}) > 1:
            label = f"{point['scenario']} {label}".strip()
        lines.setdefault(label, []).append(point)
    for index, figure in enumerate(plotted):
        ax = grid[index // COLUMNS_PER_ROW][index % COLUMNS_PER_ROW]
        for label, points in lines.items():
            points = sorted(points, key=lambda p: sort_key(p[axis]))
            x = [p[axis] if numeric else xs.index(p[axis]) for p in points]
            mean = [p[f"{figure.key}.mean"] for p in points]
            if all(m is None for m in mean):
                continue
            low = [nan_if_none(p[f"{figure.key}.ci95_low"]) for p in points]
            high = [nan_if_none(p[f"{figure.key}.ci95_high"]) for p in points]
            mean = [nan_if_none(m) for m in mean]
            (line,) = ax.plot(x, mean, marker="o", label=label or None)
            ax.fill_between(x, low, high, color=line.get_color(), alpha=0.2)
        ax.set_title(figure.label, fontsize=9)
        ax.set_xlabel(axis, fontsize=8)
        if not numeric:
            ax.set_xticks(range(len(xs)), [str(x) for x in xs], fontsize=7)
        ax.tick_params(labelsize=7)
    for index in range(len(plotted), rows * COLUMNS_PER_ROW):
        grid[index // COLUMNS_PER_ROW][index % COLUMNS_PER_ROW].axis("off")
    handles, labels = grid[0][0].get_legend_handles_labels()
    if any(labels):
        fig.legend(handles, labels, loc="upper right", fontsize=8)
    fig.suptitle(f"headline figures against {axis} (mean ± 95 % CI over seeds)")
    fig.tight_layout(rect=(0, 0, 0.9 if any(labels) else 1, 0.97))
    path = os.path.join(out_dir, axis_png_name(axis))
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=80)
    plt.close(fig)
    os.replace(tmp, path)


table = page.simple_table
esc = page.esc


def number(value):
    return "–" if value is None else f"{value:.4g}"


def mean_ci(point, key):
    mean, low, high = (point.get(f"{key}.{s}") for s in ("mean", "ci95_low", "ci95_high"))
    if mean is None:
        return "–"
    return number(mean) if low is None else f"{number(mean)} [{number(low)}, {number(high)}]"


def suite_table(rows):
    by_scenario = {}
    for row in rows:
        by_scenario.setdefault(row["scenario"], []).append(row)
    out = []
    for scenario, members in by_scenario.items():
        counts = {s: sum(1 for r in members if r["status"] == s)
                  for s in ("pass", "bound_failed", "failed")}
        verdict = "pass" if counts["pass"] == len(members) else "<b>FAIL</b>"
        out.append([esc(scenario), len(members), counts["pass"], counts["bound_failed"],
                    counts["failed"], verdict])
    return table(["scenario", "runs", "pass", "bound failed", "failed", "verdict"], out)


def points_table(summary, axes):
    headers = ["point", "runs"] + [figures.BY_KEY[k].label for k in TABLE_FIGURES]
    rows = [[esc(point_label(p, axes)), p["runs"]] + [mean_ci(p, k) for k in TABLE_FIGURES]
            for p in summary]
    return table(headers, rows)


def problems_section(rows, aggregate_failures, regressions):
    parts = []
    bounds = [[esc(r["id"]), esc(r["failed_bounds"] or "see report.md"),
               f"<code>{esc(r['command'])}</code>"] for r in rows if r["status"] == "bound_failed"]
    if bounds:
        parts.append("<h2>Failed bounds</h2>" + table(["run", "bounds", "rerun"], bounds))
    if aggregate_failures:
        parts.append("<h2>Failed aggregate bounds</h2>" + table(
            ["point", "figure", "bound", "limit", "value"],
            [[esc(a), esc(b), esc(c), number(d), number(e)]
             for a, b, c, d, e in aggregate_failures]))
    failed = [[esc(r["id"]), esc(r["exit_status"]), f"<code>{esc(r['command'])}</code>"]
              for r in rows if r["status"] == "failed"]
    if failed:
        parts.append("<h2>Failed runs</h2>" + table(["run", "exit status", "rerun"], failed))
    if regressions:
        parts.append("<h2>Regressions against the baseline</h2>" + table(
            ["run", "regression"],
            [[esc(i), esc(r.describe())] for i, regs in regressions.items() for r in regs]))
    return "".join(parts) or "<p>Every bound holds and every run finished.</p>"


def baseline_section(comparison):
    if comparison is None:
        return ""
    counts = {}
    for entry in comparison:
        counts[entry["verdict"]] = counts.get(entry["verdict"], 0) + 1
    text = ", ".join(f"{v}: {n}" for v, n in sorted(counts.items()))
    return f"<h2>Baseline</h2><p>{esc(text)} (baseline.csv has every figure's change)</p>"


def write(out_dir, state, rows, summary, aggregate_failures, regressions, comparison):
    axes = state["axes"]
    for axis in axes:
        plot_axis(out_dir, summary, axes, axis)
    done = sum(1 for r in rows if r["status"] != "failed")
    body = [f"<h1>Sweep {esc(state['name'])}</h1>",
            f"<p>{len(rows)} runs, {done} finished; sweep file {esc(state['file'])}</p>"]
    if state["suite"]:
        body.append("<h2>Scenarios</h2>" + suite_table(rows))
    body.append(problems_section(rows, aggregate_failures, regressions))
    body.append(baseline_section(comparison))
    body.append("<h2>Grid points (mean [95 % CI])</h2>" + points_table(summary, axes))
    body += [f"<h2>Against {esc(a)}</h2>" + page.figure(axis_png_name(a), f"against {a}")
             for a in axes]
    atomic.write_text(os.path.join(out_dir, "report.html"),
                      page.document(f"Sweep {state['name']}", "\n".join(body)))
