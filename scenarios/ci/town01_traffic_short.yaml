# CI: two minutes of town01 traffic, 50 NPCs; no collisions, traffic keeps moving.
name: ci_town01_traffic_short
seed: 7
duration_s: 120
town: town01
traffic:
  vehicles: 50
expect:
  collisions.npc_npc: {max: 0}
  collisions.npc_static: {max: 0}
  collisions.ego_total: {max: 0}
  traffic.npc_mean_speed_mps: {min: 3.0}
