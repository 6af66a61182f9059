# expect: map_filter_cell_zero\.yaml:6:31: key 'perception\.map_filter\.cell_m'
name: map_filter_cell_zero
town: town01
perception:
  source: lidar
  map_filter: {enabled: true, cell_m: 0}
