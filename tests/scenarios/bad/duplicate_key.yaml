# expect: duplicate_key\.yaml:5:3: key 'traffic\.vehicles': duplicate key \(first written at line 4\)
name: duplicate_key
traffic:
  vehicles: 10
  vehicles: 20
