# CI (planner, ground truth): follow a lead car on the straight circuit that speeds up, slows
# down and then brakes hard at 6 m/s^2 to a stop. No collision; the gap never below d_buffer.
name: ci_follow_lead_speed_changes
seed: 11
duration_s: 55
town: straight
traffic:
  vehicles: 0
ego:
  driver: planner
  spawn_lane: 0
  spawn_s_m: 20
  initial_speed_mps: 6
actors:
  - {name: lead, model: sedan, ahead_of_ego_m: 35, speed_mps: 8}
events:
  - {at_s: 10, actor: lead, action: set_speed, speed_mps: 12, accel_mps2: 1.5}
  - {at_s: 25, actor: lead, action: set_speed, speed_mps: 5, decel_mps2: 2.0}
  - {at_s: 38, actor: lead, action: brake, decel_mps2: 6.0}
expect:
  collisions.ego_total: {max: 0}
  following_distance.min_m: {min: 4.9}   # d_buffer = 5 m, within 10 cm
  safety.min_gap_m: {min: 4.9}
  following_distance.samples: {min: 200}
