# expect: malformed\.xodr:10: malformed XML: 
name: opendrive_malformed
duration_s: 1
town: {opendrive: tests/maps/bad/malformed.xodr}
