# expect: negative_seed\.yaml:3:1: key 'seed': seed must be >= 0, got -7
name: negative_seed
seed: -7
