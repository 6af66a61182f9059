# Ten simulated minutes in town01 among 50 vehicles with the planner driving on lidar
# perception (HDL-64E defaults, sigma = 2 cm). Run it beside the same drive on ground truth:
#   jointsim run scenarios/town01_lidar_10min.yaml
#   jointsim run scenarios/town01_lidar_10min.yaml --set perception.source=ground_truth --out out/town01_gt_10min
name: town01_lidar_10min
seed: 2024
duration_s: 600
town: town01
traffic:
  vehicles: 50
ego:
  driver: planner
perception:
  source: lidar
lidar: {}
expect:
  collisions.ego_total: {max: 0}
