# expect: unsupported_lidar\.yaml:4:1: key 'lidar': is not supported by this build yet
name: unsupported_lidar
town: straight
lidar:
  pattern: hdl64e
  columns: 1042
