# expect: unknown_top_key\.yaml:4:1: key 'seed': unknown key \(allowed keys: name, scenario
name: unknown_top_key
scenario: scenarios/ci/lidar_town01_short.yaml
seed: 3
