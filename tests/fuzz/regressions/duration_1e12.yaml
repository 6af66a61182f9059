# expect: duration_ticks\.yaml:3:1: key 'duration_s': duration_s 1e\+12 s at dt_s 0\.05 s is 2e\+13 ticks, above the limit of 2000000 ticks
name: duration_ticks
duration_s: 1e12
