# expect: zip_length\.yaml:5:3: key 'zip': zip axes must have the same length \(lidar\.range_stddev_m: 3, perception\.latency_ticks: 2\)
name: zip_length
scenario: scenarios/ci/lidar_town01_short.yaml
zip:
  lidar.range_stddev_m: [0.02, 0.05, 0.10]
  perception.latency_ticks: [0, 2]
