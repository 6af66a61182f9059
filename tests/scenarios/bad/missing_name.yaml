# expect: missing_name\.yaml: key 'name': is required
seed: 3
duration_s: 10
