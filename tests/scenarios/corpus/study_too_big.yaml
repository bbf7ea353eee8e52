kind: study
name: study_too_big
scenario: ../../../scenarios/step_steer.yaml
grid:
  duration: [1 s, 2 s, 3 s, 4 s, 5 s, 6 s, 7 s, 8 s, 9 s, 10 s]
  initial.speed: [1 m/s, 2 m/s, 3 m/s, 4 m/s, 5 m/s, 6 m/s, 7 m/s, 8 m/s, 9 m/s, 10 m/s]
  inputs.drawbar_pull: [1 kN, 2 kN, 3 kN, 4 kN, 5 kN, 6 kN, 7 kN, 8 kN, 9 kN, 10 kN]
  inputs.throttle: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  inputs.steer: [0 deg, 1 deg, 2 deg, 3 deg, 4 deg, 5 deg, 6 deg, 7 deg, 8 deg, 9 deg]
  inputs.gear: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
