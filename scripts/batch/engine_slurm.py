"""The Slurm engine: one array task per line of DIR/jobs.txt, submitted with sbatch.

DIR/sweep.sbatch runs task i's line (line i + 1 of jobs.txt) exactly as the local engine would
and records its exit status and wall time in runs/<id>/exit.json; output per task goes to
DIR/logs/<i>.out. Nothing Slurm-specific reaches the runs.
"""

import os
import shlex
import shutil
import subprocess

from batch import atomic
from batch.marked_yaml import SweepError

SBATCH = """#!/bin/bash
#SBATCH --job-name={name}
#SBATCH --array=0-{last}%{max_parallel}
#SBATCH --cpus-per-task={threads}
#SBATCH --output={logs}/%a.out
{partition}# Written by scripts/sweep: task i runs line i + 1 of jobs.txt (run id in job_ids.txt).
set -u
out={out}
n=$((SLURM_ARRAY_TASK_ID + 1))
line=$(sed -n "${{n}}p" "$out/jobs.txt")
id=$(sed -n "${{n}}p" "$out/job_ids.txt")
cd {root}
start=$(date +%s.%N)
bash -c "$line"
status=$?
end=$(date +%s.%N)
record="$out/runs/$id/exit.json"
awk -v s="$status" -v a="$start" -v b="$end" \\
  'BEGIN {{ printf "{{\\"exit\\": %d, \\"wall_s\\": %.3f}}\\n", s, b - a }}' >"$record.tmp"
mv "$record.tmp" "$record"
exit "$status"
"""


def write_script(out_dir, name, count, threads, max_parallel, partition, root):
    path = os.path.join(out_dir, "sweep.sbatch")
    text = SBATCH.format(
        name=shlex.quote(f"jointsim-{name}"), last=count - 1, max_parallel=max_parallel,
        threads=threads, logs=shlex.quote(os.path.join(os.path.abspath(out_dir), "logs")),
        partition=f"#SBATCH --partition={partition}\n" if partition else "",
        out=shlex.quote(os.path.abspath(out_dir)), root=shlex.quote(root))
    atomic.write_text(path, text)
    os.chmod(path, 0o755)
    return path


def run(out_dir, pending, name, threads, max_parallel, partition, root, wait=True):
    """Submits the array; with wait, returns when every task has ended. Returns the job id."""
    if not pending:
        return None
    if shutil.which("sbatch") is None:
        raise SweepError("sbatch not found (Debian package 'slurm-wlm'; scripts/slurm-local up)")
    script = write_script(out_dir, name, len(pending), threads, max_parallel, partition, root)
    argv = ["sbatch", "--parsable"] + (["--wait"] if wait else []) + [script]
    result = subprocess.run(argv, capture_output=True, text=True, check=False)
    job_id = result.stdout.strip().split(";")[0]
    # With --wait sbatch exits with the array's highest exit status: 1 (a bound failed) is a
    # result; crashes show in each run's exit.json. Only a refused submission is an error here.
    if not job_id:
        raise SweepError(f"sbatch {script} failed: {result.stderr.strip()}")
    return job_id
