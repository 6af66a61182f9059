"""How report.html names the files it shows: a link relative to the page (the folder still
works when copied or served), or with --self-contained the file itself as a data: URI so one
file can go into a CI artifact or an e-mail. Standard library only.
"""

import base64
import os

MIME = {".png": "image/png", ".mp4": "video/mp4", ".md": "text/markdown"}
VIDEO_BUDGET_BYTES = 3_000_000  # self-contained: videos beyond this show their first frames


class Linker:
    def __init__(self, dest, self_contained):
        self.dest = dest
        self.self_contained = self_contained
        self.video_bytes = 0

    def path(self, target):
        """target: a path, or a bare file name of the page's own folder."""
        return target if os.path.dirname(target) else os.path.join(self.dest, target)

    def plain(self, target):
        """Always a relative link (for <a href>: not worth embedding)."""
        rel = os.path.relpath(self.path(target), self.dest)
        return rel.replace(os.sep, "/")

    def __call__(self, target):
        if not self.self_contained:
            return self.plain(target)
        full = self.path(target)
        with open(full, "rb") as f:
            data = base64.b64encode(f.read()).decode("ascii")
        mime = MIME.get(os.path.splitext(full)[1], "application/octet-stream")
        return f"data:{mime};base64,{data}"

    def video_ok(self, mp4):
        """Whether to show this video (always, when linked; within the budget, embedded)."""
        if not self.self_contained:
            return True
        size = os.path.getsize(mp4)
        if self.video_bytes + size > VIDEO_BUDGET_BYTES:
            return False
        self.video_bytes += size
        return True
