# expect: negative_duration\.yaml:3:1: key 'duration_s': duration_s must be >= 0, got -5
name: negative_duration
duration_s: -5
