kind: scenario
name: sideslope
description: "Traverse across a 15 deg slope of firm sandy loam holding a straight line at 8 km/h"
tractor: default-2wd
terrain:
  shape: plane
  slope: 15 deg
  uphill_azimuth: 90 deg   # the slope rises towards +y: the tractor, heading +x, has it on its left
  soil: sandy-loam-23-michigan   # firm moist loam; on the loose Table 4.1 loam the 2WD tractor slides at 15 deg
initial:
  x: 0 m
  y: 0 m
  heading: 0 deg
  speed: 8 km/h
duration: 20 s
drivers:
  speed:
    target: 8 km/h
  path:
    law: stanley
    preview: 3 m
    gain: 2/s
    waypoints: [[-20 m, 0 m], [400 m, 0 m]]
course:
  kind: none
  centreline: [[-20 m, 0 m], [400 m, 0 m]]
stop:
  rollover_roll: 35 deg
