# expect: zip_same_row\.yaml:5:42: key 'zip': rows 1 and 3 are the same run: lidar\.range_stddev_m=0\.02, perception\.latency_ticks=0
name: zip_same_row
scenario: scenarios/ci/lidar_town01_short.yaml
zip:
  lidar.range_stddev_m:     [0.02, 0.05, 0.02]
  perception.latency_ticks: [0,    0,    0]
