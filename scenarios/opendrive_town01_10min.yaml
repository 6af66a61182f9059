# Ten simulated minutes on CARLA's Town01 (assets/maps/Town01.xodr, OpenDRIVE) among 50 NPCs,
# the ego on the planner with lidar perception; beside it the same drive on ground truth:
#   jointsim run scenarios/opendrive_town01_10min.yaml
#   jointsim run scenarios/opendrive_town01_10min.yaml --set perception.source=ground_truth --out out/opendrive_town01_gt_10min
name: opendrive_town01_10min
seed: 2024
duration_s: 600
town: {opendrive: assets/maps/Town01.xodr}
traffic:
  vehicles: 50
ego:
  driver: planner
perception:
  source: lidar
lidar: {}
expect:
  collisions.npc_npc: {max: 0}
  collisions.npc_static: {max: 0}
  collisions.ego_total: {max: 0}
  traffic.vehicles_stopped_over_90s: {max: 0}
