# expect: speed_factor_inverted\.yaml:5:3: key 'traffic\.speed_factor_max': speed_factor_min \(1\.2\) must be <= speed_factor_max \(0\.9\)
name: speed_factor_inverted
traffic:
  speed_factor_min: 1.2
  speed_factor_max: 0.9
