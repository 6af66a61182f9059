# CI (planner, ground truth): ninety seconds of downtown driving through signalised junctions
# among 20 NPCs; the ego stops at every red light and never enters on red.
name: ci_red_light
seed: 15
duration_s: 90
town: town10
traffic:
  vehicles: 20
ego:
  driver: planner
expect:
  collisions.ego_total: {max: 0}
  ego.red_light_violations: {max: 0}
  ego.time_held_by_red_s: {min: 5}
