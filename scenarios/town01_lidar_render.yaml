# Thirty simulated seconds in town01 among 50 vehicles with the planner driving on lidar
# perception, rendered: a bird's-eye and a chase frame every 5 ticks (4 per simulated second)
# to out/town01_lidar_render/frames/{bev,chase}_NNNNNN.png, and {bev,chase}.mp4 via ffmpeg.
#   jointsim run scenarios/town01_lidar_render.yaml
# Any other scenario renders with its defaults on `jointsim run FILE --render`.
name: town01_lidar_render
seed: 2024
duration_s: 30
town: town01
traffic:
  vehicles: 50
perception:
  source: lidar
lidar: {}
render:
  every: 5                    # ticks between frames (the video plays at 20 / 5 = 4 fps)
  width: 1280
  height: 720
  views: [bev, chase]
  points: height              # height | label (the class the ray hit)
  samples: 4                  # multisample anti-aliasing: 1 (twice as fast), 2 or 4
  video: true
  bev: {metres_per_pixel: 0.1, centre_ahead_m: 0}
  chase: {distance_m: 10, height_m: 5, look_ahead_m: 8, fov_deg: 60}
expect:
  collisions.ego_total: {max: 0}
