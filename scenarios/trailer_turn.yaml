kind: scenario
name: trailer_turn
description: "The default tractor with a loaded 5 t farm trailer on sandy loam: a 12 m left circle at 6 km/h, then at t = 30 s neutral and the trailer's brakes alone stop the combination"
tractor: default-2wd
trailer: farm-trailer-5t
terrain:
  shape: flat
  soil: sandy-loam-table-4.1
initial:
  x: -20 m
  speed: 6 km/h
duration: 36 s
drivers:
  speed:
    target:
      interpolation: step
      keys: [[0 s, 6 km/h], [30 s, 0 km/h]]   # the speed controller lets go of the throttle at 30 s
  path:
    law: stanley
    preview: 2 m
    gain: 2/s
inputs:
  gear:
    interpolation: step
    keys: [[0 s, 5], [30 s, 0]]               # neutral at 30 s: only the trailer brakes
  trailer_brake:
    interpolation: step
    keys: [[0 s, 0], [30 s, 0.6]]
course:
  kind: circle
  start: [0 m, 0 m]
  radius: 12 m
  laps: 2
video:
  camera: top      # the chase camera stands behind the trailer, which hides the tractor
