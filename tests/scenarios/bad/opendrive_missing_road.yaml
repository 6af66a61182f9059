# expect: missing_road\.xodr:5: road 1 links to road 7, which does not exist
name: opendrive_missing_road
duration_s: 1
town: {opendrive: tests/maps/bad/missing_road.xodr}
