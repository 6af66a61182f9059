# The paper's Table II (recall, mIoU, E_theta, E_v for R=20, R=15, Dyn.) and following
# distance, with 95 % confidence intervals over seeds: both towns x 10 seeds x 5 minutes with
# the planner driving on lidar perception among 50 vehicles (20 runs).
#   scripts/sweep scenarios/studies/paper_table2.yaml --jobs 2
name: paper_table2
scenario: scenarios/town01_lidar_main.yaml
grid:
  town: [town01, town10]
seeds: {from: 1, count: 10}
set:
  duration_s: 300
  render: {enabled: false}
expect:
  collisions.ego_total: {max: 0}
