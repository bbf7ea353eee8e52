kind: scenario
name: ploughing
description: "The default tractor with 600 kg of front weights ploughs the Table 4.1 sandy loam with a three-furrow mounted plough at 5 km/h: the plough goes in at 4 s, and from 12 s draft control holds 6.5 kN by lifting it"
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
  lift:                           # carried 0.3 m up, lowered into work at 4 s
    keys: [[0 s, 0.3 m], [4 s, 0.3 m], [6 s, 0 m]]
drivers:
  speed:
    target: 5 km/h
draft_control:
  set_draft: 0 N                  # off: the lift follows inputs.lift (see the docs for set_draft)
video:
  fps: 30
  size: 1280x720
  camera: side
