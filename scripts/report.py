#!/usr/bin/env python3
"""Build report.html with figures from one or more jointsim output folders.

Usage: scripts/report.py OUT_DIR [OUT_DIR ...] [--out DIR] [--self-contained]

Reads metrics.json (required), report.md, trace.csv, timings.json, timings.csv,
detections.csv and frames/ (optional) from each OUT_DIR and writes into the
first OUT_DIR (or --out) the PNG figures and report.html: the verdict first,
then the run's video (or frames), the paper's Table II and Table I with their
figures beside them, then the details. Every table cell comes from the same
model as report.md (scripts/reporting/tables.py). Several runs: the same tables
with a column group per run and a difference column (last − first).
Links are relative; --self-contained embeds the images and a short video.

Needs matplotlib (Debian: python3-matplotlib, i.e. run with /usr/bin/python3
when another python3 is first on PATH). Exit 2 on bad input.
"""

import argparse
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reporting import embed, figures, markdown, page, tables  # noqa: E402
from reporting.figures import FIGURES, range_bins  # noqa: E402

TITLES = dict(zip(FIGURES, (
    "Following-distance histogram (Fig. 3)",
    "Ego speed, lead speed and following distance (Figs. 4–5)",
    "Speed-planning case over time", "Stage times, means stacked",
    "Detection recall / mIoU / E_θ / E_v against range",
    "Time per tick of each stage over the run")))
VIEWS = ("bev", "chase")
VIEW_TITLES = {"bev": "bird's-eye view", "chase": "chase view"}
TABLE2_PAPER_COLUMNS = tables.TABLE2_HEADER[4:]  # recall ... E_v std, as in the paper


class InputError(Exception):
    """Bad input; the message names the offending path."""


# ---------------------------------------------------------------- loading

def read_json(path, required):
    if not os.path.isfile(path):
        if required:
            raise InputError(f"missing file: {path}")
        return None
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"cannot read {path}: {e}") from e


def read_csv(path):
    if not os.path.isfile(path):
        return None
    try:
        with open(path, newline="", encoding="utf-8") as f:
            return list(csv.DictReader(f))
    except (OSError, csv.Error) as e:
        raise InputError(f"cannot read {path}: {e}") from e


def load_run(out_dir):
    if not os.path.isdir(out_dir):
        raise InputError(f"not a directory: {out_dir}")
    run = {
        "dir": out_dir,
        "metrics": read_json(os.path.join(out_dir, "metrics.json"), True),
        "timings": read_json(os.path.join(out_dir, "timings.json"), False) or {},
        "trace": read_csv(os.path.join(out_dir, "trace.csv")),
        "detections": read_csv(os.path.join(out_dir, "detections.csv")),
        "tick_timings": read_csv(os.path.join(out_dir, "timings.csv")),
        "facts": markdown.run_facts(out_dir),
    }
    if not isinstance(run["metrics"], dict):
        raise InputError(f"not a JSON object: {out_dir}/metrics.json")
    try:
        run["sections"] = tables.run_tables(run["metrics"], run["timings"], run["facts"])
    except (KeyError, TypeError) as e:
        raise InputError(f"{out_dir}: metrics.json or timings.json lacks {e}") from e
    run["tables"] = tables.tables_by_key(run["sections"])
    run["texts"] = {s.key: [b for b in s.blocks if isinstance(b, str)] for s in run["sections"]}
    return run


def set_labels(runs):
    """A run's name: its folder's name, or its path when two folders share a name."""
    names = [os.path.basename(os.path.normpath(r["dir"])) for r in runs]
    for run, name in zip(runs, names):
        run["label"] = name if names.count(name) == 1 else os.path.normpath(run["dir"])


# ---------------------------------------------------------------- sections

def passed(run):
    return all(v[4] == "pass" for v in run["facts"]["verdicts"])


def summary_line(run):
    m, t = run["metrics"], run["timings"]
    rtf = tables.num(t.get("real_time_factor"), 1).text
    parts = [m["town"], f"seed {m['seed']}", f"{tables.num(m['simulated_s'], 1).text} s simulated",
             f"perception {run['facts']['perception']}", f"real-time factor {rtf}"]
    interrupted = tables.interrupted_text(m)
    if interrupted:
        parts.append("INTERRUPTED " + interrupted)
    return " · ".join(parts)


def collisions_line(run):
    c = run["metrics"]["collisions"]
    total = c.get("ego_total", c["ego_vehicle"] + c["ego_static"])
    cls = "fail" if total else ""
    return (f'<p class="{cls}">Ego collisions: <b>{total}</b> ({c["ego_vehicle"]} with '
            f'vehicles, {c["ego_static"]} with static geometry); NPC–NPC {c["npc_npc"]}.</p>')


