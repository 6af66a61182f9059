# expect: ego_driver\.yaml:5:3: key 'ego\.driver': unknown driver 'planner' \(allowed: idm\)
name: ego_driver
ego:
  model: sedan
  driver: planner
