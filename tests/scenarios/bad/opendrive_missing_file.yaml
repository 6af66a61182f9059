# expect: tests/maps/bad/no_such_map\.xodr: cannot open the OpenDRIVE map \(no such file\)
name: opendrive_missing_file
duration_s: 1
town: {opendrive: tests/maps/bad/no_such_map.xodr}
