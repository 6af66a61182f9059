# CI (planner, ground truth): at an unsignalised 4-way junction a car from the left drives
# straight through without yielding; the ego must see its swept box and let it pass.
name: ci_crossing_car
seed: 14
duration_s: 25
town: junction
traffic:
  vehicles: 0
ego:
  driver: planner
  spawn_lane: 16
  spawn_s_m: 20
  initial_speed_mps: 6
  goal_lane: 18
  goal_s_m: 60
actors:
  - {name: crosser, model: suv, lane: 4, s_m: 32, speed_mps: 8, ignore_junctions: true}
expect:
  collisions.ego_total: {max: 0}
  ego.ticks_by_case.obstacle: {min: 5}
  ego.route.completion_pct: {min: 99}
