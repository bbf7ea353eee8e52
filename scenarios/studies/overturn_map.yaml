kind: study
name: overturn_map
description: "Static overturn angle of the default tractor on the tilt table (tilt_table.yaml: parked, left side uphill, 0.5 deg/s) against rear track width and front weights, no implement, on a high-friction platform"
scenario: ../tilt_table.yaml
set:
  terrain.soil: tilt-platform   # mu 1.0: tipping comes before sliding over the whole grid
grid:
  tractor.ballast.front_weights: [0 kg, 300 kg, 600 kg]
  tractor.rear.track: [1.4 m, 1.5 m, 1.6 m, 1.7 m, 1.8 m, 1.9 m, 2.0 m, 2.1 m]
metrics: [overturn_angle_rad, lift_off_angle_rad, unloaded_wheel, slide_angle_rad, creep_before_lift_off_m, end_time_s]
plot:
  x: tractor.rear.track
  y: overturn_angle_rad
  series: tractor.ballast.front_weights
  y_unit: deg
  x_label: "rear track width (m)"
  y_label: "static overturn angle of the platform (deg)"
  title: "overturn_map: tilt table overturn angle against rear track width and front weights"
