"""Unit tests of the batch layer on hand-made sweep files and metrics.json: expansion and ids,
message mapping, the resume rule, aggregation and its confidence intervals, junit.xml and the
baseline comparison, stopping what GNU parallel leaves of a session. No simulator runs."""

import json
import math
import os
import subprocess
import tempfile
import textwrap
import time
import unittest
import xml.etree.ElementTree as ET

import support  # noqa: F401 (sets sys.path)
from batch import aggregate, baseline, checks, engine_local, expand, figures, jobs, junit, sweepfile

kTol = 1e-9


def write(directory, name, text):
    path = os.path.join(directory, name)
    with open(path, "w", encoding="utf-8") as f:
        f.write(textwrap.dedent(text))
    return path


class SweepCase(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.scenario = write(self.dir, "base.yaml", "name: base\nseed: 4\n")

    def tearDown(self):
        self.tmp.cleanup()

    def sweep(self, body):
        path = write(self.dir, "sweep.yaml", f"name: s\nscenario: {self.scenario}\n" + body)
        return sweepfile.load_sweep(path, root=self.dir)


class ExpansionTest(SweepCase):
    def test_grid_is_the_cartesian_product_in_file_order(self):
        runs = expand.expand(self.sweep("grid:\n  a.x: [1, 2]\n  b.y: [0.5, 0.25, 0.1]\n"
                                        "seeds: {from: 3, count: 2}\n"))
        self.assertEqual(len(runs), 2 * 3 * 2)
        self.assertEqual(runs[0].id, "x=1,y=0.5,seed=3")
        self.assertEqual(runs[1].id, "x=1,y=0.5,seed=4")
        self.assertEqual(runs[-1].id, "x=2,y=0.1,seed=4")
        self.assertEqual(runs[-1].set_args(), ["a.x=2", "b.y=0.1", "seed=4"])

    def test_ids_are_stable_across_loads(self):
        body = "grid: {a.x: [1, 2]}\nzip: {b.y: [true, false], c.z: [low, high]}\n"
        first = [r.id for r in expand.expand(self.sweep(body))]
        self.assertEqual(first, [r.id for r in expand.expand(self.sweep(body))])
        self.assertEqual(first, ["x=1,y=true,z=low", "x=1,y=false,z=high",
                                 "x=2,y=true,z=low", "x=2,y=false,z=high"])

    def test_zip_columns_may_repeat_values_but_not_rows(self):
        runs = expand.expand(self.sweep("zip:\n  a.x: [false, true, true]\n"
                                        "  b.y: [false, false, true]\n"))
        self.assertEqual([r.id for r in runs],
                         ["x=false,y=false", "x=true,y=false", "x=true,y=true"])
        with self.assertRaises(sweepfile.SweepError):
            self.sweep("zip:\n  a.x: [1, 2, 1]\n  b.y: [0, 0, 0]\n")
        with self.assertRaises(sweepfile.SweepError):
            self.sweep("grid:\n  a.x: [1, 1]\n")

    def test_ambiguous_last_keys_use_the_full_path(self):
        runs = expand.expand(self.sweep("grid: {a.v: [1], b.v: [2]}\n"))
        self.assertEqual(runs[0].id, "a.v=1,b.v=2")

    def test_set_comes_first_and_expect_last(self):
        sweep = self.sweep("grid: {a.x: [1]}\nset: {duration_s: 3}\n"
                           "expect: {safety.min_gap_m: {min: 2}}\n")
        self.assertEqual(expand.expand(sweep)[0].set_args(),
                         ["duration_s=3", "a.x=1", "expect.safety.min_gap_m.min=2"])

    def test_values_reach_the_loader_as_yaml(self):
        self.assertEqual(expand.value_text({"enabled": False}), '{"enabled":false}')
        self.assertEqual(expand.value_text(0.1), "0.1")
        self.assertEqual(expand.id_text([1, 2]), "_1_2_")

    def test_validate_message_maps_to_the_grid_value(self):
        sweep = self.sweep("grid:\n  lidar.range_stddev_m: [0.02, -1]\n")
        run = expand.expand(sweep)[1]
        message = ("error: --set lidar.range_stddev_m=-1: key 'lidar.range_stddev_m': "
                   "range_stddev_m must be in [0, 10], got -1\n")
        self.assertEqual(checks.locate(run, message, sweep),
                         f"{sweep.file}:4:32: key 'grid.lidar.range_stddev_m': range_stddev_m "
                         "must be in [0, 10], got -1 (run 'range_stddev_m=-1')")


class ResumeRuleTest(SweepCase):
    def test_finished_needs_metrics_matching_params_and_a_result_exit(self):
        run = expand.expand(self.sweep("grid: {a.x: [1]}\n"))[0]
        out = os.path.join(self.dir, "out")
        directory = jobs.run_dir(out, run.id)
        os.makedirs(directory)
        self.assertFalse(jobs.is_finished(out, run))
        write(directory, "metrics.json", "{}")
        self.assertFalse(jobs.is_finished(out, run))  # no params.json
        with open(os.path.join(directory, "params.json"), "w", encoding="utf-8") as f:
            json.dump(jobs.params_of(run), f)
        self.assertTrue(jobs.is_finished(out, run))
        write(directory, "exit.json", '{"exit": 1, "wall_s": 2.0}')
        self.assertTrue(jobs.is_finished(out, run))  # a broken bound is a result
        write(directory, "exit.json", '{"exit": 134, "wall_s": 2.0}')
        self.assertFalse(jobs.is_finished(out, run))
        other = expand.expand(self.sweep("grid: {a.x: [1]}\nset: {b: 2}\n"))[0]
        self.assertEqual(other.id, run.id)
        self.assertFalse(jobs.is_finished(out, other))  # same id, other parameters
        # A run a signal stopped wrote its outputs for the ticks so far: not finished, even with
        # no exit status recorded (its engine was killed with it).
        os.remove(os.path.join(directory, "exit.json"))
        self.assertTrue(jobs.is_finished(out, run))
        write(directory, "metrics.json", '{"interrupted": {"signal": "SIGTERM", "at_s": 3.5}}')
        self.assertFalse(jobs.is_finished(out, run))


class StopSessionTest(unittest.TestCase):
    """engine_local.stop: the leader's end does not end a job it did not know of."""

    @staticmethod
    def sleeps(session_id):
        """The session's members, if every one of them is a `sleep` by now, else None."""
        pids = engine_local.session_members(session_id)
        try:
            names = [open(f"/proc/{pid}/comm", encoding="utf-8").read().strip() for pid in pids]
        except OSError:
            return None
        return pids if all(name == "sleep" for name in names) else None

    def leader(self, script):
        """A session leader running script, once it and its orphan are both `sleep`."""
        process = subprocess.Popen(["sh", "-c", script], start_new_session=True)
        self.addCleanup(lambda: engine_local.stop_session(process.pid, grace_s=0.0))
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            pids = self.sleeps(process.pid)
            if pids is not None and len(pids) == 2:
                return process
            time.sleep(0.02)
        self.fail(f"the session of {script!r} did not settle into two sleeps")

    def test_an_orphan_left_in_the_session_is_stopped(self):
        # The subshell's sleep is nobody's job: terminating the leader leaves it running.
        process = self.leader("(sleep 60 &); exec sleep 60")
        process.terminate()
        process.wait()
        self.assertEqual(len(engine_local.session_members(process.pid)), 1)
        self.assertEqual(engine_local.stop_session(process.pid), 1)
        self.assertEqual(engine_local.session_members(process.pid), [])

    def test_stop_ends_the_leader_and_its_orphans(self):
        process = self.leader("(sleep 60 &); exec sleep 60")
        engine_local.stop(process)
        self.assertIsNotNone(process.returncode)
        self.assertEqual(engine_local.session_members(process.pid), [])

    def test_one_that_ignores_sigterm_is_killed_after_the_grace(self):
        process = self.leader("(trap '' TERM; exec sleep 60) & exec sleep 60")
        process.terminate()
        process.wait()
        start = time.monotonic()
        self.assertEqual(engine_local.stop_session(process.pid, grace_s=0.5), 1)
        self.assertGreaterEqual(time.monotonic() - start, 0.5)
        deadline = time.monotonic() + 5  # SIGKILL is delivered asynchronously
        while engine_local.session_members(process.pid) and time.monotonic() < deadline:
            time.sleep(0.02)
        self.assertEqual(engine_local.session_members(process.pid), [])


class StatsTest(unittest.TestCase):
    def test_t_interval_by_hand(self):
        s = aggregate.stats([1.0, 2.0, 3.0, None])
        # n = 3, mean 2, s = 1, t(0.975, 2) = 4.302652729911275: half width 4.3027 / sqrt(3).
        half = 4.302652729911275 / math.sqrt(3)
        self.assertEqual(s["n"], 3)
        self.assertAlmostEqual(s["mean"], 2.0, delta=kTol)
        self.assertAlmostEqual(s["std"], 1.0, delta=kTol)
        self.assertAlmostEqual(s["ci95_low"], 2.0 - half, delta=1e-9)
        self.assertAlmostEqual(s["ci95_high"], 2.0 + half, delta=1e-9)
        self.assertEqual((s["min"], s["max"]), (1.0, 3.0))

    def test_one_value_has_no_interval(self):
        s = aggregate.stats([5.0])
        self.assertEqual((s["mean"], s["std"], s["ci95_low"]), (5.0, None, None))
        self.assertEqual(aggregate.stats([])["n"], 0)


def fake_run(out, run_id, seed, gap, exit_status, scenario="/s/base.yaml"):
    directory = jobs.run_dir(out, run_id)
    os.makedirs(directory)
    metrics = {"seed": seed, "state_hash": f"0x{seed:016x}", "safety": {"min_gap_m": gap},
               "collisions": {"ego_total": 0}}
    write(directory, "metrics.json", json.dumps(metrics))
    write(directory, "timings.json", json.dumps({"real_time_factor": 2.0}))
    write(directory, "exit.json", json.dumps({"exit": exit_status, "wall_s": 1.5}))
    if exit_status == 1:
        write(directory, "report.md", "| metric | min | max | value | verdict |\n"
              f"| safety.min_gap_m | 5.000 | – | {gap} | **FAIL** |\n")
    return {"id": run_id, "scenario": scenario, "axes": {"a.x": 1}, "seed": seed,
            "line": f"jointsim run {run_id}"}


class AggregateTest(unittest.TestCase):
    def test_rows_summary_junit_on_hand_made_runs(self):
        with tempfile.TemporaryDirectory() as out:
            state = {"name": "s", "axes": ["a.x"], "aggregate": [["safety.min_gap_m", "mean_min", 6.0]],
                     "runs": [fake_run(out, "x=1,seed=1", 1, 4.0, 1),
                              fake_run(out, "x=1,seed=2", 2, 6.0, 0),
                              fake_run(out, "x=1,seed=3", 3, 8.0, 0)]}
            os.remove(os.path.join(out, "runs", "x=1,seed=3", "metrics.json"))  # a crash
            rows = aggregate.collect(out, state)
            self.assertEqual([r["status"] for r in rows], ["bound_failed", "pass", "failed"])
            self.assertEqual(rows[0]["failed_bounds"], "safety.min_gap_m = 4.0 (min 5.000, max –)")
            self.assertEqual(rows[1]["timings.real_time_factor"], 2.0)
            summary = aggregate.summarise(rows, state["axes"])
            self.assertEqual(len(summary), 1)
            self.assertEqual(summary[0]["failed_runs"], 1)
            self.assertAlmostEqual(summary[0]["safety.min_gap_m.mean"], 5.0, delta=kTol)
            self.assertEqual(summary[0]["safety.min_gap_m.n"], 2)
            broken = aggregate.aggregate_failures(summary, state)
            self.assertEqual(broken, [("base.yaml,x=1", "safety.min_gap_m", "mean_min", 6.0, 5.0)])
            path = os.path.join(out, "junit.xml")
            junit.write(path, "s", rows, {}, broken)
            suite = ET.parse(path).getroot().find("testsuite")
            self.assertEqual((suite.get("tests"), suite.get("failures"), suite.get("errors")),
                             ("4", "2", "1"))
            first = suite.findall("testcase")[0]
            self.assertEqual(first.get("name"), "base.yaml:x=1,seed=1")
            self.assertIn("safety.min_gap_m", first.find("failure").get("message"))


class BaselineTest(unittest.TestCase):
    def row(self, state_hash, gap, recall):
        row = {f.key: None for f in figures.HEADLINE}
        row.update({"id": "r", "state_hash": state_hash, "safety.min_gap_m": gap,
                    "detection.by_row.r20.recall": recall})
        return row

    def test_identical_changed_and_regressed(self):
        tolerance = {f.key: f.tolerance for f in figures.DETERMINISTIC}
        old = {"r": {"id": "r", "state_hash": "0x1", "safety.min_gap_m": "5.0",
                     "detection.by_row.r20.recall": "0.95"}}
        table, regs = baseline.compare([self.row("0x1", 5.0, 0.95)], old, tolerance)
        self.assertEqual((table[0]["verdict"], regs), ("identical", {}))
        table, regs = baseline.compare([self.row("0x2", 5.2, 0.94)], old, tolerance)
        self.assertEqual(table[0]["verdict"], "changed")  # both within tolerance
        self.assertAlmostEqual(table[0]["safety.min_gap_m"], 0.2, delta=1e-9)
        table, regs = baseline.compare([self.row("0x2", 9.0, 0.90)], old, tolerance)
        self.assertEqual(table[0]["verdict"], "regressed")  # recall fell by 0.05 > 0.02
        self.assertEqual([r.figure for r in regs["r"]], ["detection.by_row.r20.recall"])
        self.assertEqual(baseline.compare([dict(self.row("0x3", 1, 1), id="new")], old,
                                          tolerance)[0][0]["verdict"], "new")


if __name__ == "__main__":
    unittest.main()
