# expect: lidar_bad_key\.yaml:6:3: key 'lidar\.range_m': unknown key \(allowed keys: pattern, channels,
name: lidar_bad_key
town: straight
lidar:
  pattern: hdl64e
  range_m: 100
