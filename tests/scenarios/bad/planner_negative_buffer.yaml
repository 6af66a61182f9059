# expect: planner_negative_buffer\.yaml:5:3: key 'planner\.d_buffer_m': d_buffer_m must be >= 0, got -2
name: planner_negative_buffer
town: town01
planner:
  d_buffer_m: -2
