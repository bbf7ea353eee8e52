kind: scenario
name: step_steer
description: "ISO 7401-like step steer: 8 deg at t = 2 s from straight running at 20 km/h on dry concrete"
tractor: default-2wd
terrain:
  shape: flat
  soil: concrete-dry
initial:
  speed: 20 km/h
duration: 8 s
drivers:
  speed:
    target: 20 km/h
inputs:
  steer:
    interpolation: step
    keys: [[0 s, 0 deg], [2 s, 8 deg]]
