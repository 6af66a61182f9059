"""Every tests/sweeps/bad/*.yaml: exit status 2, the located message on its first line
(`# expect: <Python regex>`), and nothing written."""

import glob
import os
import re
import tempfile
import unittest

import support

BAD = sorted(glob.glob(os.path.join(support.ROOT, "tests", "sweeps", "bad", "*.yaml")))


class BadSweepsTest(unittest.TestCase):
    def test_at_least_twelve_cases(self):
        self.assertGreaterEqual(len(BAD), 12)

    def test_each_is_rejected_with_a_located_message(self):
        for path in BAD:
            with self.subTest(os.path.basename(path)), tempfile.TemporaryDirectory() as tmp:
                with open(path, encoding="utf-8") as f:
                    first = f.readline().rstrip("\n")
                self.assertTrue(first.startswith("# expect: "), first)
                out = os.path.join(tmp, "out")
                result = support.sweep(os.path.relpath(path, support.ROOT), "--out", out)
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertRegex(result.stderr, re.compile(first[len("# expect: "):]))
                self.assertNotIn("Traceback", result.stderr)
                self.assertFalse(os.path.exists(out), "a rejected sweep wrote its folder")


if __name__ == "__main__":
    unittest.main()
