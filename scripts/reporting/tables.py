"""One run's tables: the single model that report.md and report.html are both written from.

Every cell is built from metrics.json and timings.json with the formatting of
sim/output/report.cpp (C printf "%.Nf"; "–" for a missing number), so that
markdown.render(run_tables(...)) is byte for byte the report.md the run wrote
(ctest report_md_html_agree). The two facts report.md holds that metrics.json
does not, the planner's perception source and the `expect:` verdicts, are read
back from report.md (markdown.run_facts) and passed in as `facts`.
Standard library only.
"""

from dataclasses import dataclass, field

MISSING = "–"


@dataclass
class Cell:
    text: str                 # as in report.md ("0.996", "–", "`0x8b6c…`", "**FAIL**")
    value: object = None      # the number behind it (int or float), None when not a number
    decimals: int = 0         # how `value` was printed; a difference is printed alike


@dataclass
class Table:
    key: str                  # stable id: overview, safety, traffic, following, table2, ...
    header: list              # column names, the first names the row labels
    rows: list                # [[Cell, ...]]; rows[i][0] is the row's label


@dataclass
class Section:
    key: str
    heading: str              # the report.md heading line ("## Safety")
    blocks: list = field(default_factory=list)  # Table or str (a paragraph)


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def num(v, decimals=2):
    """sim/output/report.cpp Num(): printf %.Nf, '–' when not a number."""
    return Cell(f"{v:.{decimals}f}", v, decimals) if is_number(v) else Cell(MISSING)


def integer(v):
    """An integer cell (`.get<int64_t>()` in report.cpp); JSON null is '–' (`.dump()`)."""
    return Cell(str(v), v, 0) if is_number(v) else Cell(MISSING)


def text(s):
    return Cell(str(s))


def dig(obj, *keys):
    for key in keys:
        if not isinstance(obj, dict):
            return None
        obj = obj.get(key)
    return obj


def row(label, *cells):
    return [text(label), *cells]


def interrupted_text(m):
    """The interruption's line (a run stopped by SIGINT/SIGTERM), or None for a whole run."""
    i = m.get("interrupted")
    if not i:
        return None
    return (f"by {i['signal']} at t = {num(i['at_s'], 2).text} s: every figure covers the "
            f"ticks simulated until then")


def overview(m, t, facts):
    rows = [row("town", text(m["town"])),
            row("seed", integer(m["seed"])),
            row("simulated", text(f"{num(m['simulated_s'], 1).text} s ({m['ticks']} ticks of "
                                  f"{num(m['dt_s'], 3).text} s)")),
            row("NPC vehicles", integer(m["npc_vehicles"])),
            row("ego", text(f"{m['ego']['model']}, driver {m['ego']['driver']}")),
            row("perception", text(facts["perception"])),
            row("state_hash", text(f"`{m['state_hash']}`"))]
    if interrupted_text(m):
        rows.append(row("interrupted", text(interrupted_text(m))))
    rows.append(row("build", text(t["build"])))
    return Table("overview", ["", ""], rows)


def route_text(route):
    goals = route.get("goals_reached")
    return (f"{route['kind']}, {num(route['driven_m'], 0).text} m, goals reached "
            f"{MISSING if goals is None else goals}, completion "
            f"{num(route.get('completion_pct'), 1).text} %")


def safety(m):
    c, s = m["collisions"], m["safety"]
    rows = [row("ego collisions with vehicles", integer(c["ego_vehicle"])),
            row("ego collisions with static geometry", integer(c["ego_static"])),
            row("NPC–NPC collisions", integer(c["npc_npc"])),
            row("NPC–static collisions", integer(c["npc_static"])),
            row("least gap to a blocking vehicle (m)", num(s["min_gap_m"])),
            row("least clearance to any vehicle (m)", num(s["min_clearance_m"]))]
    if "detection" in m:
        rows += [row("ticks blocked by a perceived obstacle only (phantom)",
                     integer(s["phantom_blocking_ticks"])),
                 row("ticks truly blocked, perceived free (missed)",
                     integer(s["missed_blocking_ticks"]))]
    rows += [row("red-light violations", integer(m["ego"]["red_light_violations"])),
             row("route", text(route_text(m["ego"]["route"]))),
             row("min TTC (s)", num(m["ttc"]["min_s"])),
             row("min time headway (s)", num(m["time_headway"]["min_s"]))]
    return Table("safety", ["figure", "value"], rows)


def traffic(m):
    t = m["traffic"]
    return Table("traffic", ["figure", "value"], [
        row("NPC mean speed (m/s)", num(t["npc_mean_speed_mps"])),
        row("longest stop outside a red light (s)", num(t["max_stopped_outside_red_s"], 1)),
        row("longest stop, red lights included (s)", num(t["max_stopped_any_s"], 1)),
        row("vehicles stopped > 90 s outside a red light",
            integer(t["vehicles_stopped_over_90s"])),
        row("ego distance (m)", num(m["ego"]["distance_m"], 1)),
        row("ego mean speed (m/s)", num(m["ego"]["mean_speed_mps"]))])


