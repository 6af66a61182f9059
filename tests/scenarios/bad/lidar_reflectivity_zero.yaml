# expect: lidar_reflectivity_zero\.yaml:7:7: key 'lidar\.materials\.reflectivity\.road': road must be in \(0, 1\], got 0
name: lidar_reflectivity_zero
town: straight
lidar:
  materials:
    reflectivity:
      road: 0
