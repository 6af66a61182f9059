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
  # Issue 16's bars, also checked on seeds 8 and 9 (tests/scenarios/CMakeLists.txt). Measured,
  # seeds 7 / 8 / 9: Dyn. R=20 E_v 0.058 / 0.085 / 0.118 m/s, Dyn. R=15 0.064 / 0.093 / 0.142,
  # R=20 MOTA 0.996 / 0.993 / 0.985, heading error std 0.98 / 1.11 / 0.59 deg.
  detection.by_row.dyn_r20.speed_err_mean: {max: 0.15}
  detection.by_row.dyn_r15.speed_err_mean: {max: 0.15}
  detection.by_row.r20.tracking.mota: {min: 0.95}
  detection.by_row.r20.heading_err_deg_std: {max: 3.0}
