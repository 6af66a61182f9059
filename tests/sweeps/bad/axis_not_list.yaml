# expect: axis_not_list\.yaml:5:29: key 'grid\.perception\.latency_ticks': expected a list of values, got 2
name: axis_not_list
scenario: scenarios/ci/lidar_town01_short.yaml
grid:
  perception.latency_ticks: 2
