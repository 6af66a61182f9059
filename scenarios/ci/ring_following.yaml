# CI: a ring road packed with vehicles: pure IDM car following; the ego's gap must stay above
# the IDM standstill gap.
name: ci_ring_following
seed: 5
duration_s: 120
town: ring
traffic:
  vehicles: 14
ego:
  initial_speed_mps: 0
expect:
  collisions.npc_npc: {max: 0}
  collisions.ego_total: {max: 0}
  following_distance.min_m: {min: 1.5}
  ego.mean_speed_mps: {min: 2.0}
