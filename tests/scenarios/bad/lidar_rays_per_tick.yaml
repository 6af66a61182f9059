# expect: lidar_rays_per_tick\.yaml:6:3: key 'lidar\.columns': 512 x 36000 = 18432000 lidar rays per tick \(about 1\.8 s of ray casting per tick at 100 ns per ray\), above the limit of 1e\+06; set lidar\.allow_expensive: true to run it anyway
name: lidar_rays_per_tick
lidar:
  pattern: uniform
  channels: 512
  columns: 36000
