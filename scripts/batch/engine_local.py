"""The local engine: GNU parallel runs DIR/jobs.txt, one shell line per run.

`parallel --jobs N --joblog DIR/joblog.tsv`; the joblog gives each run's exit status and wall
time (jobs.ingest_joblog). Jobs' own output goes to DIR/logs/local.log.
"""

import os
import shutil
import signal
import subprocess
import time

from batch import jobs
from batch.marked_yaml import SweepError
from batch.progress import Progress

POLL_S = 1.0
STRAY_GRACE_S = 30.0  # a SIGTERM'd run finishes its tick and writes its outputs in this time


def session_members(session_id):
    """Pids of the live (not zombie) processes in a session, from /proc/PID/stat."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", encoding="utf-8", errors="replace") as f:
                fields = f.read().rsplit(")", 1)[1].split()  # after the command's name
        except (OSError, IndexError):
            continue  # gone meanwhile
        # fields: state, ppid, pgrp, session, ...
        if len(fields) > 3 and fields[3] == str(session_id) and fields[0] != "Z":
            pids.append(int(entry))
    return pids


def stop_session(session_id, grace_s=STRAY_GRACE_S):
    """SIGTERM every process left in the session, wait up to grace_s for them to end, then
    SIGKILL what remains. Returns how many were signalled."""
    strays = session_members(session_id)
    for pid in strays:
        try:
            os.kill(pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
    deadline = time.monotonic() + grace_s
    while session_members(session_id) and time.monotonic() < deadline:
        time.sleep(0.05)
    for pid in session_members(session_id):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    return len(strays)


def stop(process):
    """Stops GNU parallel and every run it started. On SIGTERM parallel kills the jobs it knows
    of and exits, but a job it was starting at that moment is not yet among them and runs on
    (about 3 % of the time with short jobs): parallel leads its own session, which every job
    inherits (a job's own process group does not leave it), so what is left of the session is
    stopped after it."""
    process.terminate()
    process.wait()
    stop_session(process.pid)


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
                                   stdin=subprocess.DEVNULL, start_new_session=True)
        try:
            while process.poll() is None:
                progress.update(*joblog_counts(joblog))
                time.sleep(POLL_S)
        except KeyboardInterrupt:
            stop(process)
            raise
    progress.update(*joblog_counts(joblog))
    progress.finish()
    jobs.ingest_joblog(out_dir)
