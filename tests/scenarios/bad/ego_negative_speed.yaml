# expect: ego_negative_speed\.yaml:4:3: key 'ego\.initial_speed_mps': initial_speed_mps must be in \[0, 70\] m/s .*got -3
name: ego_negative_speed
ego:
  initial_speed_mps: -3
