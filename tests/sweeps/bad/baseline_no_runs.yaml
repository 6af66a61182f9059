# expect: baseline_no_runs\.yaml:4:17: key 'baseline\.dir': no runs\.csv in '.*tests/sweeps' \(not a sweep's output\)
name: baseline_no_runs
scenario: scenarios/ci/lidar_town01_short.yaml
baseline: {dir: tests/sweeps}
