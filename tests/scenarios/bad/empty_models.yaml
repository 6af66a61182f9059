# expect: empty_models\.yaml:4:3: key 'traffic\.models': models must list at least one vehicle model
name: empty_models
traffic:
  models: []
