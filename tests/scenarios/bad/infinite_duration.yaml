# expect: infinite_duration\.yaml:3:1: key 'duration_s': expected a finite number, got '\.inf'
name: infinite_duration
duration_s: .inf
