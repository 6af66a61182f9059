# expect: unknown_model\.yaml:6:7: key 'traffic\.models': unknown vehicle model 'bus' \(known: sedan
name: unknown_model
traffic:
  models:
    - sedan
    - bus
