# The default scenario: 10 simulated minutes of town01 (a country town like CARLA's Town01)
# with 50 NPC vehicles and the ego driven by the IDM baseline driver.
name: town01_traffic
seed: 1
duration_s: 600
dt_s: 0.05
town: town01
traffic:
  vehicles: 50
ego:
  model: sedan
  driver: idm
expect:
  collisions.npc_npc: {max: 0}
  collisions.ego_total: {max: 0}
  traffic.vehicles_stopped_over_90s: {max: 0}
