"""The PNG figures of a run report (matplotlib, Debian python3-matplotlib): following-distance
histogram, speed / lead speed / gap over time, speed-case timeline, stage means stacked, each
stage's time per tick, detection quality against range. Each takes the loaded runs (report.py
load_run) and the pyplot module, so importing this file needs only the standard library.
"""

import math
import os

from reporting.tables import dig

FIGURES = ("following_hist.png", "timeseries.png", "speed_cases.png",
           "stage_times.png", "detection_range.png", "stage_ticks.png")
CASE_COLOURS = {"free": "tab:green", "following": "tab:blue",
                "obstacle": "tab:orange", "stop": "tab:red"}
RANGE_BIN_M = 5.0
RANGE_MAX_M = 50.0
SMOOTH_TICKS = 20  # stage_ticks.png: 1 s running mean at 20 Hz


def num(text):
    """Float from a CSV field, None when empty or not a number."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def fig_following_hist(plt, runs, path):
    fig, ax = plt.subplots(figsize=(7, 4))
    width = 0.8 / len(runs)
    for i, run in enumerate(runs):
        counts = dig(run["metrics"], "following_distance", "histogram_1m") or []
        xs = [b + 0.1 + width * (i + 0.5) for b in range(len(counts))]
        ax.bar(xs, counts, width=width, label=run["label"], color=f"C{i}")
    ax.set_xlabel("following distance (m), 1 m bins")
    ax.set_ylabel("ticks")
    ax.set_title("Following-distance distribution")
    ax.legend(fontsize="small")
    save(fig, path)


def trace_series(trace, column):
    xs, ys = [], []
    for row in trace or []:
        t, v = num(row.get("time_s")), num(row.get(column))
        if t is not None:
            xs.append(t)
            ys.append(v if v is not None else math.nan)
    return xs, ys


def fig_timeseries(plt, runs, path):
    panels = (("ego_speed_mps", "ego speed (m/s)"),
              ("lead_speed_mps", "lead speed (m/s)"),
              ("following_distance_m", "following distance (m)"))
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 7), sharex=True)
    for ax, (column, ylabel) in zip(axes, panels):
        for i, run in enumerate(runs):
            xs, ys = trace_series(run["trace"], column)
            ax.plot(xs, ys, color=f"C{i}", linewidth=0.9, label=run["label"])
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize="small")
    axes[-1].set_xlabel("time (s)")
    save(fig, path)


def case_spans(trace):
    """[(case, start_s, duration_s)] for runs of equal speed_case."""
    spans, prev_t = [], 0.0
    for row in trace or []:
        t, case = num(row.get("time_s")), row.get("speed_case") or "?"
        if t is None:
            continue
        if spans and spans[-1][0] == case:
            spans[-1][2] = t - spans[-1][1]
        else:
            spans.append([case, prev_t, t - prev_t])
        prev_t = t
    return spans


def fig_speed_cases(plt, runs, path):
    fig, ax = plt.subplots(figsize=(8, 1 + 0.6 * len(runs)))
    seen = {}
    for i, run in enumerate(runs):
        for case, start, dur in case_spans(run["trace"]):
            colour = CASE_COLOURS.get(case, "tab:gray")
            bar = ax.broken_barh([(start, dur)], (i - 0.4, 0.8), color=colour)
            seen.setdefault(case, bar)
    ax.set_yticks(range(len(runs)), [r["label"] for r in runs],
                  fontsize="small")
    ax.set_xlabel("time (s)")
    ax.set_title("Speed-planning case over time")
    if seen:
        ax.legend(list(seen.values()), list(seen.keys()), fontsize="small",
                  loc="upper left", bbox_to_anchor=(1.0, 1.0))
    save(fig, path)


def top_level_stages(runs):
    names = []
    for run in runs:
        for name in dig(run["timings"], "stages") or {}:
            if "." not in name and name != "tick" and name not in names:
                names.append(name)
    return names


def fig_stage_times(plt, runs, path):
    fig, ax = plt.subplots(figsize=(max(4, 2 + 1.5 * len(runs)), 5))
    bottoms = [0.0] * len(runs)
    for j, name in enumerate(top_level_stages(runs)):
        means = [dig(r["timings"], "stages", name, "mean_ms") or 0.0
                 for r in runs]
        ax.bar(range(len(runs)), means, bottom=bottoms, label=name,
               color=f"C{j % 10}", hatch="//" if j >= 10 else None)
        bottoms = [b + m for b, m in zip(bottoms, means)]
    ax.set_xticks(range(len(runs)), [r["label"] for r in runs],
                  fontsize="small", rotation=10)
    ax.set_ylabel("mean time per tick (ms)")
    ax.set_title("Stage times (means, stacked)")
    ax.legend(fontsize="x-small", loc="upper left", bbox_to_anchor=(1.0, 1.0))
    save(fig, path)


def running_mean(values, window):
    """Mean of the last `window` finite values at each point (None: none)."""
    out, acc, kept = [], 0.0, []
    for v in values:
        kept.append(v)
        if v is not None:
            acc += v
        if len(kept) > window:
            old = kept.pop(0)
            if old is not None:
                acc -= old
        n = sum(1 for k in kept if k is not None)
        out.append(acc / n if n else None)
    return out


def fig_stage_ticks(plt, runs, path):
    """Per-stage time per tick over the run, one panel per run, log scale:
    every tick faint, the 1 s running mean solid."""
    tick_runs = [r for r in runs if r["tick_timings"]]
    stages = top_level_stages(runs) + ["tick"]
    fig, axes = plt.subplots(len(tick_runs), 1, squeeze=False, sharex=True,
                             figsize=(11, 3.2 * len(tick_runs) + 0.8))
    for ax, run in zip(axes[:, 0], tick_runs):
        rows = run["tick_timings"]
        t = [num(r.get("time_s")) for r in rows]
        for j, name in enumerate(stages):
            if name not in rows[0]:
                continue
            ys = [num(r.get(name)) for r in rows]
            colour = "black" if name == "tick" else f"C{j % 10}"
            raw = [y if y is not None and y > 0 else math.nan for y in ys]
            ax.plot(t, raw, lw=0.4, alpha=0.25, color=colour)
            smooth = [y if y is not None and y > 0 else math.nan
                      for y in running_mean(ys, SMOOTH_TICKS)]
            ax.plot(t, smooth, lw=1.2, color=colour, label=name)
        ax.set_yscale("log")
        ax.set_ylabel("ms per tick")
        ax.set_title(run["label"], fontsize="small")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize="x-small", loc="upper left",
                  bbox_to_anchor=(1.0, 1.0))
    axes[-1, 0].set_xlabel("simulated time (s)")
    fig.suptitle("Time per tick of each stage (faint: every tick; "
                 "solid: 1 s running mean)")
    save(fig, path)


def range_bins(detections):
    """Per 5 m bin to 50 m: recall, mIoU, mean |E_theta|, mean |E_v|.

    Ground-truth rows are those with a gt_id; rows with visible == 0 are
    left out. A ground-truth row is a hit when it has a pred_id.
    """
    n = int(RANGE_MAX_M / RANGE_BIN_M)
    acc = [{"gt": 0, "tp": 0, "iou": [], "yaw": [], "spd": []}
           for _ in range(n)]
    for row in detections:
        rng = num(row.get("range_m"))
        if not row.get("gt_id") or rng is None or not 0 <= rng < RANGE_MAX_M:
            continue
        if (row.get("visible") or "").strip() in ("0", "false", "False"):
            continue
        a = acc[int(rng // RANGE_BIN_M)]
        a["gt"] += 1
        if row.get("pred_id"):
            a["tp"] += 1
            for key, col in (("iou", "iou"), ("yaw", "yaw_err_deg"),
                             ("spd", "speed_err_mps")):
                v = num(row.get(col))
                if v is not None:
                    a[key].append(abs(v) if key != "iou" else v)
    return [summarise_bin(i, a) for i, a in enumerate(acc)]


def mean(values):
    return sum(values) / len(values) if values else None


def summarise_bin(i, a):
    return {"lo": i * RANGE_BIN_M, "hi": (i + 1) * RANGE_BIN_M, "gt": a["gt"],
            "recall": a["tp"] / a["gt"] if a["gt"] else None,
            "miou": mean(a["iou"]), "yaw": mean(a["yaw"]),
            "spd": mean(a["spd"])}


def plot_bins(ax, bins, key, label, colour, style):
    xs = [(b["lo"] + b["hi"]) / 2 for b in bins]
    ys = [b[key] if b[key] is not None else math.nan for b in bins]
    ax.plot(xs, ys, style, color=colour, label=label)


def fig_detection_range(plt, det_runs, path):
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    ax2b = ax2.twinx()
    for i, (run, bins) in enumerate(det_runs):
        c, lab = f"C{i}", run["label"]
        plot_bins(ax1, bins, "recall", f"recall {lab}", c, "o-")
        plot_bins(ax1, bins, "miou", f"mIoU {lab}", c, "s--")
        plot_bins(ax2, bins, "yaw", f"E_θ {lab}", c, "o-")
        plot_bins(ax2b, bins, "spd", f"E_v {lab}", c, "s--")
    ax1.set_ylim(0, 1.05)
    ax1.set_ylabel("recall (o-), mIoU (s--)")
    ax2.set_ylabel("E_θ (deg, o-)")
    ax2b.set_ylabel("E_v (m/s, s--)")
    for ax in (ax1, ax2):
        ax.set_xlabel(f"range (m), {RANGE_BIN_M:g} m bins")
        ax.set_xlim(0, RANGE_MAX_M)
        ax.grid(alpha=0.3)
    ax1.legend(fontsize="x-small")
    fig.suptitle("Detection quality against range")
    save(fig, path)


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=100, metadata={"Software": None})
    fig.clf()
    import matplotlib.pyplot as plt
    plt.close(fig)


def make_figures(plt, runs, dest):
    """Write the figures; return {file name: note} for skipped ones."""
    skipped = {}
    fig_following_hist(plt, runs, os.path.join(dest, FIGURES[0]))
    fig_timeseries(plt, runs, os.path.join(dest, FIGURES[1]))
    fig_speed_cases(plt, runs, os.path.join(dest, FIGURES[2]))
    fig_stage_times(plt, runs, os.path.join(dest, FIGURES[3]))
    det_runs = [(r, range_bins(r["detections"])) for r in runs
                if r["detections"]]
    optional = ((FIGURES[4], bool(det_runs), "no detections.csv in any run",
                 lambda target: fig_detection_range(plt, det_runs, target)),
                (FIGURES[5], any(r["tick_timings"] for r in runs),
                 "no timings.csv in any run (written with output.trace)",
                 lambda target: fig_stage_ticks(plt, runs, target)))
    for name, present, note, draw in optional:
        target = os.path.join(dest, name)
        if present:
            draw(target)
        else:
            skipped[name] = note
            if os.path.exists(target):
                os.remove(target)  # do not embed a stale figure
    return skipped


