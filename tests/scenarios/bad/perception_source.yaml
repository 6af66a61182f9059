# expect: perception_source\.yaml:5:3: key 'perception\.source': unknown source 'radar'
name: perception_source
town: town01
perception:
  source: radar
