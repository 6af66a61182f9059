# expect: actor_inside_ego\.yaml:12:[0-9]+: key 'actors\.0\.ahead_of_ego_m': actor 'parked' \(van\) placed at .* overlaps the ego \(sedan\) at .*: it would collide at t = 0
name: actor_inside_ego
duration_s: 10
town: straight
traffic:
  vehicles: 0
ego:
  driver: planner
  spawn_lane: 0
  spawn_s_m: 20
actors:
  - {name: parked, model: van, ahead_of_ego_m: 0, speed_mps: 0}
