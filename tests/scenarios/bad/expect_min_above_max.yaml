# expect: expect_min_above_max\.yaml:6:5: key 'expect\.ego\.mean_speed_mps\.max': min \(5\) must be <= max \(2\)
name: expect_min_above_max
expect:
  ego.mean_speed_mps:
    min: 5
    max: 2
