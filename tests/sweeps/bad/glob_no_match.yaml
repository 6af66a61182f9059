# expect: glob_no_match\.yaml:3:13: key 'scenarios': glob matches no file: 'scenarios/ci/no_such_\*\.yaml'
name: glob_no_match
scenarios: [scenarios/ci/no_such_*.yaml]
