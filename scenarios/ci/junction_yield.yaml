# CI: a single unsignalised 4-way junction under heavy load: the first-come reservation must
# let everybody through without a collision or a lock-up.
name: ci_junction_yield
seed: 3
duration_s: 180
town: junction
traffic:
  vehicles: 24
expect:
  collisions.npc_npc: {max: 0}
  collisions.ego_total: {max: 0}
  traffic.vehicles_stopped_over_90s: {max: 0}
  traffic.max_stopped_outside_red_s: {max: 60}
