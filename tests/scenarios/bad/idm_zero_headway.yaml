# expect: idm_zero_headway\.yaml:5:5: key 'traffic\.idm\.time_headway_s': time_headway_s must be > 0, got 0
name: idm_zero_headway
traffic:
  idm:
    time_headway_s: 0
