# expect: ego_speed_physical\.yaml:4:3: key 'ego\.initial_speed_mps': initial_speed_mps must be in \[0, 70\] m/s .*got 200
name: ego_speed_physical
ego:
  initial_speed_mps: 200
