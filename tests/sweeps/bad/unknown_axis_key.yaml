# expect: unknown_axis_key\.yaml:5:25: key 'grid\.lidar\.range_stdev_m': unknown key \(allowed keys: pattern
name: unknown_axis_key
scenario: scenarios/ci/lidar_town01_short.yaml
grid:
  lidar.range_stdev_m: [0.02, 0.05]
