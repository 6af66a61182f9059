# expect: tolerance_unknown\.yaml:6:5: key 'baseline\.tolerance\.detection\.by_row\.r20\.recal': unknown figure \(known: collisions\.ego_total
name: tolerance_unknown
scenario: scenarios/ci/lidar_town01_short.yaml
baseline:
  tolerance:
    detection.by_row.r20.recal: 0.01
