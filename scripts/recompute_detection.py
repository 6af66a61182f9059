#!/usr/bin/env python3
"""Recomputes the detection figures of metrics.json from detections.csv (METRICS.md).

Usage: scripts/recompute_detection.py OUT_DIR [--check]
Prints the Table II rows; with --check, compares them with metrics.json's "detection" section
and exits 1 when any figure differs by more than 1e-6. Python standard library only.

detections.csv has one row per ground-truth vehicle within 50 m of the lidar (visible = it had
returns) with its matched prediction, if any, and one row per prediction no vehicle was matched
to. The matching is the frame's one Hungarian assignment; each row counts the pairs whose
ground truth it holds, so no matching is redone for the detection figures.

The tracking figures (each row's "tracking": CLEAR-MOT, IDF1, sAMOTA / AMOTA; METRICS.md) are
recomputed too: MOTA, MOTP, ID switches, fragmentations and IDF1 from the same matches (the
columns pred_id, centre_dist_m), sAMOTA / AMOTA by redoing the matching per frame with the
predictions whose score (the column pred_age_frames: track age in frames) reaches each recall
threshold. Those rematches use the CSV's positions (0.1 mm), so a pair within 0.1 mm of the
gate or a near-tie could in principle differ from the simulator's.
"""
import csv
import json
import math
import sys

ROWS = [("r20", 20.0, False), ("r15", 15.0, False), ("dyn_r20", 20.0, True),
        ("dyn_r15", 15.0, True), ("r30", 30.0, False), ("r50", 50.0, False)]
DYNAMIC_SPEED = 0.5
GATE = 2.0
FORBIDDEN = 1e9
RECALL_POINTS = 40
REENTRY_GAP_S = 5.0  # sim/metrics/mot_eval.h kMotReentryGapS


def mean_std(values):
    if not values:
        return None, None
    mean = sum(values) / len(values)
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))


def assign(cost, rows, cols):
    """Minimum-cost assignment (shortest augmenting paths); cost[r][c]; returns row -> col or
    None for each row (every row when rows <= cols, else every column gets one row)."""
    if rows == 0 or cols == 0:
        return [None] * rows
    if rows > cols:
        by_col = assign([[cost[r][c] for r in range(rows)] for c in range(cols)], cols, rows)
        out = [None] * rows
        for c, r in enumerate(by_col):
            if r is not None:
                out[r] = c
        return out
    inf = float("inf")
    u, v = [0.0] * (rows + 1), [0.0] * (cols + 1)
    owner = [0] * (cols + 1)  # 1-based row holding each column, 0 = free
    for i in range(1, rows + 1):
        owner[0], j0 = i, 0
        best, via, done = [inf] * (cols + 1), [0] * (cols + 1), [False] * (cols + 1)
        while True:
            done[j0] = True
            i0, delta, j1 = owner[j0], inf, 0
            for j in range(1, cols + 1):
                if done[j]:
                    continue
                reduced = cost[i0 - 1][j - 1] - u[i0] - v[j]
                if reduced < best[j]:
                    best[j], via[j] = reduced, j0
                if best[j] < delta:
                    delta, j1 = best[j], j
            for j in range(cols + 1):
                if done[j]:
                    u[owner[j]] += delta
                    v[j] -= delta
                else:
                    best[j] -= delta
            j0 = j1
            if owner[j0] == 0:
                break
        while j0:
            j1 = via[j0]
            owner[j0] = owner[j1]
            j0 = j1
    out = [None] * rows
    for j in range(1, cols + 1):
        if owner[j]:
            out[owner[j] - 1] = j - 1
    return out


