# expect: lidar_min_range\.yaml:6:3: key 'lidar\.min_range_m': min_range_m = 120: must be in \[0, max_range_m\)
name: lidar_min_range
town: straight
lidar:
  max_range_m: 100
  min_range_m: 120