def runs_table(runs):
    """Several runs: one line each, the verdict last."""
    rows = []
    for r in runs:
        m, c = r["metrics"], r["metrics"]["collisions"]
        verdict = '<b class="badge">pass</b>' if passed(r) else '<b class="badge fail">FAIL</b>'
        rows.append([page.esc(r["label"]), page.esc(m["town"]), page.esc(m["seed"]),
                     tables.num(m["simulated_s"], 1).text, page.esc(r["facts"]["perception"]),
                     tables.num(r["timings"].get("real_time_factor"), 1).text,
                     f'{c["ego_vehicle"]} / {c["ego_static"]}', verdict])
    return page.simple_table(["run", "town", "seed", "simulated (s)", "perception",
                              "real-time factor", "ego collisions (vehicles / static)",
                              "verdict"], rows)


def verdict_html(runs, labels):
    ok = all(passed(r) for r in runs)
    word = "PASS" if ok else "FAIL"
    name = runs[0]["metrics"]["scenario"]
    out = [f'<section class="verdict{"" if ok else " fail"}" id="verdict"><h1><span class="badge'
           f'{"" if ok else " fail"}">{word}</span> jointsim report: {page.esc(name)}</h1>']
    if len(runs) == 1:
        out.append(f'<p class="summary">{page.esc(summary_line(runs[0]))}</p>')
        out.append(collisions_line(runs[0]))
    else:
        out.append(runs_table(runs))
    expect = [r["tables"].get("expect") for r in runs]
    if any(expect):
        out.append(page.merged_table("expect", expect, labels, delta=False,
                                     caption="expect: bounds (from report.md)"))
    else:
        out.append('<p class="note">No <code>expect:</code> bounds in the scenario.</p>')
    out.append("</section>")
    return "\n".join(out)


def frame_files(run, view):
    folder = os.path.join(run["dir"], "frames")
    if not os.path.isdir(folder):
        return []
    return sorted(f for f in os.listdir(folder) if f.startswith(view + "_") and f.endswith(".png"))


def media_html(runs, link):
    parts = []
    for run in runs:
        suffix = f" — {run['label']}" if len(runs) > 1 else ""
        for view in VIEWS:
            frames = frame_files(run, view)
            if not frames:
                continue
            poster = link(os.path.join(run["dir"], "frames", frames[0]))
            mp4 = os.path.join(run["dir"], "frames", f"{view}.mp4")
            caption = f"{VIEW_TITLES[view]}{suffix}, {len(frames)} frames"
            if os.path.isfile(mp4) and link.video_ok(mp4):
                parts.append(page.video(link(mp4), poster, caption))
            else:
                imgs = "".join(f'<img src="{page.esc(link(os.path.join(run["dir"], "frames", f)))}"'
                               f' alt="{view} frame {f[-10:-4]}">' for f in frames[:4])
                parts.append(f'<figure class="frames">{imgs}<figcaption>{page.esc(caption)}'
                             " (first frames)</figcaption></figure>")
    if not parts:
        return ""
    return '<h2>The run, as rendered</h2><div class="media">' + "".join(parts) + "</div>"


def figs(names, skipped, link):
    out = []
    for name in names:
        if name in skipped:
            out.append(f'<p class="note">{page.esc(TITLES[name])}: skipped, '
                       f"{page.esc(skipped[name])}.</p>")
        else:
            out.append(page.figure(link(name), TITLES[name]))
    return "".join(out)


def group(runs, key):
    return [r["tables"].get(key) for r in runs]


def texts(runs, key, index):
    lines = []
    for r in runs:
        t = r["texts"].get(key, [])
        if len(t) > index:
            prefix = f"{r['label']}: " if len(runs) > 1 else ""
            lines.append(f'<p class="note">{page.esc(prefix + t[index])}</p>')
    return "".join(lines)


def table2_html(runs, labels, skipped, link):
    if not any(group(runs, "table2")):
        return ("<h2>Table II: detection</h2><p class='note'>No lidar perception in "
                "metrics.json (no <code>detection</code> section).</p>")
    t2 = page.merged_table("table2", group(runs, "table2"), labels, TABLE2_PAPER_COLUMNS,
                           "Table II: lidar perception against ground truth (E_θ in degrees, "
                           "E_v in m/s)")
    return ("<h2>Table II: detection (the paper's layout)</h2>"
            + page.pair(t2, figs([FIGURES[4]], skipped, link)) + texts(runs, "detection", 1))


def table1_html(runs, labels, skipped, link):
    t1 = page.merged_table("table1", group(runs, "table1"), labels,
                           caption="Table I: time per step (ms)")
    return ("<h2>Table I: time per step</h2>"
            + page.pair(t1, figs([FIGURES[3]], skipped, link)) + texts(runs, "time", 0)
            + figs([FIGURES[5]], skipped, link))


