# expect: vehicles_not_integer\.yaml:4:3: key 'traffic\.vehicles': expected an integer, got 'many'
name: vehicles_not_integer
traffic:
  vehicles: many
