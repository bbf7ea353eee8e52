kind: scenario
name: bad-rate
terrain:
  shape: tilt_table
  tilt_rate: 0 deg/s
  soil: concrete-dry
duration: 10 s