def following_html(runs, labels, skipped, link):
    t = page.merged_table("following", group(runs, "following"), labels,
                          caption="Following distance (m), time headway (s), TTC (s)")
    return ("<h2>Following distance</h2>"
            + page.pair(t, figs([FIGURES[0]], skipped, link)) + figs([FIGURES[1]], skipped, link))


def range_html(runs):
    out = []
    for r in runs:
        if not r["detections"]:
            continue
        rows = [[f"{b['lo']:g}–{b['hi']:g}", str(b["gt"])]
                + [tables.num(b[k], 3).text for k in ("recall", "miou", "yaw", "spd")]
                for b in range_bins(r["detections"])]
        title = f"<h3>{page.esc(r['label'])}</h3>" if len(runs) > 1 else ""
        out.append(title + page.simple_table(
            ["range (m)", "GT", "recall", "mIoU", "E_θ (deg)", "E_v (m/s)"], rows))
    if not out:
        return ""
    return ("<h3>Detection against range (from detections.csv)</h3><p class='note'>GT rows with "
            "visible=0 left out; errors are means of absolute values over matched GT.</p>"
            + "".join(out))


def source_md(run, link):
    return link.plain(os.path.join(run["dir"], "report.md"))


def details_html(runs, labels, skipped, link):
    parts = [page.merged_table("overview", group(runs, "overview"), labels, caption="Run"),
             page.merged_table("safety", group(runs, "safety"), labels, caption="Safety"),
             page.merged_table("traffic", group(runs, "traffic"), labels, caption="Traffic"),
             figs([FIGURES[2]], skipped, link)]
    if any(group(runs, "table2")):
        parts.append(page.merged_table("table2", group(runs, "table2"), labels,
                                       tables.TABLE2_HEADER[1:4],
                                       "Table II counts (GT, TP, FP)"))
        parts.append(page.merged_table("heading", group(runs, "heading"), labels,
                                       caption="Heading (period 2π, moving vehicles only; deg) "
                                       "and velocity-vector errors (m/s)"))
        parts.append(texts(runs, "detection", 1))
        parts.append(page.merged_table("mot", group(runs, "mot"), labels,
                                       caption=tables.TRACKING_CAPTION.rstrip(":")))
        parts.append(range_html(runs))
    links = "".join(f'<li>{page.esc(r["label"])}: <a href="{page.esc(source_md(r, link))}">'
                    "report.md</a></li>" for r in runs)
    parts.append(f"<h3>Sources</h3><ul>{links}</ul>")
    return "<h2>Details</h2>" + "\n".join(parts)


def write_html(runs, dest, skipped, link):
    labels = [r["label"] for r in runs]
    body = [verdict_html(runs, labels), media_html(runs, link),
            table2_html(runs, labels, skipped, link), table1_html(runs, labels, skipped, link),
            following_html(runs, labels, skipped, link), details_html(runs, labels, skipped, link)]
    title = f"jointsim report: {runs[0]['metrics']['scenario']}"
    with open(os.path.join(dest, "report.html"), "w", encoding="utf-8") as f:
        f.write(page.document(title, "\n".join(b for b in body if b)))


# ---------------------------------------------------------------- main

def import_pyplot():
    try:
        import matplotlib
    except ImportError:
        sys.stderr.write("report.py: matplotlib not importable by "
                         f"{sys.executable}; install python3-matplotlib and "
                         "run with /usr/bin/python3\n")
        sys.exit(1)
    matplotlib.use("Agg")
    matplotlib.rcParams["svg.hashsalt"] = "jointsim"
    import matplotlib.pyplot as plt
    return plt


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out_dirs", nargs="+", metavar="OUT_DIR")
    p.add_argument("--out", metavar="DIR",
                   help="where to write (default: the first OUT_DIR)")
    p.add_argument("--self-contained", action="store_true",
                   help="embed the images and a short video (base64) in report.html")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    try:
        runs = [load_run(d) for d in args.out_dirs]
        set_labels(runs)
        dest = args.out or args.out_dirs[0]
        os.makedirs(dest, exist_ok=True)
    except InputError as e:
        sys.stderr.write(f"report.py: {e}\n")
        return 2
    except OSError as e:
        sys.stderr.write(f"report.py: cannot create {args.out}: {e}\n")
        return 2
    plt = import_pyplot()
    skipped = figures.make_figures(plt, runs, dest)
    write_html(runs, dest, skipped, embed.Linker(dest, args.self_contained))
    print(os.path.join(dest, "report.html"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
