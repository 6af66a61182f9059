# expect: event_side_none\.yaml:7:49: key 'events\.0\.side': unknown value 'none' \(allowed: left, right\)
name: event_side_none
town: straight
actors:
  - {name: lead, ahead_of_ego_m: 30, speed_mps: 8}
events:
  - {at_s: 2, actor: lead, action: change_lane, side: none}
