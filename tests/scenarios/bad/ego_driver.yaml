# expect: ego_driver\.yaml:5:3: key 'ego\.driver': unknown driver 'autopilot' \(allowed: planner, idm\)
name: ego_driver
ego:
  model: sedan
  driver: autopilot
