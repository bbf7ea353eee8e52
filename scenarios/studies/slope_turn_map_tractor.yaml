kind: study
name: slope_turn_map_tractor
description: "Critical speed of the default tractor alone (slope_turn with its mower taken off) against slope and steer: slope_turn on firm sandy loam (steer held, speed ramped from 1 to 9 m/s over 2-162 s) until the first wheel lifts or the rear axle slides; steer > 0 turns uphill from along the contour, < 0 downhill"
scenario: ../slope_turn.yaml
set:
  implement: ""                 # the tractor alone: slope_turn_map has it with the mower
grid:                           # the cartesian product, first key outermost
  inputs.steer: [-35 deg, -25 deg, -15 deg, 15 deg, 25 deg, 35 deg]
  terrain.slope: [0 deg, 3 deg, 5 deg, 8 deg, 10 deg, 12 deg, 15 deg]
# A case that neither lifts a wheel nor slides before the end (9 m/s) has an empty critical speed.
metrics: [critical_speed_mps, lift_off_speed_mps, lift_off_lateral_acceleration_mps2, lift_off_roll_rad,
          lift_off_load_transfer_ratio, lift_off_wheel, lift_off_time_s, slide_off_time_s, end_time_s]
plot:
  x: terrain.slope
  y: critical_speed_mps
  series: inputs.steer
  x_label: "slope (deg)"
  y_label: "critical speed: first wheel lift-off or slide-off (m/s)"
  title: "slope_turn, tractor alone: critical speed against slope and steer (> 0 uphill turn, < 0 downhill)"
