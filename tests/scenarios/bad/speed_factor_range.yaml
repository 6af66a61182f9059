# expect: speed_factor_range\.yaml:4:3: key 'traffic\.speed_factor_max': speed_factor_max must be in \(0, 2\], got 3
name: speed_factor_range
traffic:
  speed_factor_max: 3
