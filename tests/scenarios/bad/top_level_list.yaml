# expect: top_level_list\.yaml:2:1: the top level must be a map of keys, got a list
- name: top_level_list
- seed: 3
