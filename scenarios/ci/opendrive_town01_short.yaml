# CI: a minute of traffic on CARLA's own Town01 (assets/maps/Town01.xodr, OpenDRIVE), 50 NPCs
# and the ego on its lanes: no collisions, traffic keeps moving, the map loads without warnings.
name: ci_opendrive_town01_short
seed: 7
duration_s: 60
town: {opendrive: assets/maps/Town01.xodr}
traffic:
  vehicles: 50
expect:
  collisions.npc_npc: {max: 0}
  collisions.npc_static: {max: 0}
  collisions.ego_total: {max: 0}
  traffic.vehicles_stopped_over_90s: {max: 0}
  traffic.npc_mean_speed_mps: {min: 2.5}  # 3.0 m/s measured: every junction signalised, 3 phases
  town_warnings: {max: 0}
