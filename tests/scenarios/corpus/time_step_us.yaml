kind: scenario
name: time_step_us
terrain:
  soil: concrete-dry
duration: 2 s
time_step: 5 us
