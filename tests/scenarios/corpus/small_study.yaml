kind: study
name: small_study
scenario: ../../../scenarios/step_steer.yaml
grid:
  duration: [1 s, 2 s]
metrics: [stalled, distance_m]
