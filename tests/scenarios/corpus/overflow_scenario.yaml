kind: scenario
name: overflow_scenario
terrain:
  soil: concrete-dry
duration: 2 s
inputs:
  drawbar_pull: 1e308 MN
