# expect: expect_unknown_figure\.yaml:5:26: key 'expect\.safety\.min_gapm': no numeric metric 'safety\.min_gapm' in metrics\.json
name: expect_unknown_figure
scenario: scenarios/ci/lidar_town01_short.yaml
expect:
  safety.min_gapm: {min: 1}
