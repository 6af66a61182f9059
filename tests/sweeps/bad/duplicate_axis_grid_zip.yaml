# expect: duplicate_axis_grid_zip\.yaml:7:30: key 'zip\.perception\.latency_ticks': duplicate axis: also in grid
name: duplicate_axis_grid_zip
scenario: scenarios/ci/lidar_town01_short.yaml
grid:
  perception.latency_ticks: [0, 2]
zip:
  perception.latency_ticks: [0, 4]
