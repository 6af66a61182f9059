# expect: unsupported_geometry\.xodr:8: road 1: unsupported geometry <bezier>
name: opendrive_unsupported_geometry
duration_s: 1
town: {opendrive: tests/maps/bad/unsupported_geometry.xodr}
