# CI: two minutes of town10 traffic (signalised downtown), 50 NPCs.
name: ci_town10_traffic_short
seed: 7
duration_s: 120
town: town10
traffic:
  vehicles: 50
expect:
  collisions.npc_npc: {max: 0}
  collisions.npc_static: {max: 0}
  collisions.ego_total: {max: 0}
  traffic.npc_mean_speed_mps: {min: 2.0}
