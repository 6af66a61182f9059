# expect: render_size\.yaml:5:3: key 'render\.height': height must be in \[16, 4096\], got 10000
name: render_size
render:
  width: 1280
  height: 10000
