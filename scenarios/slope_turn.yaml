kind: scenario
name: slope_turn
description: "Mowing on a slope: the default tractor with a 2.4 m mounted mower at work turns uphill from along the contour of a 10 deg slope of firm sandy loam: steer held at 25 deg, speed ramped from 1 to 9 m/s over 160 s until the tractor lifts a wheel, overturns to its first ground contact, or slides"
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
duration: 170 s
implement: mower-2.4m             # 480 kg on the three-point hitch, mowing (lift 0): 1.2 kN of draft
drivers:
  speed:
    target:
      interpolation: linear
      keys: [[0 s, 1 m/s], [2 s, 1 m/s], [162 s, 9 m/s]]   # 0.05 m/s a second: a lap (10-30 s) adds 0.5-1.5 m/s
inputs:
  # > 0 left: with the slope rising to the left this is the uphill turn. The downhill turn is the
  # same run with the steer to the right: --set inputs.steer=-25deg (slope_turn_map sweeps both).
  steer: 25 deg
  # Shifted up as the speed rises (a driver's choice): in top gear from the start the 50 kW
  # tractor stalls climbing a 15 deg slope at 1-2 m/s.
  gear:
    interpolation: step
    keys: [[0 s, 6], [42 s, 7], [90 s, 8]]   # at 3 and 5.4 m/s
stop:
  rollover_to_ground_contact: true   # record the rollover and go on to the first ground contact of the hull
