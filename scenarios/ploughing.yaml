kind: scenario
name: ploughing
description: "The default tractor with 600 kg of front weights ploughs the Table 4.1 sandy loam at 5 km/h with a three-furrow mounted plough, carried 0.3 m up at the start: draft control lowers it into the soil and holds its draft at 7 kN"
tractor: default-2wd
tractor_set:
  ballast.front_weights: 600 kg    # without it the plough leaves the front axle 19 % of the weight
terrain:
  shape: flat
  soil: sandy-loam-table-4.1
initial:
  x: 0 m
  heading: 0 deg
  speed: 0 km/h
duration: 30 s
implement: plough-3-furrow
inputs:
  steer: 0 deg
  lift: 0.3 m                     # the start; draft control moves it from there
drivers:
  speed:
    target: 5 km/h
draft_control:
  set_draft: 7 kN                 # the hitch lifts and lowers the plough to hold this draft
  band: 2 kN                      # a 2 kN error moves it at the full lift rate
video:
  fps: 30
  size: 1280x720
  camera: side
