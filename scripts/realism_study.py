#!/usr/bin/python3
"""The sensor-realism studies' tables and figures (issue 14) from a sweep's output folder.

  scripts/realism_study.py weather OUT [--figures DIR]   # scenarios/studies/weather.yaml
  scripts/realism_study.py speed OUT [--figures DIR]     # scenarios/studies/deskew_speed.yaml

Reads OUT/runs.csv and every run's metrics.json, groups the runs by condition (every axis but
the seed) and prints markdown: per condition the mean over its seeds (± the standard deviation
where there are several) of Table II's R=20, R=15 and Dyn. R=20 rows (recall, precision, mIoU,
E_θ, E_v), the weather echoes and the filter's point precision / recall, and the driving
(phantom and missed blocking ticks as a share of ticks, ego collisions summed, min gap the
smallest, following distance mean). With --figures: weather_recall_miou.png (recall and mIoU
against fog visibility and rain rate) or speed_yaw_miou.png (E_θ and mIoU against the ego's
speed with the spin off, on, and on with de-skew).
"""

import argparse
import csv
import json
import math
import os
import sys

ROWS = (("r20", "R=20"), ("r15", "R=15"), ("dyn_r20", "Dyn. R=20"))
FOG = "lidar.weather.fog_visibility_m"
RAIN = "lidar.weather.rain_mm_per_h"
SPIN = "lidar.motion_distortion"
DESKEW = "perception.deskew"
FILTER = "perception.weather_filter.enabled"
SPEED = "ego.speed_factor"


def load_runs(out):
    """(axes, [(row of runs.csv, metrics.json)]) of the runs that finished."""
    path = os.path.join(out, "runs.csv")
    if not os.path.isfile(path):
        sys.exit(f"realism_study: {path}: no runs.csv (run scripts/sweep first)")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        fields = reader.fieldnames
    axes = fields[fields.index("scenario") + 1:fields.index("seed")]
    runs = []
    for row in rows:
        metrics = os.path.join(out, "runs", row["id"], "metrics.json")
        if row["status"] == "failed" or not os.path.isfile(metrics):
            print(f"realism_study: {row['id']}: failed, left out", file=sys.stderr)
            continue
        with open(metrics) as m:
            runs.append((row, json.load(m)))
    return axes, runs


def get(metrics, dotted):
    value = metrics
    for part in dotted.split("."):
        if not isinstance(value, dict) or value.get(part) is None:
            return None
        value = value[part]
    return float(value)


def group(axes, runs):
    """Conditions in first-run order: (axis values, [metrics of each seed])."""
    groups = {}
    for row, metrics in runs:
        groups.setdefault(tuple(row[a] for a in axes), []).append(metrics)
    return list(groups.items())


def mean_std(values):
    values = [v for v in values if v is not None]
    if not values:
        return None, None
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, None
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))


def cell(values, digits=3):
    mean, std = mean_std(values)
    if mean is None:
        return "—"
    return f"{mean:.{digits}f}" if std is None else f"{mean:.{digits}f} ± {std:.{digits}f}"


def share_of_ticks(metrics, key):
    ticks = get(metrics, "ticks")
    value = get(metrics, key)
    return None if not ticks or value is None else 100.0 * value / ticks


def is_off(v, key):
    """A boolean axis's value in runs.csv (false / False) is off."""
    return str(v.get(key, "")).lower() == "false"


def condition_name(values):
    v = dict(values)
    if is_off(v, SPIN):
        return "spin off"
    if is_off(v, DESKEW):
        return "spin, no de-skew"
    parts = []
    if float(v.get(FOG, 0) or 0) > 0:
        parts.append(f"fog {float(v[FOG]):g} m")
    if float(v.get(RAIN, 0) or 0) > 0:
        parts.append(f"rain {float(v[RAIN]):g} mm/h")
    weather = FOG in v or RAIN in v
    name = ", ".join(parts) or ("clear (spin, de-skew)" if weather else "spin, de-skew")
    if is_off(v, FILTER):
        name += ", no filter"
    return name


def print_tables(named, label_axis):
    print(f"| {label_axis} | seeds | " + " | ".join(
        f"{name} recall | {name} precision | {name} mIoU | {name} E_θ (°) | {name} E_v (m/s)"
        for _, name in ROWS) + " |")
    print("|" + "---|" * (2 + 5 * len(ROWS)))
    for name, members in named:
        cells = []
        for row, _ in ROWS:
            base = f"detection.by_row.{row}."
            cells += [cell([get(m, base + "recall") for m in members]),
                      cell([get(m, base + "precision") for m in members]),
                      cell([get(m, base + "miou") for m in members]),
                      cell([get(m, base + "yaw_err_deg_mean") for m in members], 2),
                      cell([get(m, base + "speed_err_mean") for m in members], 2)]
        print(f"| {name} | {len(members)} | " + " | ".join(cells) + " |")
    print()
    print(f"| {label_axis} | weather points / frame | filter precision | filter recall "
          "| phantom blocking (% ticks) | missed blocking (% ticks) | ego collisions (sum) "
          "| min gap (m, least) | following distance mean (m) | ego mean speed (m/s) |")
    print("|" + "---|" * 10)
    for name, members in named:
        gaps = [get(m, "safety.min_gap_m") for m in members]
        gaps = [g for g in gaps if g is not None]
        collisions = sum(int(get(m, "collisions.ego_total") or 0) for m in members)
        least_gap = f"{min(gaps):.2f}" if gaps else "—"
        print(f"| {name} | {cell([get(m, 'detection.weather.points_per_frame') for m in members], 0)} "
              f"| {cell([get(m, 'detection.weather.filter_precision') for m in members])} "
              f"| {cell([get(m, 'detection.weather.filter_recall') for m in members])} "
              f"| {cell([share_of_ticks(m, 'safety.phantom_blocking_ticks') for m in members], 2)} "
              f"| {cell([share_of_ticks(m, 'safety.missed_blocking_ticks') for m in members], 2)} "
              f"| {collisions} | {least_gap} "
              f"| {cell([get(m, 'following_distance.mean_m') for m in members], 1)} "
              f"| {cell([get(m, 'ego.mean_speed_mps') for m in members], 2)} |")


