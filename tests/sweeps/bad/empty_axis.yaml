# expect: empty_axis\.yaml:5:25: key 'grid\.lidar\.range_stddev_m': an axis needs at least one value
name: empty_axis
scenario: scenarios/ci/lidar_town01_short.yaml
grid:
  lidar.range_stddev_m: []
