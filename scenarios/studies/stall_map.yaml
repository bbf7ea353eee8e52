kind: study
name: stall_map
description: "Critical steer angle of the default tractor against drawbar pull on three soils: stall_in_turn (steer ramped from 0 to 40 deg over 3-38 s at governed engine speed in 2nd gear) until the driven wheels spin with the tractor stopped"
scenario: ../stall_in_turn.yaml
grid:                           # the cartesian product, first key outermost
  terrain.soil: [sandy-loam-table-4.1, grenville-loam-24, lete-sand]
  # Each soil's critical steer falls from the 40 deg steering stop to straight ahead over about
  # 1 kN of pull, at higher pulls on the stronger soils; the grid spans all three falls.
  inputs.drawbar_pull: [12 kN, 12.2 kN, 12.4 kN, 12.6 kN, 12.8 kN, 13 kN, 13.25 kN, 13.5 kN, 13.75 kN, 14 kN,
                        14.25 kN, 14.5 kN, 14.75 kN, 15 kN, 15.5 kN, 16 kN]
# A case that does not stall before the end (at the steering stop) has empty stall columns.
metrics: [stall_steer_rad, stall_time_s, stall_rear_slip, stalled, end_time_s, distance_m]
plot:
  x: inputs.drawbar_pull
  y: stall_steer_rad
  series: terrain.soil
  y_unit: deg
  x_label: "drawbar pull (kN)"
  y_label: "critical steer angle at the stall (deg)"   # no point: no stall up to the 40 deg stop
  title: "stall_in_turn: critical steer angle against drawbar pull on three soils"
