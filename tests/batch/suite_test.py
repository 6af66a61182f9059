"""scenarios/studies/ci_suite.yaml through scripts/sweep, shortened to 3 s per scenario:
junit.xml has one testcase per CI scenario, a failure exactly for each run that broke a bound."""

import glob
import os
import tempfile
import unittest
import xml.etree.ElementTree as ET

import support


class SuiteTest(unittest.TestCase):
    def test_ci_suite_writes_junit(self):
        scenarios = glob.glob(os.path.join(support.ROOT, "scenarios", "ci", "*.yaml"))
        with tempfile.TemporaryDirectory() as tmp:
            result = support.sweep("scenarios/studies/ci_suite.yaml", "--set", "duration_s=3",
                                   "--jobs", "2", "--out", tmp)
            self.assertIn(result.returncode, (0, 1), result.stderr)
            rows = support.read_csv(os.path.join(tmp, "runs.csv"))
            suite = ET.parse(os.path.join(tmp, "junit.xml")).getroot().find("testsuite")
            cases = suite.findall("testcase")
            self.assertEqual(len(cases), len(scenarios))
            self.assertEqual(len(rows), len(scenarios))
            names = {c.get("name") for c in cases}
            self.assertEqual(names, {f"{r['scenario']}:{r['id']}" for r in rows})
            failed = {f"{r['scenario']}:{r['id']}" for r in rows if r["status"] != "pass"}
            flagged = {c.get("name") for c in cases if c.findall("failure") or c.findall("error")}
            self.assertEqual(flagged, failed)
            self.assertEqual(int(suite.get("tests")), len(scenarios))
            self.assertEqual(result.returncode, 1 if failed else 0)
            self.assertTrue(all(r["state_hash"].startswith("0x") for r in rows))
            self.assertTrue(os.path.isfile(os.path.join(tmp, "report.html")))


if __name__ == "__main__":
    unittest.main()
