# Five simulated minutes through esmini's signalised 4-way junction (fabriksgatan, paramPoly3
# roads; assets/maps/fabriksgatan_traffic_lights.xodr). Its four arms end open: drivers turn
# round at the ends (turnaround connectors) and come back to the junction.
#   jointsim run scenarios/opendrive_fabriksgatan_5min.yaml
name: opendrive_fabriksgatan_5min
seed: 11
duration_s: 300
town: {opendrive: assets/maps/fabriksgatan_traffic_lights.xodr}
traffic:
  vehicles: 12
ego:
  driver: planner
perception:
  source: ground_truth
expect:
  collisions.npc_npc: {max: 0}
  collisions.npc_static: {max: 0}
  collisions.ego_total: {max: 0}
  traffic.vehicles_stopped_over_90s: {max: 0}
