# expect: ring_over_capacity\.yaml:5:3: key 'traffic\.vehicles': .*room for
name: ring_over_capacity
town: ring
traffic:
  vehicles: 900