def frames_of(records):
    """Per frame: the visible ground truth [(id, x, y, range, speed, matched prediction index)]
    and the predictions [(id, x, y, range, age)], as detections.csv holds them."""
    frames, current = [], None
    for r in records:
        if r["frame"] != current:
            current = r["frame"]
            frames.append(([], [], float(r["time_s"])))
        truth, preds, _ = frames[-1]
        p = None
        if r["pred_id"] != "":
            p = len(preds)
            preds.append((int(r["pred_id"]), float(r["pred_x_m"]), float(r["pred_y_m"]),
                          float(r["pred_range_m"]), int(r["pred_age_frames"]),
                          float(r["centre_dist_m"]) if r["gt_id"] != "" else None))
        if r["gt_id"] != "" and r["visible"] == "1":
            truth.append((int(r["gt_id"]), float(r["gt_x_m"]), float(r["gt_y_m"]),
                          float(r["range_m"]), float(r["gt_speed_mps"]), p))
    return frames


def in_row(t, radius, dynamic):
    return t[3] <= radius and (not dynamic or t[4] > DYNAMIC_SPEED)


def rematch(truth, preds, min_age):
    """The frame's matching redone with the predictions scoring at least min_age."""
    kept = [i for i, p in enumerate(preds) if p[4] >= min_age]
    cost = []
    for t in truth:
        d = [math.hypot(t[1] - preds[i][1], t[2] - preds[i][2]) for i in kept]
        cost.append([x if x < GATE else FORBIDDEN for x in d])
    cols = assign(cost, len(truth), len(kept))
    return [kept[c] if c is not None and cost[r][c] < FORBIDDEN else None
            for r, c in enumerate(cols)]


def mot_pass(frames, radius, dynamic, min_age=None, identity=None):
    """One row's CLEAR-MOT counts; min_age None: the CSV's own matches (all predictions)."""
    n_gt = tp = fp = idsw = reentries = frag = 0
    dist, scores, state = 0.0, [], {}
    for truth, preds, time_s in frames:
        match = [t[5] for t in truth] if min_age is None else rematch(truth, preds, min_age)
        matched_here = set()
        for t, p in zip(truth, match):
            if not in_row(t, radius, dynamic):
                continue
            n_gt += 1
            last_id, matched_last, last_s = state.get(t[0], (None, False, 0.0))
            if p is None:
                state[t[0]] = (last_id, False, last_s)
                continue
            matched_here.add(p)
            tp += 1
            if min_age is None:
                dist += preds[p][5]
                scores.append(preds[p][4])
            if last_id is not None and preds[p][0] != last_id:
                idsw += 1
                if time_s - last_s > REENTRY_GAP_S + 1e-3:
                    reentries += 1
            if last_id is not None and not matched_last:
                frag += 1
            state[t[0]] = (preds[p][0], True, time_s)
        for i, p in enumerate(preds):
            if min_age is not None and p[4] < min_age:
                continue
            in_range = not dynamic and p[3] <= radius
            if i not in matched_here and in_range:
                fp += 1
            if identity is None or not (i in matched_here or in_range):
                continue
            identity["track_frames"] += 1
            for t, m in zip(truth, match):
                if not in_row(t, radius, dynamic):
                    continue
                d = p[5] if m == i else math.hypot(t[1] - p[1], t[2] - p[2])
                if d < GATE:
                    key = (t[0], p[0])
                    identity["pairs"][key] = identity["pairs"].get(key, 0) + 1
    return {"gt": n_gt, "tp": tp, "fp": fp, "idsw": idsw, "reentries": reentries, "frag": frag,
            "dist": dist,
            "scores": scores}


def best_idtp(pairs):
    gts = sorted({g for g, _ in pairs})
    tracks = sorted({t for _, t in pairs})
    cost = [[-pairs.get((g, t), 0) for t in tracks] for g in gts]
    cols = assign(cost, len(gts), len(tracks))
    return sum(-cost[r][c] for r, c in enumerate(cols) if c is not None)


def recall_thresholds(scores, n_gt):
    """AB3DMOT's thresholds for target recalls k/40 (see sim/metrics/mot_eval.cpp)."""
    scores = sorted(scores, reverse=True)
    out, k = [], 1
    for i, score in enumerate(scores):
        if k > RECALL_POINTS:
            break
        target = k / RECALL_POINTS
        recall, following = (i + 1) / n_gt, (i + 2) / n_gt
        if i + 1 < len(scores) and following - target < target - recall:
            continue
        out.append((score, target))
        k += 1
    return out


