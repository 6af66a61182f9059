"""The headline figures of a run: which metrics.json / timings.json values a batch reports.

Each figure is a dotted path into metrics.json (or `timings.` + a path into timings.json), the
direction that is better (for baseline regressions) and a default baseline tolerance.
"""

from dataclasses import dataclass


@dataclass(frozen=True)
class Figure:
    key: str               # metrics.json path, or timings.<path> into timings.json
    label: str             # short name for plots and tables
    better: str            # "higher" | "lower" | "" (not compared with a baseline)
    tolerance: float = 0.0  # default absolute change allowed in the bad direction


def _table2(row, name):
    return (
        Figure(f"detection.by_row.{row}.recall", f"recall {name}", "higher", 0.02),
        Figure(f"detection.by_row.{row}.precision", f"precision {name}", "higher", 0.02),
        Figure(f"detection.by_row.{row}.miou", f"mIoU {name}", "higher", 0.02),
        Figure(f"detection.by_row.{row}.yaw_err_deg_mean", f"E_θ {name} (deg)", "lower", 0.5),
        Figure(f"detection.by_row.{row}.speed_err_mean", f"E_v {name} (m/s)", "lower", 0.1),
    )


HEADLINE = (
    Figure("collisions.ego_total", "ego collisions", "lower", 0.0),
    Figure("safety.min_gap_m", "min gap (m)", "higher", 0.5),
    Figure("ttc.min_s", "min TTC (s)", "higher", 0.5),
    Figure("following_distance.mean_m", "following distance mean (m)", "higher", 0.5),
    Figure("following_distance.p5_m", "following distance p5 (m)", "higher", 0.5),
    Figure("safety.phantom_blocking_ticks", "phantom blocking ticks", "lower", 20.0),
    Figure("safety.missed_blocking_ticks", "missed blocking ticks", "lower", 20.0),
    Figure("ego.mean_speed_mps", "ego mean speed (m/s)", "", 0.0),
    *_table2("r20", "R=20"),
    *_table2("r15", "R=15"),
    *_table2("dyn_r20", "Dyn R=20"),
    # Wall-time figures: never deterministic, never compared with a baseline.
    Figure("timings.stages.perception.mean_ms", "perception (ms)", ""),
    Figure("timings.stages.lidar.mean_ms", "lidar (ms)", ""),
    Figure("timings.stages.tick.mean_ms", "tick (ms)", ""),
    Figure("timings.real_time_factor", "real-time factor", ""),
)
BY_KEY = {f.key: f for f in HEADLINE}
DETERMINISTIC = tuple(f for f in HEADLINE if not f.key.startswith("timings."))
# Figures plotted against the axes (the timings are in runs.csv but not plotted).
PLOTTED = DETERMINISTIC
# runs.csv columns that may differ between two runs of the same id.
WALL_TIME_COLUMNS = ("wall_s",) + tuple(f.key for f in HEADLINE if f.key.startswith("timings."))


def lookup(metrics, timings, key):
    """The figure's value as a float, or None when the run does not have it."""
    in_timings = key.startswith("timings.")
    source, path = (timings, key[len("timings."):]) if in_timings else (metrics, key)
    value = source
    for part in path.split("."):
        if not isinstance(value, dict) or part not in value:
            return None
        value = value[part]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value)
