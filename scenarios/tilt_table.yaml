kind: scenario
name: tilt_table
description: "Static stability of the default tractor on a tilt table (ISO 16231-2 style): parked, brakes on, its left side uphill, the platform tilted at 0.5 deg/s until the tractor overturns or slides"
tractor: default-2wd
terrain:
  shape: tilt_table
  soil: concrete-dry            # the platform: a hard surface, mu 0.8 (tan 38.7 deg)
  uphill_azimuth: 90 deg        # the platform's edge towards +y rises: the tractor, heading +x, has its left side uphill
  tilt_rate: 0.5 deg/s          # quasi-static
  tilt_hold: 2 s                # level while the tractor settles
  tilt_max: 50 deg
initial:
  x: 0 m
  y: 0 m
  heading: 0 deg
  speed: 0 m/s
duration: 110 s                 # 2 s level, then 50 deg at 0.5 deg/s takes 100 s
output_rate: 20/s
inputs:
  parking_brake:
    keys: [[0 s, 1]]
  throttle:
    keys: [[0 s, 0]]
