kind: scenario
name: steady_circle
description: "ISO 4138 constant-radius circle (20 m, left) on dry concrete at 12 km/h"
tractor: default-2wd
terrain:
  shape: flat
  soil: concrete-dry
initial:
  x: -30 m
  speed: 12 km/h
duration: 40 s
drivers:
  speed:
    target: 12 km/h
  path:
    law: stanley
    preview: 2 m
    gain: 2/s
course:
  kind: circle
  start: [0 m, 0 m]
  radius: 20 m
  laps: 3
