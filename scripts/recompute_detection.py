#!/usr/bin/env python3
"""Recomputes the detection figures of metrics.json from detections.csv (METRICS.md).

Usage: scripts/recompute_detection.py OUT_DIR [--check]
Prints the Table II rows; with --check, compares them with metrics.json's "detection" section
and exits 1 when any figure differs by more than 1e-6. Python standard library only.

detections.csv has one row per ground-truth vehicle within 50 m of the lidar (visible = it had
returns) with its matched prediction, if any, and one row per prediction no vehicle was matched
to. The matching is the frame's one Hungarian assignment; each row counts the pairs whose
ground truth it holds, so no matching is redone here.
"""
import csv
import json
import math
import sys

ROWS = [("r20", 20.0, False), ("r15", 15.0, False), ("dyn_r20", 20.0, True),
        ("dyn_r15", 15.0, True), ("r30", 30.0, False), ("r50", 50.0, False)]
DYNAMIC_SPEED = 0.5


def mean_std(values):
    if not values:
        return None, None
    mean = sum(values) / len(values)
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))


def recompute(path):
    with open(path, newline="") as f:
        records = list(csv.DictReader(f))
    table = {}
    for row_id, radius, dynamic in ROWS:
        gt = gt_all = tp = fp = 0
        ious, yaw, speed, heading, velocity = [], [], [], [], []
        for r in records:
            has_gt = r["gt_id"] != ""
            has_pred = r["pred_id"] != ""
            if has_gt:
                rng = float(r["range_m"])
                in_row = rng <= radius and (not dynamic or float(r["gt_speed_mps"]) > DYNAMIC_SPEED)
                if in_row:
                    gt_all += 1
                    if r["visible"] == "1":
                        gt += 1
                        if has_pred:
                            tp += 1
                            ious.append(float(r["iou"]))
                            yaw.append(float(r["yaw_err_deg"]))
                            speed.append(float(r["speed_err_mps"]))
                            velocity.append(float(r["velocity_err_mps"]))
                            # heading_err: period 2 pi, moving ground truth only.
                            if float(r["gt_speed_mps"]) > DYNAMIC_SPEED:
                                heading.append(float(r["heading_err_deg"]))
                # A prediction matched to a vehicle outside this row is a false positive here.
                if has_pred and not dynamic and rng > radius:
                    if float(r["pred_range_m"]) <= radius:
                        fp += 1
            elif has_pred and not dynamic and float(r["pred_range_m"]) <= radius:
                fp += 1
        ym, ys = mean_std(yaw)
        sm, ss = mean_std(speed)
        hm, hs = mean_std(heading)
        vm, vs = mean_std(velocity)
        table[row_id] = {
            "gt": gt, "gt_all": gt_all, "tp": tp, "fp": None if dynamic else fp,
            "recall": tp / gt if gt else None, "recall_all": tp / gt_all if gt_all else None,
            "precision": None if dynamic else (tp / (tp + fp) if tp + fp else None),
            "miou": sum(ious) / len(ious) if ious else None,
            "yaw_err_deg_mean": ym, "yaw_err_deg_std": ys,
            "speed_err_mean": sm, "speed_err_std": ss,
            "heading_err_deg_mean": hm, "heading_err_deg_std": hs, "heading_tp": len(heading),
            "velocity_err_mean": vm, "velocity_err_std": vs,
        }
    return table


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    out_dir = argv[1]
    try:
        table = recompute(out_dir + "/detections.csv")
    except OSError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    for row_id, row in table.items():
        print(row_id, json.dumps(row))
    if "--check" not in argv:
        return 0
    with open(out_dir + "/metrics.json") as f:
        stored = json.load(f)["detection"]["by_row"]
    worst = 0.0
    for row_id, row in table.items():
        for key, value in row.items():
            other = stored[row_id][key]
            if (value is None) != (other is None):
                print(f"{row_id}.{key}: {value} recomputed, {other} in metrics.json", file=sys.stderr)
                return 1
            if value is not None:
                worst = max(worst, abs(value - other))
    print(f"largest difference: {worst:.3g}")
    return 0 if worst <= 1e-6 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
