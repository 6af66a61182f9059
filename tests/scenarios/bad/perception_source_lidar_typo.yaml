# expect: perception_source_lidar_typo\.yaml:5:3: key 'perception\.source': unknown source 'lidr' \(allowed: ground_truth, lidar\)
name: perception_source_lidar_typo
town: town01
perception:
  source: lidr
