# Sensor realism (issue 14): what the spin, fog and rain do to lidar detection and to the
# planner driving on it. Town01, 50 NPCs, the planner on lidar perception (the HDL-64E with
# materials), 11 conditions x 3 seeds x 60 s (33 runs, about 9 min on 2 cores):
#   - the spin off (a revolution frozen at the tick's end, as before), on without de-skew, on
#     with de-skew (the default, "clear");
#   - fog V = 200 / 100 / 50 m and rain 10 / 25 / 50 mm/h, spin and de-skew on;
#   - fog 100 m and rain 25 mm/h without perception's weather filter.
# Models: README, "Sensor realism". The table and figures:
#   scripts/sweep scenarios/studies/weather.yaml --jobs 2 --out OUT
#   scripts/realism_study.py weather OUT [--figures DIR]
name: weather
scenario: scenarios/ci/lidar_town01_short.yaml
grid: {}
zip:                                   # one condition per column
  lidar.motion_distortion:           [false, true,  true, true, true, true, true, true, true, true, true]
  perception.deskew:                 [false, false, true, true, true, true, true, true, true, true, true]
  lidar.weather.fog_visibility_m:    [0,     0,     0,    200,  100,  50,   0,    0,    0,    100,  0]
  lidar.weather.rain_mm_per_h:       [0,     0,     0,    0,    0,    0,    10,   25,   50,   0,    25]
  perception.weather_filter.enabled: [true,  true,  true, true, true, true, true, true, true, false, false]
seeds: {from: 1, count: 3}             # every condition once per seed
set: {duration_s: 60}
expect:
  aggregate:
    detection.by_row.r15.recall: {mean_min: 0.5}
