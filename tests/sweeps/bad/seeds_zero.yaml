# expect: seeds_zero\.yaml:4:25: key 'seeds\.count': expected an integer >= 1, got 0
name: seeds_zero
scenario: scenarios/ci/lidar_town01_short.yaml
seeds: {from: 1, count: 0}
