# expect: tracker_gate_chi2_zero\.yaml:6:13: key 'perception\.tracker\.gate_chi2': gate_chi2 must be > 0, got 0
name: tracker_gate_chi2_zero
town: town01
perception:
  source: lidar
  tracker: {gate_chi2: 0}
