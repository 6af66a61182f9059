# expect: duplicate_axis\.yaml:6:3: key 'grid\.lidar\.range_stddev_m': duplicate key \(first at line 5\)
name: duplicate_axis
scenario: scenarios/ci/lidar_town01_short.yaml
grid:
  lidar.range_stddev_m: [0.02, 0.05]
  lidar.range_stddev_m: [0.10]
