# expect: unknown_idm_key\.yaml:6:5: key 'traffic\.idm\.delta': unknown key \(allowed keys: time_headway_s
name: unknown_idm_key
traffic:
  vehicles: 10
  idm:
    delta: 4
