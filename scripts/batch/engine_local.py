"""The local engine: GNU parallel runs DIR/jobs.txt, one shell line per run.

`parallel --jobs N --joblog DIR/joblog.tsv`; the joblog gives each run's exit status and wall
time (jobs.ingest_joblog). Jobs' own output goes to DIR/logs/local.log.
"""

import os
import shutil
import subprocess
import time

from batch import jobs
from batch.marked_yaml import SweepError
from batch.progress import Progress

POLL_S = 1.0


def joblog_counts(path):
    """(rows, failed rows) of a joblog so far; failed: exit status other than 0 or 1."""
    try:
        with open(path, encoding="utf-8") as f:
            rows = [line.split("\t") for line in f.read().splitlines()[1:] if line]
    except OSError:
        return 0, 0
    failed = sum(1 for r in rows if len(r) > 7 and (r[6] not in ("0", "1") or r[7] != "0"))
    return len(rows), failed


def run(out_dir, pending, job_count):
    if not pending:
        return
    if shutil.which("parallel") is None:
        raise SweepError("GNU parallel not found (Debian package 'parallel'; scripts/setup)")
    joblog = os.path.join(out_dir, "joblog.tsv")
    argv = ["parallel", "--will-cite", "--jobs", str(job_count), "--joblog", joblog,
            "-a", os.path.join(out_dir, "jobs.txt")]
    progress = Progress(len(pending))
    with open(os.path.join(out_dir, "logs", "local.log"), "ab") as log:
        process = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT,
                                   stdin=subprocess.DEVNULL)
        try:
            while process.poll() is None:
                progress.update(*joblog_counts(joblog))
                time.sleep(POLL_S)
        except KeyboardInterrupt:
            process.terminate()
            process.wait()
            raise
    progress.update(*joblog_counts(joblog))
    progress.finish()
    jobs.ingest_joblog(out_dir)
