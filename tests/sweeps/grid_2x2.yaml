# The engines' test sweep: 2 x 2 grid x 2 seeds of 2 s of town01 on lidar perception (8 runs).
name: grid_2x2
scenario: scenarios/ci/lidar_town01_short.yaml
grid:
  lidar.range_stddev_m: [0.02, 0.08]
  perception.latency_ticks: [0, 2]
seeds: {from: 1, count: 2}
set: {duration_s: 2}
expect:
  collisions.ego_total: {max: 0}
