#!/usr/bin/python3
"""report.md and report.html of real runs, checked as a person would, in headless Chromium.

Run: /usr/bin/python3 tests/scripts/report_browser_test.py JOINTSIM ROOT
A 2 s lidar run with frames and videos, and three 2 s runs (seeds 1..3) compared:
- report.md as the run wrote it equals, byte for byte, report.md written from the Python
  table model (scripts/reporting) that report.html is written from;
- every cell of every report.md table is in report.html, with the same text, for its run
  (and every run cell of report.html is in report.md); each difference cell is last − first;
- in Chromium: no broken image, Table II has the paper's rows and columns with the numbers of
  metrics.json, every video's source exists and plays (metadata loaded, the frame size),
  nothing is fetched from outside the folder; --self-contained works after copying one file.
Chromium missing is a failure (scripts/setup installs Debian's chromium), never a skip.
Set JOINTSIM_REPORT_SCREENSHOTS=DIR to keep the screenshots.
"""

import html.parser
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from urllib.parse import unquote, urlparse

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from chromium_cdp import Chromium  # noqa: E402

JOINTSIM, ROOT = (sys.argv[1:3] if len(sys.argv) >= 3 else (None, None))
sys.path.insert(0, os.path.join(ROOT or os.path.dirname(os.path.dirname(HERE)), "scripts"))
from reporting import markdown, tables  # noqa: E402

SCENARIO = "scenarios/ci/lidar_town01_short.yaml"
PAPER_ROWS = ["R=20", "R=15", "Dyn. R=20", "Dyn. R=15", "R=30", "R=50"]
PAPER_COLUMNS = ["recall", "precision", "mIoU", "E_θ avg (deg)", "E_θ std (deg)",
                 "E_v avg (m/s)", "E_v std (m/s)"]
METRIC_OF = {"recall": ("recall", 3), "precision": ("precision", 3), "mIoU": ("miou", 3),
             "E_θ avg (deg)": ("yaw_err_deg_mean", 2), "E_θ std (deg)": ("yaw_err_deg_std", 2),
             "E_v avg (m/s)": ("speed_err_mean", 2), "E_v std (m/s)": ("speed_err_std", 2)}
MD_TABLE_KEYS = {"Safety": ["safety"], "Traffic": ["traffic"], "Following distance": ["following"],
                 "Lidar perception against ground truth (the paper's Table II layout)":
                 ["table2", "heading", "mot"], "Time per step (ms)": ["table1"],
                 "Expectations": ["expect"]}
WIDTH, HEIGHT = 1280, 2000

TABLE2_JS = """(() => {
  const t = document.querySelector('table[data-table=table2]');
  const head = [...t.tHead.rows];
  const groups = head.length > 1 ? [...head[0].cells].slice(1).map(c => c.textContent) : [];
  return {groups, rows: [...t.tBodies[0].rows].map(r => ({label: r.dataset.row,
    cells: [...r.cells].slice(1).map(c => [c.dataset.run, c.dataset.col, c.textContent])}))};
})()"""
IMAGES_JS = """[...document.images].map(i => ({src: i.currentSrc.slice(0, 200),
  ok: i.complete && i.naturalWidth > 0, visible: getComputedStyle(i).display !== 'none'}))"""
VIDEOS_JS = """Promise.all([...document.querySelectorAll('video')].map(v => new Promise(res => {
  const done = () => res({src: v.currentSrc.slice(0, 200), ready: v.readyState,
                          error: v.error && v.error.code, width: v.videoWidth});
  if (v.readyState >= 1 || v.error) return done();
  v.addEventListener('loadedmetadata', done); v.addEventListener('error', done, true);
  setTimeout(done, 15000);
})))"""


def run_sim(out, *overrides, render=False):
    cmd = [JOINTSIM, "run", os.path.join(ROOT, SCENARIO), "--out", out, "--quiet",
           "--set", "duration_s=2", *sum((["--set", o] for o in overrides), [])]
    cmd += ["--render"] if render else []
    subprocess.run(cmd, check=True, capture_output=True, timeout=120)


def run_report(*args):
    r = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "report.py"), *args],
                       capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        raise AssertionError(f"report.py {args}: {r.stderr}")


