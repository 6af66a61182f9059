# CI (planner, ground truth): on a two-lane downtown road a car overtakes on the left and cuts
# into the ego's lane a few metres ahead, then slows down.
name: ci_cut_in
seed: 13
duration_s: 25
town: town10
traffic:
  vehicles: 0
ego:
  driver: planner
  spawn_lane: 18
  spawn_s_m: 5
  initial_speed_mps: 7
actors:
  - {name: cutter, model: hatchback, ahead_of_ego_m: 8, side: left, speed_mps: 8.3}
events:
  - {at_s: 0.5, actor: cutter, action: change_lane, side: right, duration_s: 2.0}
  - {at_s: 2.5, actor: cutter, action: set_speed, speed_mps: 4, decel_mps2: 2.0}
expect:
  collisions.ego_total: {max: 0}
  safety.min_gap_m: {min: 3.0}
  ego.ticks_by_case.following: {min: 10}