def following(m):
    rows = []
    for label, key, unit in (("following distance (m)", "following_distance", "m"),
                             ("time headway (s)", "time_headway", "s"),
                             ("TTC (s)", "ttc", "s")):
        s = m[key]
        rows.append(row(label, integer(s["samples"]),
                        *(num(s.get(f"{stat}_{unit}")) for stat in ("min", "p5", "mean", "p50",
                                                                     "max"))))
    return Table("following", ["series", "samples", "min", "p5", "mean", "p50", "max"], rows)


TABLE2_HEADER = ["range", "GT", "TP", "FP", "recall", "precision", "mIoU", "E_θ avg (deg)",
                 "E_θ std (deg)", "E_v avg (m/s)", "E_v std (m/s)"]
HEADING_HEADER = ["range", "moving TP", "heading avg (deg)", "heading std (deg)",
                  "velocity avg (m/s)", "velocity std (m/s)"]


def table2(d):
    return Table("table2", TABLE2_HEADER, [
        row(r["name"], integer(r["gt"]), integer(r["tp"]), integer(r.get("fp")),
            num(r["recall"], 3), num(r["precision"], 3), num(r["miou"], 3),
            num(r["yaw_err_deg_mean"]), num(r["yaw_err_deg_std"]),
            num(r["speed_err_mean"]), num(r["speed_err_std"])) for r in d["rows"]])


def heading(d):
    return Table("heading", HEADING_HEADER, [
        row(r["name"], integer(r["heading_tp"]), num(r["heading_err_deg_mean"]),
            num(r["heading_err_deg_std"]), num(r["velocity_err_mean"]),
            num(r["velocity_err_std"])) for r in d["rows"]])


TRACKING_HEADER = ["range", "MOTA", "MOTP (m)", "MOTP (IoU)", "IDSW", "IDSW / 1000 frames",
                   "re-entries", "frag.", "frag. / 1000 frames", "IDF1", "sAMOTA", "AMOTA"]
TRACKING_CAPTION = ("Tracking per row (CLEAR-MOT, IDF1, sAMOTA / AMOTA over recall 1/40 … 1; "
                    "score: track age in frames; Dyn. rows count no false positives, so no MOTA, "
                    "IDF1 or sAMOTA; re-entries: the ID switches of vehicles unmatched for more "
                    "than 5 s, among IDSW):")


def mot(d):
    def cells(t):
        return [num(t.get("mota"), 3), num(t.get("motp_m"), 3), num(t.get("motp_iou"), 3),
                integer(t.get("idsw")), num(t.get("idsw_per_1000_frames"), 1),
                integer(t.get("idsw_reentries")), integer(t.get("fragmentations")),
                num(t.get("fragmentations_per_1000_frames"), 1), num(t.get("idf1"), 3),
                num(t.get("samota"), 3), num(t.get("amota"), 3)]
    return Table("mot", TRACKING_HEADER,
                 [row(r["name"], *cells(r.get("tracking") or {})) for r in d["rows"]])


def tracking_text(d):
    tr = d["tracking"]
    return (f"{d['frames']} frames; one Hungarian matching per frame on BEV centre distance "
            f"(gate 2 m). Tracking: {tr['id_switches']} ID switches, {tr['fragmentations']} "
            f"fragmentations, {tr['tracks']} tracks, mean lifetime "
            f"{num(tr['mean_track_lifetime_frames'], 1).text} frames.")


def table1(t):
    return Table("table1", ["stage", "mean", "p50", "p99", "max"], [
        row(name, *(num(s.get(k), 3) for k in ("mean_ms", "p50_ms", "p99_ms", "max_ms")))
        for name, s in t["stages"].items()])


def rtf_text(t):
    return (f"Real-time factor: {num(t['real_time_factor'], 1).text} (set-up "
            f"{num(t['setup_s']).text} s, loop {num(t['loop_wall_s']).text} s)")


def expectations(verdicts):
    """verdicts: [(metric, min, max, value, verdict)] as report.md prints them."""
    return Table("expect", ["metric", "min", "max", "value", "verdict"],
                 [[text(v[0]), *(parsed(c) for c in v[1:])] for v in verdicts])


def parsed(s):
    """A report.md cell read back: its number when it is one."""
    try:
        value = float(s)
    except ValueError:
        return text(s)
    decimals = len(s.split(".")[1]) if "." in s else 0
    return Cell(s, int(value) if decimals == 0 and value.is_integer() else value, decimals)


def run_tables(m, t, facts):
    """The sections of report.md, in its order, with every cell."""
    sections = [Section("overview", f"# jointsim report: {m['scenario']}", [overview(m, t, facts)]),
                Section("safety", "## Safety", [safety(m)]),
                Section("traffic", "## Traffic", [traffic(m)]),
                Section("following", "## Following distance", [following(m)])]
    if "detection" in m:
        d = m["detection"]
        sections.append(Section(
            "detection", "## Lidar perception against ground truth (the paper's Table II layout)",
            [table2(d), "Heading (period 2π, moving vehicles only) and velocity-vector errors:",
             heading(d), tracking_text(d), TRACKING_CAPTION, mot(d)]))
    sections.append(Section("time", "## Time per step (ms)", [table1(t), rtf_text(t)]))
    verdicts = facts["verdicts"]
    sections.append(Section("expect", "## Expectations",
                            [expectations(verdicts) if verdicts else "None."]))
    return sections


def tables_by_key(sections):
    return {b.key: b for s in sections for b in s.blocks if isinstance(b, Table)}
