"""One progress line on a terminal (runs done / total, failed, ETA); nothing under CI."""

import os
import sys
import time


def wanted():
    return sys.stderr.isatty() and os.environ.get("CI", "").lower() != "true"


class Progress:
    def __init__(self, total, enabled=None):
        self.total = total
        self.start = time.monotonic()
        self.enabled = wanted() if enabled is None else enabled

    def update(self, done, failed):
        if not self.enabled or self.total == 0:
            return
        elapsed = time.monotonic() - self.start
        eta = "?" if done == 0 else f"{elapsed / done * (self.total - done):.0f} s"
        sys.stderr.write(f"\rsweep: {done}/{self.total} runs done, {failed} failed, ETA {eta}  ")
        sys.stderr.flush()

    def finish(self):
        if self.enabled and self.total:
            sys.stderr.write("\n")
