# expect: expect_unknown_bound\.yaml:4:30: key 'expect\.collisions\.total\.below': unknown key \(allowed keys: min, max\)
name: expect_unknown_bound
expect:
  collisions.total: {max: 0, below: 1}
