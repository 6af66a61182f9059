# Five simulated minutes along esmini's curves.xodr: one 1.15 km two-lane road of lines, arcs
# and clothoid spirals (assets/maps/curves.xodr), turned round at both ends.
#   jointsim run scenarios/opendrive_curves_5min.yaml
name: opendrive_curves_5min
seed: 5
duration_s: 300
town: {opendrive: assets/maps/curves.xodr}
traffic:
  vehicles: 16
ego:
  driver: planner
perception:
  source: ground_truth
expect:
  collisions.npc_npc: {max: 0}
  collisions.npc_static: {max: 0}
  collisions.ego_total: {max: 0}
  traffic.vehicles_stopped_over_90s: {max: 0}
