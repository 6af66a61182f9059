# expect: unknown_top_key\.yaml:4:1: key 'duraton_s': unknown key \(allowed keys: name, seed, duration_s
name: unknown_top_key
seed: 1
duraton_s: 30
