# expect: goal_lane_missing\.yaml:8:3: key 'ego\.goal_lane': no road lane 99999
name: goal_lane_missing
town: ring
traffic:
  vehicles: 5
ego:
  driver: planner
  goal_lane: 99999
