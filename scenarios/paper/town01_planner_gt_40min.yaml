# The paper's motion planner verification (section "Motion Planner Verification"): the ego
# drives random routes for 40 minutes in town01 among 50 vehicles on ground-truth objects.
# Posted limits up to 15 m/s ("adaptive"), v_init 6 m/s, waypoints every 2 m.
name: paper_town01_planner_gt_40min
seed: 2024
duration_s: 2400
town: town01
traffic:
  vehicles: 50
ego:
  driver: planner
perception:
  source: ground_truth
expect:
  collisions.ego_total: {max: 0}
  ego.red_light_violations: {max: 0}
