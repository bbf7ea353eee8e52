kind: scenario
name: brake_in_turn
description: "Braking in a 30 m left turn on dry concrete: steady at 18 km/h, then half service brake at t = 10 s"
tractor: default-2wd
terrain:
  shape: flat
  soil: concrete-dry
initial:
  x: -30 m
  speed: 18 km/h
duration: 16 s
drivers:
  speed:
    target:
      interpolation: step
      keys: [[0 s, 18 km/h], [10 s, 0 km/h]]   # the speed controller lets go of the throttle at 10 s
  path:
    law: stanley
    preview: 2 m
    gain: 2/s
inputs:
  service_brake:
    interpolation: step
    keys: [[0 s, 0], [10 s, 0.5]]
course:
  kind: circle
  start: [0 m, 0 m]
  radius: 30 m
  laps: 2
