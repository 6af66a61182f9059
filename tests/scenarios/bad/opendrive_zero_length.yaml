# expect: zero_length\.xodr:4: road 1 has zero length
name: opendrive_zero_length
duration_s: 1
town: {opendrive: tests/maps/bad/zero_length.xodr}
