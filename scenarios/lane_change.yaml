kind: scenario
name: lane_change
description: "ISO 3888-1 double lane change on a dry concrete road, closed-loop driver, 20 km/h"
tractor: default-2wd
terrain:
  shape: flat
  soil: concrete-dry
initial:
  x: -40 m
  y: 0 m
  heading: 0 deg
  speed: 20 km/h
duration: 30 s
time_step: 1 ms
output_rate: 100 Hz
drivers:
  speed:
    target: 20 km/h
  path:
    law: stanley      # follows the front axle along the lanes; pure pursuit cuts the S-bends
    preview: 3 m
    gain: 2/s
course:
  kind: iso3888-1
  start: [10 m, 0 m]
  vehicle_width: 2.1 m   # the default tractor over its rear tyres (1.60 m track + 0.345 m tyre) and mudguards
  offset: 3.5 m
stop:
  cone_hit: continue
video:
  fps: 30
  size: 1280x720
  camera: chase