def tracking(frames, radius, dynamic, miou, n_frames):
    identity = {"pairs": {}, "track_frames": 0}
    base = mot_pass(frames, radius, dynamic, identity=identity)
    n_gt, tp = base["gt"], base["tp"]
    per_1000 = (lambda n: 1000.0 * n / n_frames) if n_frames else (lambda n: None)
    out = {"score": "track_age_frames", "mota": None,
           "motp_m": base["dist"] / tp if tp else None, "motp_iou": miou, "fn": n_gt - tp,
           "idsw": base["idsw"], "idsw_per_1000_frames": per_1000(base["idsw"]),
           "idsw_reentries": base["reentries"],
           "idsw_reentries_per_1000_frames": per_1000(base["reentries"]),
           "fragmentations": base["frag"],
           "fragmentations_per_1000_frames": per_1000(base["frag"]),
           "idtp": None, "idfp": None, "idfn": None, "idf1": None, "samota": None,
           "amota": None, "recall_points": None}
    if dynamic or n_gt == 0:
        return out
    out["mota"] = 1.0 - (n_gt - tp + base["fp"] + base["idsw"]) / n_gt
    idtp = best_idtp(identity["pairs"])
    out["idtp"], out["idfn"] = idtp, n_gt - idtp
    out["idfp"] = identity["track_frames"] - idtp
    denominator = 2 * idtp + out["idfp"] + out["idfn"]
    out["idf1"] = 2.0 * idtp / denominator if denominator else None
    smota = amota = 0.0
    thresholds = recall_thresholds(base["scores"], n_gt)
    for score, r in thresholds:
        c = mot_pass(frames, radius, dynamic, min_age=score)
        errors = (n_gt - c["tp"]) + c["fp"] + c["idsw"]
        smota += min(1.0, max(0.0, 1.0 - (errors - (1.0 - r) * n_gt) / (r * n_gt)))
        amota += 1.0 - errors / n_gt
    out["samota"] = smota / RECALL_POINTS
    out["amota"] = amota / RECALL_POINTS
    out["recall_points"] = len(thresholds)
    return out


def recompute(path, n_frames=None):
    with open(path, newline="") as f:
        records = list(csv.DictReader(f))
    # detections.csv of runs before the tracking figures lacks their columns: skip them.
    with_tracking = not records or "pred_age_frames" in records[0]
    if not with_tracking:
        print("detections.csv has no pred_age_frames column: tracking figures not recomputed",
              file=sys.stderr)
    frames = frames_of(records) if with_tracking else []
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
        if with_tracking:
            table[row_id]["tracking"] = tracking(frames, radius, dynamic,
                                                 table[row_id]["miou"], n_frames)
    return table


def differences(value, other, path):
    """(largest difference, first mismatch of kind or presence) of two figures or objects."""
    if isinstance(value, dict):
        worst = 0.0
        for key, v in value.items():
            w, bad = differences(v, other.get(key) if isinstance(other, dict) else None,
                                 f"{path}.{key}")
            if bad:
                return w, bad
            worst = max(worst, w)
        return worst, None
    if (value is None) != (other is None):
        return 0.0, f"{path}: {value} recomputed, {other} in metrics.json"
    if isinstance(value, str):
        return 0.0, None if value == other else f"{path}: {value} recomputed, {other} stored"
    return (abs(value - other) if value is not None else 0.0), None


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    out_dir = argv[1]
    try:
        with open(out_dir + "/metrics.json") as f:
            n_frames = json.load(f)["detection"]["frames"]
        table = recompute(out_dir + "/detections.csv", n_frames)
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
        w, bad = differences(row, stored[row_id], row_id)
        if bad:
            print(bad, file=sys.stderr)
            return 1
        worst = max(worst, w)
    print(f"largest difference: {worst:.3g}")
    return 0 if worst <= 1e-6 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
