# expect: lidar_rain_negative\.yaml:6:5: key 'lidar\.weather\.rain_mm_per_h': rain_mm_per_h must be in \[0, 500\], got -1
name: lidar_rain_negative
town: straight
lidar:
  weather:
    rain_mm_per_h: -1
