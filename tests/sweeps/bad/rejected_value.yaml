# expect: rejected_value\.yaml:5:38: key 'grid\.lidar\.range_stddev_m': range_stddev_m must be in \[0, 10\], got -0\.1 \(run 'range_stddev_m=-0\.1,seed=2'\)
name: rejected_value
scenario: scenarios/ci/lidar_town01_short.yaml
grid:
  lidar.range_stddev_m: [0.02, 0.05, -0.1]
seeds: {from: 2, count: 1}
