# How the lidar's range noise and the perception latency change detection and driving: town01,
# 50 NPCs, the planner on lidar perception, 3 x 3 grid x 5 seeds x 60 s (45 runs).
#   scripts/sweep scenarios/studies/noise_latency.yaml --jobs 2
name: noise_latency
scenario: scenarios/ci/lidar_town01_short.yaml
grid:                                  # the cartesian product of every axis
  lidar.range_stddev_m: [0.02, 0.05, 0.10]
  perception.latency_ticks: [0, 2, 4]
zip: {}
seeds: {from: 1, count: 5}             # every grid point once per seed
set: {duration_s: 60}
expect:
  collisions.ego_total: {max: 0}
  aggregate:
    detection.by_row.r20.recall: {mean_min: 0.9}
