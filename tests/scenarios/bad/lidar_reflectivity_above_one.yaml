# expect: lidar_reflectivity_above_one\.yaml:8:7: key 'lidar\.materials\.reflectivity\.building': building must be in \(0, 1\], got 1\.2
name: lidar_reflectivity_above_one
town: straight
lidar:
  materials:
    reflectivity:
      road: 0.1
      building: 1.2
