# expect: expect_no_bounds\.yaml:4:3: key 'expect\.collisions\.npc_npc': an expect entry needs min and/or max
name: expect_no_bounds
expect:
  collisions.npc_npc: {}