class Cells(html.parser.HTMLParser):
    """Every <td data-run data-col> of report.html as {(table, run, row, col): text}, and every
    src/href the page would load."""

    def __init__(self):
        super().__init__()
        self.cells, self.links = {}, []
        self.table = self.row = self.cell = None
        self.text = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("src", "href", "poster"):
            if key in a:
                self.links.append(a[key])
        if tag == "table":
            self.table = a.get("data-table")
        elif tag == "tr":
            self.row = a.get("data-row")
        elif tag == "td" and "data-run" in a:
            self.cell, self.text = (self.table, a["data-run"], self.row, a["data-col"]), []

    def handle_endtag(self, tag):
        if tag == "td" and self.cell:
            key, text = self.cell, "".join(self.text).strip()
            if key in self.cells and self.cells[key] != text:
                raise AssertionError(f"{key}: '{self.cells[key]}' and '{text}' on one page")
            self.cells[key] = text
            self.cell = None

    def handle_data(self, data):
        if self.cell:
            self.text.append(data)


def page_cells(path):
    parser = Cells()
    with open(path, encoding="utf-8") as f:
        parser.feed(f.read())
    return parser


def md_cells(run_dir):
    """{(table, row, col): text} of the run's report.md, markup removed as a browser shows it."""
    with open(os.path.join(run_dir, "report.md"), encoding="utf-8") as f:
        parsed = markdown.parse_tables(f.read())
    out, seen = {}, {}
    for heading, header, rows in parsed:
        if not header:
            key, header = "overview", ["", ""]
        else:
            keys = MD_TABLE_KEYS[heading]
            key = keys[seen.get(heading, 0)]
            seen[heading] = seen.get(heading, 0) + 1
        for r in rows:
            for col, text in zip(header[1:], r[1:]):
                out[(key, r[0], col)] = text.strip("`").replace("**", "")
    return out


def load(run_dir, name):
    with open(os.path.join(run_dir, name), encoding="utf-8") as f:
        return json.load(f)


def file_of(url):
    return unquote(urlparse(url).path)


