# The main job (scripts/run with no argument): one simulated minute in town01 among 50
# vehicles with the paper's planner driving on lidar perception (HDL-64E, the perception
# pipeline's confirmed tracks as obstacles); frames of both views every 10 ticks and their
# videos; then scripts/report.py writes Table I, Table II, safety, following distance and the
# figures to out/town01_lidar_main/report.html. The IDM baseline: scenarios/town01_traffic.yaml.
name: town01_lidar_main
seed: 2024
duration_s: 60
town: town01
traffic:
  vehicles: 50
ego:
  driver: planner
perception:
  source: lidar
lidar: {}
render:
  every: 10                   # 2 frames per simulated second of each view (video at 2 fps)
  width: 960
  height: 540
  views: [bev, chase]
  samples: 1                  # no multisampling: about twice as fast, for the 2-minute budget
  video: true
  bev: {metres_per_pixel: 0.1333}
expect:
  collisions.ego_total: {max: 0}
