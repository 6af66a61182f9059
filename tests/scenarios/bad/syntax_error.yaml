# expect: syntax_error\.yaml:[0-9]+:[0-9]+: YAML syntax error
name: syntax_error
traffic:
  models: [sedan, van
  vehicles: 10
