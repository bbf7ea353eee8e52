kind: scenario
name: stall_in_turn
description: "Table 4.1 sandy loam, 12.4 kN drawbar pull, steer ramped up at constant governed engine speed until the tractor stalls"
tractor: default-2wd
terrain:
  shape: flat
  soil: sandy-loam-table-4.1
initial:
  speed: 1.5 m/s
duration: 40 s
inputs:
  throttle: 0.8            # governed engine speed held
  gear: 2
  steer:                   # ramped from straight ahead to the stop
    interpolation: linear
    keys: [[3 s, 0 deg], [38 s, 40 deg]]
  drawbar_pull: 12.4 kN    # a constant pull at the hitch; the stall map sweeps it
stop:
  stall:
    speed_below: 0.1 m/s
    slip_above: 0.9
    hold: 1 s
    stop: true
