# expect: set_unknown_key\.yaml:4:39: key 'set\.traffic\.vehicle': unknown key \(allowed keys: vehicles
name: set_unknown_key
scenario: scenarios/ci/lidar_town01_short.yaml
set: {duration_s: 2, traffic.vehicle: 3}
