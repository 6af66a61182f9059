#!/usr/bin/env python3
"""scripts/check_includes can fail: on a temporary copy of the module folders it passes, then
each planted include that breaks one rule makes it exit 1 naming that file and line.

Usage: check_includes_test.py REPO_ROOT   (standard library only)
"""

import pathlib
import shutil
import subprocess
import sys
import tempfile

MODULES = ("core", "perception", "planning", "control", "sim")

# (file to plant in, include to plant, a phrase the checker's message must contain)
PLANTS = [
    ("core/pose2.h", "sim/town/town.h", "core includes nothing of ours"),
    ("core/pose2.h", "planning/planner_config.h", "core includes nothing of ours"),
    ("planning/speed_planner.cpp", "perception/pipeline.h", "includes only core and itself"),
    ("perception/pipeline.h", "sim/town/town.h", "never includes sim"),
    ("control/vehicle_controller.h", "sim/vehicle/vehicle_model.h", "never includes sim"),
    ("sim/common/atomic_file.h", "sim/town/town.h", "sim/common (rank 0) may not include sim/town"),
    ("sim/town/town.h", "sim/traffic/traffic.h", "sim/town (rank 1) may not include sim/traffic"),
    ("sim/lidar/cloud_io.cpp", "sim/output/trace.h", "may not include sim/output"),
    ("sim/traffic/lane_change.h", "sim/lidar/lidar.h", "the same rank as it"),
    ("sim/traffic/traffic.h", "sim/scenario/scenario.h", "may not include sim/scenario"),
    ("sim/lidar/lidar_config.h", "sim/town/town.h", "a config header includes only"),
    ("sim/traffic/traffic_config.h", "yaml-cpp/yaml.h>", "a config header includes only"),
    ("sim/newpart/thing.h", "sim/town/town.h", "is in no sim part of SIM_LAYERS"),
]


def run_checker(checker, root):
    result = subprocess.run([sys.executable, str(checker), str(root)], capture_output=True,
                            text=True, check=False)
    return result.returncode, result.stdout + result.stderr


def plant(root, path, include):
    """Appends the include to path (created if missing); returns its line number."""
    file = root / path
    file.parent.mkdir(parents=True, exist_ok=True)
    text = file.read_text(encoding="utf-8") if file.exists() else "#pragma once\n"
    if not text.endswith("\n"):
        text += "\n"
    line = f"#include <{include}\n" if include.endswith(">") else f'#include "{include}"\n'
    file.write_text(text + line, encoding="utf-8")
    return text.count("\n") + 1


def main(argv):
    repo = pathlib.Path(argv[1])
    checker = repo / "scripts" / "check_includes"
    failures = []
    with tempfile.TemporaryDirectory(prefix="check_includes_") as tmp:
        clean = pathlib.Path(tmp) / "clean"
        for module in MODULES:
            if (repo / module).is_dir():
                shutil.copytree(repo / module, clean / module)
        status, output = run_checker(checker, clean)
        if status != 0:
            failures.append(f"clean copy: exit {status}, expected 0\n{output}")
        for index, (path, include, phrase) in enumerate(PLANTS):
            copy = pathlib.Path(tmp) / f"plant{index}"
            shutil.copytree(clean, copy)
            line = plant(copy, path, include)
            status, output = run_checker(checker, copy)
            where = f"{path}:{line}:"
            if status != 1 or where not in output or phrase not in output:
                failures.append(f"{include} planted in {path}: exit {status}, expected 1 with "
                                f"'{where}' and '{phrase}'\n{output}")
            shutil.rmtree(copy)
    for failure in failures:
        print(failure)
    print(f"check_includes_test: {len(PLANTS) + 1 - len(failures)} of {len(PLANTS) + 1} cases pass")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
