# Five simulated minutes in town01 among 50 vehicles, the planner-driven ego on random routes.
# Run with both perception sources side by side in one report:
#   scripts/compare_sources scenarios/town01_compare_5min.yaml
name: town01_compare_5min
seed: 2024
duration_s: 300
town: town01
traffic:
  vehicles: 50
ego:
  driver: planner
expect:
  collisions.ego_total: {max: 0}
