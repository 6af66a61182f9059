"""A sweep against a previous one's runs.csv, run by run (matched by id).

"identical" when the state hashes and every figure match; else the change of every deterministic headline
figure, and a regression when a figure moved beyond its tolerance in its bad direction.
"""

import csv
import os
from dataclasses import dataclass

from batch import atomic, figures


@dataclass
class Regression:
    figure: str
    baseline: float
    value: float
    tolerance: float

    def describe(self):
        return (f"regression in {self.figure}: {self.baseline:g} -> {self.value:g} "
                f"(tolerance {self.tolerance:g})")


def load(directory):
    with open(os.path.join(directory, "runs.csv"), encoding="utf-8", newline="") as f:
        return {row["id"]: row for row in csv.DictReader(f)}


def as_float(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def same(before, after):
    """state_hash covers the vehicles only: perception figures can change without it."""
    return before == after or (before is None and after is None)


def is_regression(figure, old, new, tolerance):
    if old is None or new is None or not figure.better:
        return False
    change = new - old if figure.better == "higher" else old - new
    return change < -tolerance - 1e-12


def compare(rows, baseline_rows, tolerance):
    """(comparison rows for baseline.csv, {run id: [Regression]})."""
    table, regressions = [], {}
    for row in rows:
        old = baseline_rows.get(row["id"])
        if old is None:
            table.append({"id": row["id"], "verdict": "new"})
            continue
        if row["state_hash"] and row["state_hash"] == old.get("state_hash") and all(
                same(as_float(old.get(f.key)), row[f.key]) for f in figures.DETERMINISTIC):
            table.append({"id": row["id"], "verdict": "identical"})
            continue
        entry = {"id": row["id"], "verdict": "changed"}
        for figure in figures.DETERMINISTIC:
            before, after = as_float(old.get(figure.key)), row[figure.key]
            entry[figure.key] = None if before is None or after is None else after - before
            if is_regression(figure, before, after, tolerance[figure.key]):
                regressions.setdefault(row["id"], []).append(
                    Regression(figure.key, before, after, tolerance[figure.key]))
        if row["id"] in regressions:
            entry["verdict"] = "regressed"
        table.append(entry)
    return table, regressions


def columns():
    return ["id", "verdict"] + [f.key for f in figures.DETERMINISTIC]


def write(path, table):
    atomic.write_csv(path, columns(), table)
