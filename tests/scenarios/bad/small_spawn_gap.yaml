# expect: small_spawn_gap\.yaml:4:3: key 'traffic\.spawn_gap_m': spawn_gap_m must be >= 8 .*got 5
name: small_spawn_gap
traffic:
  spawn_gap_m: 5
