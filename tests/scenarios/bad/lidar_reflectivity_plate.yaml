# expect: lidar_reflectivity_plate\.yaml:7:7: key 'lidar\.materials\.reflectivity\.plate': plate must be in \(0, 10\], got 11
name: lidar_reflectivity_plate
town: straight
lidar:
  materials:
    reflectivity:
      plate: 11
