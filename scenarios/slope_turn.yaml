kind: scenario
name: slope_turn
description: "Turning uphill from along the contour on a 10 deg slope of firm sandy loam: steer held at 25 deg, speed ramped from 1 to 9 m/s until the tractor lifts a wheel, overturns to its first ground contact, or slides"
tractor: default-2wd
terrain:
  shape: plane
  slope: 10 deg
  uphill_azimuth: 90 deg   # the slope rises towards +y: the tractor, heading +x, has it on its left
  soil: sandy-loam-23-michigan
initial:
  x: 0 m
  y: 0 m
  heading: 0 deg
  speed: 1 m/s
duration: 50 s
drivers:
  speed:
    target:
      interpolation: linear
      keys: [[0 s, 1 m/s], [2 s, 1 m/s], [42 s, 9 m/s]]
inputs:
  # > 0 left: with the slope rising to the left this is the uphill turn. The downhill turn is the
  # same run with the steer to the right: --set inputs.steer=-25deg (slope_turn_map sweeps both).
  steer: 25 deg
stop:
  rollover_to_ground_contact: true   # record the rollover and go on to the first ground contact of the hull
