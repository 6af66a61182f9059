"""The Slurm engine on a real single-node cluster (scripts/slurm-local, as root) gives the same
runs.csv as the local engine (GNU parallel) for tests/sweeps/grid_2x2.yaml, state hashes
included; only wall-time columns may differ. Fails, never skips, when Slurm cannot start."""

import os
import shutil
import subprocess
import tempfile
import unittest

import support

SLURM_LOCAL = os.path.join(support.ROOT, "scripts", "slurm-local")
SWEEP_FILE = "tests/sweeps/grid_2x2.yaml"


class SlurmTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="jointsim-slurm-")
        env = dict(os.environ, JOINTSIM_SLURM_DIR=os.path.join(cls.dir, "cluster"))
        up = subprocess.run([SLURM_LOCAL, "up"], env=env, capture_output=True, text=True)
        if up.returncode != 0:
            shutil.rmtree(cls.dir, ignore_errors=True)
            raise RuntimeError(f"slurm-local up failed:\n{up.stdout}{up.stderr}")
        cls.env = dict(env, SLURM_CONF=os.path.join(cls.dir, "cluster", "slurm.conf"))

    @classmethod
    def tearDownClass(cls):
        subprocess.run([SLURM_LOCAL, "down"], env=cls.env, check=False)
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_slurm_matches_local(self):
        local_out = os.path.join(self.dir, "local")
        slurm_out = os.path.join(self.dir, "slurm")
        local = support.sweep(SWEEP_FILE, "--jobs", "2", "--out", local_out)
        self.assertEqual(local.returncode, 0, local.stderr)
        slurm = support.sweep(SWEEP_FILE, "--engine", "slurm", "--jobs", "2", "--out",
                              slurm_out, env=self.env)
        self.assertEqual(slurm.returncode, 0, slurm.stderr)
        print(slurm.stdout)
        with open(os.path.join(slurm_out, "sweep.sbatch"), encoding="utf-8") as f:
            script = f.read()
        self.assertIn("#SBATCH --array=0-7%2", script)
        self.assertIn("#SBATCH --cpus-per-task=1", script)
        self.assertEqual(len(os.listdir(os.path.join(slurm_out, "logs"))), 8)
        local_rows = support.read_csv(os.path.join(local_out, "runs.csv"))
        slurm_rows = support.read_csv(os.path.join(slurm_out, "runs.csv"))
        self.assertEqual(len(local_rows), 8)
        self.assertEqual(support.deterministic(local_rows), support.deterministic(slurm_rows))
        self.assertTrue(all(r["wall_s"] for r in slurm_rows))


if __name__ == "__main__":
    unittest.main()
