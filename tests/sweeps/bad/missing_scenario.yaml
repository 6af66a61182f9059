# expect: missing_scenario\.yaml:3:11: key 'scenario': no such file: 'scenarios/ci/no_such_scenario\.yaml'
name: missing_scenario
scenario: scenarios/ci/no_such_scenario.yaml
