kind: study
name: overturn_map_implement
description: "Static overturn angle of the default tractor on the tilt table (tilt_table.yaml: parked, left side uphill, 0.5 deg/s) against rear track width and front weights, with the three-furrow plough on the three-point hitch lifted 0.5 m (transport: out of work, no draft), on a high-friction platform"
scenario: ../tilt_table.yaml
set:
  terrain.soil: tilt-platform   # mu 1.0: tipping comes before sliding over the whole grid
  implement: plough-3-furrow
  inputs.lift: 0.5 m            # raised for transport
grid:
  tractor.ballast.front_weights: [0 kg, 300 kg, 600 kg]
  tractor.rear.track: [1.4 m, 1.5 m, 1.6 m, 1.7 m, 1.8 m, 1.9 m, 2.0 m, 2.1 m]
metrics: [slide_angle_rad, overturn_angle_rad, lift_off_angle_rad, unloaded_wheel, creep_before_lift_off_m, end_time_s]
# With the plough the default tractor on its spoke tyres slides before it tips in every case (the
# rear tyres carry about 12.5 kN each, beyond their 9.5 kN rated load): the plot is the slide angle;
# the overturn angle with the plough is the closed form's (tests/scenarios/run/test_tilt_table.cpp).
plot:
  x: tractor.rear.track
  y: slide_angle_rad
  series: tractor.ballast.front_weights
  y_unit: deg
  x_label: "rear track width (m)"
  y_label: "platform angle at which it slides (deg)"
  title: "overturn_map_implement: with the plough lifted on the hitch the tractor slides first"
