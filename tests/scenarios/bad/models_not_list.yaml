# expect: models_not_list\.yaml:4:3: key 'traffic\.models': expected a list of strings, got 'truck'
name: models_not_list
traffic:
  models: truck
