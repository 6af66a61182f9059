# expect: render_zero_every\.yaml:5:3: key 'render\.every': every must be in \[1, 1000000\], got 0
name: render_zero_every
town: town01
render:
  every: 0
