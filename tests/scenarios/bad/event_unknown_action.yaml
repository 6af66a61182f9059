# expect: event_unknown_action\.yaml:8:28: key 'events\.0\.action': unknown value 'teleport' \(allowed: set_speed, brake, change_lane\)
name: event_unknown_action
town: straight
actors:
  - {name: lead, ahead_of_ego_m: 30, speed_mps: 8}
events:
  # an unknown action used to be taken for a lane change
  - {at_s: 2, actor: lead, action: teleport}
