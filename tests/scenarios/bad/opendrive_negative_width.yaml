# expect: negative_width\.xodr:16: road 1 lane -1: negative width -1\.5 m at s = 0
name: opendrive_negative_width
duration_s: 1
town: {opendrive: tests/maps/bad/negative_width.xodr}
