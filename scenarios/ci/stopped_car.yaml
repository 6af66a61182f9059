# CI (planner, ground truth): a car stands in the ego's lane; the ego must stop behind it.
name: ci_stopped_car
seed: 12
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
  - {name: parked, model: van, ahead_of_ego_m: 90, speed_mps: 0}
expect:
  collisions.ego_total: {max: 0}
  safety.min_gap_m: {min: 4.9}
  ego.ticks_by_case.obstacle: {min: 40}
  ego.time_stopped_s: {min: 5}
