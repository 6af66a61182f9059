# expect: event_speed_physical\.yaml:6:[0-9]+: key 'events\.0\.speed_mps': speed_mps must be in \[0, 70\] m/s .*got 100
name: event_speed_physical
actors:
  - {name: a, lane: 0}
events:
  - {at_s: 1, actor: a, action: set_speed, speed_mps: 100}
