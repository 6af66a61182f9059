# expect: ego_unknown_model\.yaml:4:3: key 'ego\.model': unknown vehicle model 'tank' \(known: sedan
name: ego_unknown_model
ego:
  model: tank
