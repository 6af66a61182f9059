# CI (planner on lidar perception): the stopped_car scene with the lidar and the perception
# pipeline in the loop. The ego stops behind the parked van as it does on ground truth, and the
# collision check of the same path on ground truth agrees with perception: no phantom blocker,
# and the van is missed only before its track is confirmed and while it is beyond the lidar's
# first returns.
name: ci_stopped_car_lidar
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
perception:
  source: lidar
expect:
  collisions.ego_total: {max: 0}
  safety.min_gap_m: {min: 4.5}
  safety.phantom_blocking_ticks: {max: 0}
  safety.missed_blocking_ticks: {max: 20}
  ego.time_stopped_s: {min: 5}
