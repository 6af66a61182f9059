# expect: stray_comma\.yaml:2:3: YAML syntax error: unexpected character \(a ',' outside
  , Side]
