# expect: syntax_error\.yaml:4:41: expected .,. or .\]., but got .\}.
name: syntax_error
scenario: scenarios/ci/lidar_town01_short.yaml
grid: {lidar.range_stddev_m: [0.02, 0.05}
