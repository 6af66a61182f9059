# expect: tracker_transition_row\.yaml:8:20: key 'perception\.tracker\.imm\.transition\.ctrv_to_ca': the row from ctrv must sum to 1, got 1\.05
name: tracker_transition_row
town: town01
perception:
  source: lidar
  tracker:
    imm:
      transition: {ctrv_to_ca: 0.06}