def plot_series(ax, xs, groups, key, label, style, scale=1.0):
    points = []
    for x, members in zip(xs, groups):
        mean, std = mean_std([get(m, key) for m in members])
        if mean is not None:
            points.append((x, mean * scale, (std or 0.0) * scale))
    if points:
        ax.errorbar([p[0] for p in points], [p[1] for p in points], yerr=[p[2] for p in points],
                    fmt=style, capsize=3, label=label)


def weather_figure(conditions, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def pick(predicate):
        return [(dict(v), m) for v, m in conditions if predicate(dict(v))]

    spin_on = lambda v: not is_off(v, SPIN) and not is_off(v, DESKEW)
    filtered = lambda v: not is_off(v, FILTER)
    clear = pick(lambda v: spin_on(v) and filtered(v) and float(v[FOG]) == 0
                 and float(v[RAIN]) == 0)
    fog = sorted(pick(lambda v: spin_on(v) and filtered(v) and float(v[FOG]) > 0
                      and float(v[RAIN]) == 0), key=lambda c: float(c[0][FOG]))
    rain = sorted(pick(lambda v: spin_on(v) and filtered(v) and float(v[FOG]) == 0
                       and float(v[RAIN]) > 0), key=lambda c: float(c[0][RAIN]))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    clear_x = 400.0  # clear air drawn right of the densest-to-lightest fog
    for ax, cases, x_of, title, xlabel in (
            (axes[0], fog + clear, lambda v: float(v[FOG]) if float(v[FOG]) > 0 else clear_x,
             "fog (clear air drawn at 400 m)", "meteorological visibility V (m)"),
            (axes[1], clear + rain, lambda v: float(v[RAIN]), "rain", "rain rate (mm/h)")):
        xs = [x_of(v) for v, _ in cases]
        members = [m for _, m in cases]
        for row, name, style in (("r20", "R=20", "o-"), ("r15", "R=15", "s-")):
            plot_series(ax, xs, members, f"detection.by_row.{row}.recall", f"recall {name}", style)
            plot_series(ax, xs, members, f"detection.by_row.{row}.miou", f"mIoU {name}",
                        style.replace("-", "--"))
        ax.set_title(title)
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("mean over seeds (± std)")
    axes[0].set_ylim(0.0, 1.05)
    axes[1].legend(loc="lower left", fontsize=8)
    fig.suptitle("Table II rows in fog and rain (town01, 50 NPCs, lidar perception with "
                 "the weather filter)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def speed_figure(conditions, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    variants = (("spin off", lambda v: is_off(v, SPIN), "o-"),
                ("spin, no de-skew", lambda v: not is_off(v, SPIN) and is_off(v, DESKEW), "s-"),
                ("spin, de-skew", lambda v: not is_off(v, SPIN) and not is_off(v, DESKEW), "^-"))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, predicate, style in variants:
        cases = sorted(((dict(v), m) for v, m in conditions if predicate(dict(v))),
                       key=lambda c: float(c[0][SPEED]))
        xs = [mean_std([get(m, "ego.mean_speed_mps") for m in ms])[0] for _, ms in cases]
        members = [ms for _, ms in cases]
        plot_series(axes[0], xs, members, "detection.by_row.r20.yaw_err_deg_mean",
                    f"{label}", style)
        plot_series(axes[1], xs, members, "detection.by_row.r20.miou", f"{label}", style)
    axes[0].set_ylabel("E_θ, R=20 row (deg)")
    axes[1].set_ylabel("mIoU, R=20 row")
    for ax in axes:
        ax.set_xlabel("ego mean speed (m/s)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("The spinning sensor against the ego's speed (town01, 50 NPCs; mean over "
                 "seeds ± std)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("study", choices=("weather", "speed"))
    parser.add_argument("out", help="the sweep's output folder")
    parser.add_argument("--figures", metavar="DIR", help="write the figure here")
    args = parser.parse_args()
    axes, runs = load_runs(args.out)
    keyed = [(tuple(zip(axes, v)), m) for v, m in group(axes, runs)]
    weather = args.study == "weather"
    named = [(condition_name(k) if weather
              else f"{condition_name(k)}, speed factor {dict(k)[SPEED]}", m) for k, m in keyed]
    print_tables(named, "condition")
    if args.figures:
        os.makedirs(args.figures, exist_ok=True)
        if weather:
            weather_figure(keyed, os.path.join(args.figures, "weather_recall_miou.png"))
        else:
            speed_figure(keyed, os.path.join(args.figures, "speed_yaw_miou.png"))


if __name__ == "__main__":
    main()
