# expect: zero_dt\.yaml:4:1: key 'dt_s': dt_s must be > 0, got 0
name: zero_dt
duration_s: 10
dt_s: 0
