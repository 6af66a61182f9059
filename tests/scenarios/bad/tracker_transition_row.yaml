# expect: tracker_transition_row\.yaml:8:20: key 'perception\.tracker\.imm\.transition\.ctrv_to_ca': the switching probabilities from ctrv must sum to at most 1, got 1\.1
name: tracker_transition_row
town: town01
perception:
  source: lidar
  tracker:
    imm:
      transition: {ctrv_to_ca: 0.6, ctrv_to_cv: 0.5}
