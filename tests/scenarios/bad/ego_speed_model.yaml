# expect: ego_speed_model\.yaml:5:3: key 'ego\.initial_speed_mps': initial_speed_mps 40 m/s is beyond what the truck model can do \(top speed 30 m/s\)
name: ego_speed_model
ego:
  model: truck
  initial_speed_mps: 40
