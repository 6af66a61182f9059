# expect: lidar_reflectivity_unknown_class\.yaml:7:7: key 'lidar\.materials\.reflectivity\.asfalt': unknown key \(allowed keys: road, sidewalk, ground, building,
name: lidar_reflectivity_unknown_class
town: straight
lidar:
  materials:
    reflectivity:
      asfalt: 0.1
