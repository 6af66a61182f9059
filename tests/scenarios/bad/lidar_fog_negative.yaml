# expect: lidar_fog_negative\.yaml:6:5: key 'lidar\.weather\.fog_visibility_m': fog_visibility_m must be in \[0, 100000\], got -50
name: lidar_fog_negative
town: straight
lidar:
  weather:
    fog_visibility_m: -50
