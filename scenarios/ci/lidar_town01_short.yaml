# CI: 20 s of town01 traffic (50 NPCs) with the planner driving on lidar perception: the
# HDL-64E (defaults) scanned every tick, the perception pipeline's confirmed tracks as the
# obstacles. No ego collisions; the determinism test runs it with 1 and 2 threads.
name: ci_lidar_town01_short
seed: 7
duration_s: 20
town: town01
traffic:
  vehicles: 50
perception:
  source: lidar
lidar:
  pattern: hdl64e
expect:
  collisions.ego_total: {max: 0}
