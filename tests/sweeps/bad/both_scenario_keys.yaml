# expect: both_scenario_keys\.yaml:2:1: key 'scenario': exactly one of 'scenario' and 'scenarios' is required
name: both_scenario_keys
scenario: scenarios/ci/lidar_town01_short.yaml
scenarios: [scenarios/ci/*.yaml]
