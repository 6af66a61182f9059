# The spin against the ego's speed (issue 14): E_theta and mIoU of Table II's rows with the
# spin off, on without de-skew and on with de-skew, the ego on car following (idm) at 0.5 to 2
# times town01's 8.33 m/s limit among 50 NPCs, on lidar perception; 4 speeds x 3 conditions x
# 3 seeds x 30 s (36 runs, about 5 min on 2 cores).
#   scripts/sweep scenarios/studies/deskew_speed.yaml --jobs 2 --out OUT
#   scripts/realism_study.py speed OUT [--figures DIR]
name: deskew_speed
scenario: scenarios/ci/lidar_town01_short.yaml
grid:
  ego.speed_factor: [0.5, 1.0, 1.5, 2.0]
zip:
  lidar.motion_distortion: [false, true, true]
  perception.deskew:       [false, false, true]
seeds: {from: 1, count: 3}
set: {duration_s: 30, ego.driver: idm}
expect:
  aggregate:
    detection.by_row.r15.recall: {mean_min: 0.5}
