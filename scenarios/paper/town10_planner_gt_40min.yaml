# The paper's motion planner verification in town10: 40 minutes of random routes downtown
# (limit 8.33 m/s, traffic lights) among 50 vehicles on ground-truth objects.
name: paper_town10_planner_gt_40min
seed: 2024
duration_s: 2400
town: town10
traffic:
  vehicles: 50
ego:
  driver: planner
perception:
  source: ground_truth
expect:
  collisions.ego_total: {max: 0}
  ego.red_light_violations: {max: 0}
