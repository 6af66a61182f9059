# CI (planner on lidar perception): a queue of three vehicles stopped one behind another on the
# straight town, ahead of the ego. Past the first, each shows only its upper part over the one
# in front (and between them): perception must find all three (issue 16's occlusion case), and
# the ego stops behind the last without a phantom or a collision.
name: ci_stopped_queue_lidar
seed: 21
duration_s: 30
town: straight
traffic:
  vehicles: 0
ego:
  driver: planner
  spawn_lane: 0
  spawn_s_m: 20
  initial_speed_mps: 8
actors:
  - {name: last, model: sedan, ahead_of_ego_m: 60, speed_mps: 0}
  - {name: middle, model: hatchback, ahead_of_ego_m: 67, speed_mps: 0}
  - {name: first, model: van, ahead_of_ego_m: 74.5, speed_mps: 0}
perception:
  source: lidar
expect:
  collisions.ego_total: {max: 0}
  safety.phantom_blocking_ticks: {max: 0}
  safety.min_gap_m: {min: 4.5}
  # Measured (seed 21): R=20 recall 1.000, R=30 0.991 (0.675 before the occluded box was
  # placed along the line of sight), precision 1.000 / 0.999.
  detection.by_row.r20.recall: {min: 0.95}
  detection.by_row.r30.recall: {min: 0.95}
  detection.by_row.r30.precision: {min: 0.95}
