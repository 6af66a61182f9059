# expect: too_many_vehicles\.yaml:4:3: key 'traffic\.vehicles': vehicles must be <= 1000, got 5000
name: too_many_vehicles
traffic:
  vehicles: 5000