@unittest.skipIf(JOINTSIM is None, "usage: report_browser_test.py JOINTSIM ROOT")
class ReportBrowserTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="jointsim_report_")
        cls.single = os.path.join(cls.tmp, "lidar")
        run_sim(cls.single, "render.every=10", "render.samples=1", "render.width=640",
                "render.height=360", render=True)
        cls.seeds = [os.path.join(cls.tmp, "cmp", f"seed{s}") for s in (1, 2, 3)]
        for s, out in zip((1, 2, 3), cls.seeds):
            run_sim(out, f"seed={s}")
        cls.cmp = os.path.join(cls.tmp, "cmp")
        run_report(cls.single)
        run_report(*cls.seeds, "--out", cls.cmp)
        cls.packed = os.path.join(cls.tmp, "packed")
        run_report(cls.single, "--out", cls.packed, "--self-contained")
        cls.mailed = os.path.join(cls.tmp, "mailed")  # only the one file, elsewhere
        os.makedirs(cls.mailed)
        shutil.copy(os.path.join(cls.packed, "report.html"), cls.mailed)
        cls.browser = Chromium()
        cls.shots = os.environ.get("JOINTSIM_REPORT_SCREENSHOTS")

    @classmethod
    def tearDownClass(cls):
        cls.browser.close()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def open(self, folder, shot_name):
        page = self.browser.open("file://" + os.path.join(folder, "report.html"), WIDTH, HEIGHT)
        shot = os.path.join(self.shots or folder, shot_name)
        page.screenshot(shot)
        with open(shot, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertLessEqual(page.evaluate("document.documentElement.scrollWidth"), WIDTH,
                             "the page is wider than a laptop screen")
        return page

    # ------------------------------------------------------------ one model, two files

    def test_report_md_is_the_model(self):
        for run_dir in [self.single, *self.seeds]:
            m, t = load(run_dir, "metrics.json"), load(run_dir, "timings.json")
            model = markdown.render(tables.run_tables(m, t, markdown.run_facts(run_dir)))
            with open(os.path.join(run_dir, "report.md"), encoding="utf-8") as f:
                self.assertEqual(f.read(), model, run_dir)

    def assert_same_cells(self, page_dir, run_dirs):
        cells = page_cells(os.path.join(page_dir, "report.html")).cells
        for i, run_dir in enumerate(run_dirs):
            md = md_cells(run_dir)
            self.assertGreater(len(md), 150)
            for (table, row, col), text in md.items():
                self.assertEqual(cells.get((table, str(i), row, col)), text,
                                 f"{run_dir}: {table} / {row} / {col}")
            mine = {k: v for k, v in cells.items() if k[1] == str(i) and v}
            for (table, _, row, col), text in mine.items():
                self.assertEqual(md.get((table, row, col)), text, f"{table} {row} {col}")
        return cells

    def test_single_page_cells_equal_report_md(self):
        cells = self.assert_same_cells(self.single, [self.single])
        self.assertFalse([k for k in cells if k[1] == "delta"])

    def test_comparison_cells_equal_each_report_md(self):
        cells = self.assert_same_cells(self.cmp, self.seeds)
        checked = 0
        for (table, run, row, col), text in cells.items():
            if run != "delta" or not text:
                continue
            first, last = cells[(table, "0", row, col)], cells[(table, "2", row, col)]
            decimals = len(text.split(".")[1]) if "." in text else 0
            self.assertAlmostEqual(float(text), float(last) - float(first),
                                   delta=10 ** -decimals * 1.01, msg=f"{table} {row} {col}")
            checked += 1
        self.assertGreater(checked, 100)

    # ------------------------------------------------------------ in the browser

    def assert_table2(self, page, run_dirs):
        t2 = page.evaluate(TABLE2_JS)
        self.assertEqual([r["label"] for r in t2["rows"]], PAPER_ROWS)
        for r in t2["rows"]:
            for i, run_dir in enumerate(run_dirs):
                metrics_row = {x["name"]: x for x in load(run_dir, "metrics.json")
                               ["detection"]["rows"]}[r["label"]]
                mine = [(col, text) for run, col, text in r["cells"] if run == str(i)]
                self.assertEqual([c for c, _ in mine], PAPER_COLUMNS)
                for col, text in mine:
                    key, decimals = METRIC_OF[col]
                    value = metrics_row[key]
                    self.assertEqual(text, "–" if value is None else f"{value:.{decimals}f}",
                                     f"{run_dir} {r['label']} {col}")
        return t2

    def assert_images(self, page, minimum):
        images = page.evaluate(IMAGES_JS)
        self.assertGreaterEqual(len(images), minimum)
        self.assertEqual([i["src"] for i in images if not i["ok"] and i["visible"]], [],
                         "broken images")

    def test_single_run_in_chromium(self):
        page = self.open(self.single, "single.png")
        self.assert_table2(page, [self.single])
        self.assert_images(page, 6)  # the figures (and the videos' first frames for print)
        videos = page.evaluate(VIDEOS_JS)
        self.assertEqual(len(videos), 2)  # bird's-eye and chase
        for v in videos:
            self.assertTrue(os.path.isfile(file_of(v["src"])), v["src"])
            self.assertTrue(v["src"].startswith("file://" + self.single + "/frames/"), v)
            self.assertEqual((v["error"], v["width"]), (None, 640), v)
            self.assertGreaterEqual(v["ready"], 1, v)
        verdict = page.evaluate("document.querySelector('#verdict').innerText")
        self.assertIn("PASS", verdict)
        self.assertIn("perception lidar", verdict)
        self.assertIn("collisions.ego_total", verdict)
        self.assertNotIn(self.tmp, page.evaluate("document.body.innerText"))  # no absolute path

    def test_comparison_in_chromium(self):
        page = self.open(self.cmp, "comparison.png")
        t2 = self.assert_table2(page, self.seeds)
        self.assertEqual(t2["groups"], ["seed1", "seed2", "seed3", "Δ seed3 − seed1"])
        self.assert_images(page, 6)

    def test_links_relative_and_self_contained(self):
        for folder in (self.single, self.cmp):
            for link in page_cells(os.path.join(folder, "report.html")).links:
                self.assertFalse(urlparse(link).scheme or link.startswith("/"), link)
                self.assertTrue(os.path.exists(os.path.join(folder, link)), link)
        packed = page_cells(os.path.join(self.mailed, "report.html")).links
        self.assertTrue(all(x.startswith("data:") for x in packed if not x.endswith(".md")))
        page = self.open(self.mailed, "self_contained.png")
        self.assert_images(page, 6)
        videos = page.evaluate(VIDEOS_JS)
        self.assertGreaterEqual(len(videos), 1)
        self.assertEqual([(v["error"], v["width"]) for v in videos], [(None, 640)] * len(videos))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
