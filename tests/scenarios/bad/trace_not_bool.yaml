# expect: trace_not_bool\.yaml:5:3: key 'output\.trace': expected a boolean
name: trace_not_bool
output:
  dir: out/x
  trace: sometimes
