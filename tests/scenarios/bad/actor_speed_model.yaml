# expect: actor_speed_model\.yaml:4:[0-9]+: key 'actors\.0\.speed_mps': speed_mps 50 m/s is beyond what the van model can do \(top speed 44 m/s\)
name: actor_speed_model
actors:
  - {name: fast, model: van, lane: 0, speed_mps: 50}
