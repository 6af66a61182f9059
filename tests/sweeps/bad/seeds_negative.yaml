# expect: seeds_negative\.yaml:5:10: key 'seeds\.count': expected an integer >= 1, got -3
name: seeds_negative
scenario: scenarios/ci/lidar_town01_short.yaml
seeds:
  count: -3
