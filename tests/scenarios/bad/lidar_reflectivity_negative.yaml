# expect: lidar_reflectivity_negative\.yaml:6:20: key 'lidar\.materials\.reflectivity\.paint_black': paint_black must be in \(0, 1\], got -0\.1
name: lidar_reflectivity_negative
town: straight
lidar:
  materials:
    reflectivity: {paint_black: -0.1}
