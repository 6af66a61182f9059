"""jointsim's batch layer: suites and parameter sweeps of `jointsim run` processes.

It sits above the executable and never links the simulator: a sweep file is expanded into runs
with stable ids (expand), every run is validated with `jointsim validate` (checks), an engine
runs the job list (engine_local: GNU parallel, engine_slurm: a Slurm job array) with resume by
finished outputs (jobs), and the runs' metrics.json are merged into runs.csv, summary.csv,
junit.xml and report.html (aggregate, junit, report), optionally against a baseline (baseline).
"""
