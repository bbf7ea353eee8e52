kind: scenario
name: road_to_field
description: "Leaving a concrete road onto soft sandy loam in a right turn at 12 km/h"
tractor: default-2wd
terrain:
  shape: flat
  soil: sandy-loam-table-4.1
  zones:
    - name: road
      soil: concrete-dry
      rectangle: [[-100 m, -3 m], [200 m, 3 m]]
initial:
  x: -20 m
  speed: 12 km/h
duration: 20 s
drivers:
  speed:
    target: 12 km/h
  path:
    law: stanley
    preview: 3 m
    gain: 2/s
course:
  kind: circle
  start: [10 m, 0 m]
  radius: -25 m
  laps: 1
